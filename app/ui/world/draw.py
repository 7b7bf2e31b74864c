"""Drawing the World view: the scene's mesh from the World camera (lights
placed in world space, so headlights sit where the main camera carries
them) into a texture the World window shows, then the lines of
app.ui.world.geometry over it: dimmed where the mesh hides them, bright in
front."""
from __future__ import annotations

import moderngl
import numpy as np

from app.model.probe import Probe
from app.model.transforms import projection_matrix, view_matrix
from app.render.texture_target import TextureTarget
from app.render.uniforms import column_major, set_uniforms
from app.scene.model import Scene
from app.ui.view.draw import View3D
from app.ui.world.camera import world_camera
from app.ui.world.geometry import Lines, world_lines, world_scene
from app.ui.state.world import WorldState

HIDDEN_STRENGTH = 0.35


class WorldRenderer:
    """Owns the World view's target and line program, on the window's View3D."""

    def __init__(self, view: View3D, imgui_renderer):
        self.view, self.ctx, self.imgui_renderer = view, view.ctx, imgui_renderer
        self.program = view.renderer.programs.get("world_lines", {})
        self.target: TextureTarget | None = None
        self.buffer = self.ctx.buffer(reserve=4096 * 24, dynamic=True)
        self.vao = self._vao()
        self._key = None          # what the target's picture was drawn from
        self.draw_count = 0       # for tests: an unchanged frame draws nothing

    def _vao(self) -> moderngl.VertexArray:
        return self.ctx.vertex_array(self.program, [(self.buffer, "3f 3f", "in_position", "in_colour")])

    def _target(self, size: tuple[int, int]) -> TextureTarget:
        if self.target is None or self.target.size != size:
            if self.target is not None:
                self.imgui_renderer.forget_texture(self.target.colour)
                self.target.release()
            self.target = TextureTarget(self.ctx, *size)
            self.target.colour.filter = moderngl.LINEAR, moderngl.LINEAR
            self.imgui_renderer.register_texture(self.target.colour)
        return self.target

    def render(self, scene: Scene, world: WorldState, size: tuple[int, int], main_aspect: float,
               selected: int, probe: Probe | None) -> int:
        """Draw the World view at `size` pixels, unless nothing it shows
        changed since the last draw; its ImTextureID (rows bottom first)."""
        target = self._target(size)
        renderer = self.view.renderer
        override = renderer.lighting_override
        # The probe is compared by identity: a new probe is a new object, and it holds arrays.
        key = (scene, world, size, main_aspect, selected, id(probe), renderer.upload_count,
               override.source if override is not None else None)
        if key == self._key:
            return target.colour.glo
        self._key, self._probe, self.draw_count = key, probe, self.draw_count + 1  # _probe: its id stays its own
        camera = world_camera(scene, world)
        self.view.renderer.draw(world_scene(scene).with_(camera=camera), target.framebuffer, target.viewport)
        view_projection = projection_matrix(camera, *size) @ view_matrix(camera)
        self._lines(world_lines(scene, main_aspect, selected, probe), view_projection, target)
        self.ctx.enable_only(moderngl.NOTHING)
        return target.colour.glo

    def _lines(self, lines: Lines, view_projection: np.ndarray, target: TextureTarget) -> None:
        if not len(lines.points):
            return
        data = np.hstack([lines.points, lines.colours]).astype(np.float32).tobytes()
        if len(data) > self.buffer.size:
            self.vao.release()
            self.buffer.orphan(len(data))
            self.vao = self._vao()
        self.buffer.write(data)
        target.framebuffer.use()
        target.framebuffer.viewport = target.viewport
        set_uniforms(self.program, {"u_view_projection": column_major(view_projection)})
        for depth_test, strength in ((False, HIDDEN_STRENGTH), (True, 1.0)):
            self.ctx.enable_only(moderngl.DEPTH_TEST if depth_test else moderngl.NOTHING)
            self.ctx.depth_func = "<="
            set_uniforms(self.program, {"u_strength": strength})
            self.vao.render(moderngl.LINES, vertices=len(lines.points))

    def release(self) -> None:
        self._key = None
        if self.target is not None:
            self.imgui_renderer.forget_texture(self.target.colour)
            self.target.release()
        self.vao.release()
        self.buffer.release()
