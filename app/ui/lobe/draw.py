"""The lit sphere's picture: sphere_scene drawn by the window's own Renderer
(the one the 3D view and `render` use) into a texture the Lobe window shows."""
from __future__ import annotations

import moderngl

from app.render.texture_target import TextureTarget
from app.scene.model import Scene
from app.ui.view.draw import View3D


class SphereRenderer:
    def __init__(self, view: View3D, imgui_renderer):
        self.view, self.ctx, self.imgui_renderer = view, view.ctx, imgui_renderer
        self.target: TextureTarget | None = None
        self._key = None
        self.draw_count = 0   # for tests: an unchanged frame draws nothing

    def _target(self, size: int) -> TextureTarget:
        if self.target is None or self.target.size != (size, size):
            self._drop()
            self.target = TextureTarget(self.ctx, size, size)
            self.target.colour.filter = moderngl.LINEAR, moderngl.LINEAR
            self.imgui_renderer.register_texture(self.target.colour)
        return self.target

    def render(self, scene: Scene, size: int) -> int:
        """The sphere at size×size, drawn only when the scene changed; its texture."""
        target = self._target(size)
        renderer = self.view.renderer
        override = renderer.lighting_override
        key = (scene, size, override.source if override is not None else None)
        if key != self._key:
            renderer.draw(scene, target.framebuffer, target.viewport)
            self.ctx.enable_only(moderngl.NOTHING)
            self._key, self.draw_count = key, self.draw_count + 1
        return target.colour.glo

    def _drop(self) -> None:
        if self.target is not None:
            self.imgui_renderer.forget_texture(self.target.colour)
            self.target.release()
            self.target, self._key = None, None

    def release(self) -> None:
        self._drop()
