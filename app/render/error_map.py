"""The error view on the GPU: the scene drawn in its own shading mode and
as its reference (app.accuracy.reference: per fragment on the mesh's finer
surface, built once by app.render.reference_meshes) into texture targets, the heat map
of their difference drawn by app/shaders/error_map.glsl, and the numbers
(RMSE, max) from the same two pictures read back once.

Nothing is redone while the scene and size stay the same: an idle frame
only draws the cached heat map. Programs come from the renderer's cache, so
a slider never recompiles."""
from __future__ import annotations

import moderngl
import numpy as np

from app.accuracy.error_stats import ErrorStats, error_stats
from app.accuracy.heat_map import UNCOVERED, heat_lut
from app.accuracy.reference import is_reference, reference_scene
from app.render.reference_meshes import ReferenceMeshes
from app.render.renderer import Renderer
from app.render.texture_target import TextureTarget
from app.render.uniforms import set_uniforms
from app.render.variant import Variant
from app.scene.model import Scene


class ErrorMap:
    """`update(scene, size)` renders and measures when something changed;
    `draw(target, viewport, scale)` shows the heat map. `background`: build
    reference meshes on a worker thread (the window), not in `update`."""

    def __init__(self, renderer: Renderer, background: bool = False):
        self.renderer, self.ctx = renderer, renderer.ctx
        self.references = ReferenceMeshes(renderer, background)
        self.program = renderer.programs.get("error_map", {})
        self.vao = self.ctx.vertex_array(self.program, [])
        lut = heat_lut()
        self.lut = self.ctx.texture((len(lut), 1), 3, lut.tobytes())
        self.lut.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.current: TextureTarget | None = None
        self.reference: TextureTarget | None = None
        self.stats: ErrorStats | None = None
        self._key = None
        self.update_count = 0      # for tests: idle frames must not recompute

    def _targets(self, size: tuple[int, int]) -> None:
        if self.current is None or self.current.size != size:
            self.drop_targets()
            self.current = TextureTarget(self.ctx, *size)
            self.reference = TextureTarget(self.ctx, *size)

    def reference_of(self, scene: Scene) -> Scene | None:
        """The reference scene as drawn: on the finer mesh once built, on the
        mesh itself where it has none; None while the finer mesh is built."""
        reference = reference_scene(scene)
        if not is_reference(reference.mesh):
            return reference
        spec = self.references.ready(reference.mesh)
        return None if spec is None else reference.with_(mesh=spec)

    def update(self, scene: Scene, size: tuple[int, int]) -> ErrorStats | None:
        """Render the scene and its reference and measure them, unless already
        done; None (nothing drawn) while the reference mesh is built."""
        reference = self.reference_of(scene)
        return None if reference is None else self.update_pair(scene, reference, size)

    def update_pair(self, scene: Scene, reference: Scene, size: tuple[int, int]) -> ErrorStats:
        """|scene - reference| for any two scenes (a mistake against the correct
        picture, an option against the lecture's), measured once per pair, size
        and program (the shader lab may change what draws them)."""
        # The programs themselves, not their GL names: a released lab program's name may be reused.
        programs = tuple(self.renderer.frame_program(Variant.of(s)) for s in (scene, reference))
        return self.measure((scene, reference, tuple(size), programs), size,
                            lambda fbo, viewport: self.renderer.draw(scene, fbo, viewport),
                            lambda fbo, viewport: self.renderer.draw(reference, fbo, viewport))

    def measure(self, key, size: tuple[int, int], draw_current, draw_reference) -> ErrorStats:
        """Draw the two pictures with `draw_*(framebuffer, viewport)` and
        measure them, unless already done for `key` (what the pictures depend on)."""
        if key == self._key:
            return self.stats
        self._targets(tuple(size))
        draw_current(self.current.framebuffer, self.current.viewport)
        draw_reference(self.reference.framebuffer, self.reference.viewport)
        self.ctx.enable_only(moderngl.NOTHING)
        covered = self.current.covered() & self.reference.covered()
        self.stats = error_stats(self.current.read_colour(), self.reference.read_colour(), covered)
        self._key, self.update_count = key, self.update_count + 1
        return self.stats

    @property
    def measured(self):
        """What the last measurement depends on: for update/update_pair,
        (scene, reference, size, programs); None before any."""
        return self._key

    def pictures(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(current, reference, covered) as last rendered, for tests and the probe."""
        covered = self.current.covered() & self.reference.covered()
        return self.current.read_colour(), self.reference.read_colour(), covered

    def draw(self, target: moderngl.Framebuffer, viewport: tuple[int, int, int, int], scale: int) -> None:
        """The heat map of the last update over `viewport` of `target`."""
        units = {"u_current": 0, "u_reference": 1, "u_current_depth": 2, "u_reference_depth": 3, "u_lut": 4}
        textures = (self.current.colour, self.reference.colour, self.current.depth,
                    self.reference.depth, self.lut)
        for texture, unit in zip(textures, units.values()):
            texture.use(unit)
        set_uniforms(self.program, {**units, "u_scale": max(1, int(scale)),
                                    "u_uncovered": np.array(UNCOVERED) / 255.0})
        target.use()
        target.viewport = viewport
        self.ctx.enable_only(moderngl.NOTHING)
        self.vao.render(moderngl.TRIANGLES, vertices=3)

    def drop_targets(self) -> None:
        for target in (self.current, self.reference):
            if target is not None:
                target.release()
        self.current = self.reference = None
        self._key = None

    def release(self) -> None:
        self.drop_targets()
        self.references.release()
        self.vao.release()
        self.lut.release()
