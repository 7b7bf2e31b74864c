"""The probed point drawn in the 3D view: N, L, V and R as arrows from the
surface point (one L and R per light), and a small marker on the point.
Reuses the light overlay's line program and template shapes; the arrows are
placed in eye space, sized by the point's depth so they look the same at any
distance."""
from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from app.model.probe import Probe
from app.render.overlay import SHAPES, placement
from app.render.programs import ProgramCache
from app.render.uniforms import column_major, set_uniforms

ARROW_SIZE = 0.15      # × the point's eye-space distance
POINT_SIZE = 0.012
COLOURS = {"N": (0.35, 0.65, 1.0), "L": (1.0, 0.85, 0.2), "R": (1.0, 0.35, 0.8), "V": (0.35, 1.0, 0.55),
           "P": (1.0, 1.0, 1.0)}


@dataclass(frozen=True)
class Arrow:
    """One vector drawn from the probed point: its label ("N", "L1", …),
    eye-space origin and unit direction, and colour."""
    label: str
    origin: np.ndarray
    direction: np.ndarray
    colour: tuple[float, float, float]

    def tip(self, length: float) -> np.ndarray:
        return self.origin + self.direction * length


def arrow_length(probe: Probe) -> float:
    return ARROW_SIZE * float(np.linalg.norm(probe.position))


def probe_arrows(probe: Probe) -> list[Arrow]:
    """N and V, then L and R of each light (numbered from 1 when there are several)."""
    P = probe.position
    arrows = [Arrow("N", P, probe.normal, COLOURS["N"]), Arrow("V", P, probe.view, COLOURS["V"])]
    several = len(probe.lights) > 1
    for i, light in enumerate(probe.lights):
        suffix = str(i + 1) if several else ""
        arrows.append(Arrow("L" + suffix, P, light.L, COLOURS["L"]))
        arrows.append(Arrow("R" + suffix, P, light.R, COLOURS["R"]))
    return [a for a in arrows if np.linalg.norm(a.direction) > 0.0]


def eye_to_pixel(point: np.ndarray, projection: np.ndarray, width: int, height: int) -> tuple[float, float] | None:
    """Where an eye-space point lands in a width×height view: (column, row)
    in pixels from the top left (pixel (i, j) spans [i, i+1) × [j, j+1)), or
    None behind the eye."""
    clip = projection @ np.append(point, 1.0)
    if clip[3] <= 0.0:
        return None
    x_ndc, y_ndc = clip[0] / clip[3], clip[1] / clip[3]
    return (x_ndc + 1.0) * 0.5 * width, (1.0 - y_ndc) * 0.5 * height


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
