"""The probed point drawn in the 3D view: N, L, V and R as arrows from the
surface point (one L and R per light), and a small marker on the point.
Reuses the light overlay's line program and template shapes; the arrows are
placed in eye space, sized by the point's depth so they look the same at any
distance."""
from __future__ import annotations

import moderngl
import numpy as np

from app.model.probe import Probe
from app.model.probe_arrows import ARROW_SIZE, COLOURS, arrow_length, probe_arrows
from app.render.overlay import SHAPES, placement
from app.render.programs import ProgramCache
from app.render.uniforms import column_major, set_uniforms

POINT_SIZE = 0.012


class ProbeOverlay:
    """Draws `probe_arrows` and the point marker over the scene, depth test off."""

    def __init__(self, ctx: moderngl.Context, programs: ProgramCache):
        self.ctx = ctx
        self.program = programs.get("overlay", {})
        arrow, marker = SHAPES["arrow"], SHAPES["marker"]
        self.ranges = {"arrow": (0, len(arrow)), "marker": (len(arrow), len(marker))}
        self.buffer = ctx.buffer(np.concatenate([arrow, marker]).astype(np.float32).tobytes())
        self.vao = ctx.vertex_array(self.program, [(self.buffer, "3f", "in_shape")])

    def draw(self, probe: Probe, projection: np.ndarray, target: moderngl.Framebuffer,
             viewport: tuple[int, int, int, int]) -> None:
        target.use()
        target.viewport = viewport
        self.ctx.enable_only(moderngl.NOTHING)
        set_uniforms(self.program, {"u_is_cone": 0})
        length = arrow_length(probe)
        self._shape("marker", placement(probe.position, (0.0, 0.0, -1.0), POINT_SIZE / ARROW_SIZE * length),
                    COLOURS["P"], projection)
        for arrow in probe_arrows(probe):
            self._shape("arrow", placement(arrow.origin, arrow.direction, length), arrow.colour, projection)

    def _shape(self, name: str, place: np.ndarray, colour, projection: np.ndarray) -> None:
        set_uniforms(self.program, {"u_placement": column_major(place), "u_projection": column_major(projection),
                                    "u_cone": (0.0, 1.0), "u_colour": colour})
        first, count = self.ranges[name]
        self.vao.render(moderngl.LINES, vertices=count, first=first)

    def release(self) -> None:
        self.vao.release()
        self.buffer.release()
