"""The compare view's wipe: the scene in two shading modes, rendered into
texture targets (only when the scene, modes or size change) and shown split
at a draggable divider by app/shaders/wipe.glsl."""
from __future__ import annotations

import moderngl

from app.render.renderer import Renderer
from app.render.texture_target import TextureTarget
from app.render.uniforms import set_uniforms
from app.scene.model import Scene

LINE_WIDTH = 2
LINE_COLOUR = (0.95, 0.95, 0.95)


def split_column(split: float, width: int) -> int:
    """The first column of the right-hand picture for a divider at `split` (0-1)."""
    return max(0, min(width, round(split * width)))


class Wipe:
    """`draw(scene, modes, split, target, viewport)`: left mode | right mode;
    `draw_scenes` for two scenes."""

    def __init__(self, renderer: Renderer):
        self.renderer, self.ctx = renderer, renderer.ctx
        self.program = renderer.programs.get("wipe", {})
        self.vao = self.ctx.vertex_array(self.program, [])
        self.sides: list[TextureTarget] = []
        self._key = None
        self.render_count = 0      # for tests: moving only the divider renders nothing

    def _render(self, scenes: tuple[Scene, Scene], size: tuple[int, int]) -> None:
        key = (tuple(scenes), tuple(size))
        if key == self._key:
            return
        if not self.sides or self.sides[0].size != tuple(size):
            self.release_targets()
            self.sides = [TextureTarget(self.ctx, *size) for _ in scenes]
        for side, scene in zip(self.sides, scenes):
            self.renderer.draw(scene, side.framebuffer, side.viewport)
        self._key, self.render_count = key, self.render_count + 1

    def draw(self, scene: Scene, modes: tuple[str, str], split: float, target: moderngl.Framebuffer,
             viewport: tuple[int, int, int, int]) -> None:
        """The scene in two shading modes."""
        self.draw_scenes(tuple(scene.with_(shading=mode) for mode in modes), split, target, viewport)

    def draw_scenes(self, scenes: tuple[Scene, Scene], split: float, target: moderngl.Framebuffer,
                    viewport: tuple[int, int, int, int]) -> None:
        """Any two scenes (a contrast pair: correct | mistake, lecture | option)."""
        size = (viewport[2], viewport[3])
        self._render(scenes, size)
        for unit, side in enumerate(self.sides):
            side.colour.use(unit)
        set_uniforms(self.program, {"u_left": 0, "u_right": 1, "u_split": split_column(split, size[0]),
                                    "u_line_width": LINE_WIDTH, "u_line_colour": LINE_COLOUR})
        target.use()
        target.viewport = viewport
        self.ctx.enable_only(moderngl.NOTHING)
        self.vao.render(moderngl.TRIANGLES, vertices=3)

    def release_targets(self) -> None:
        for side in self.sides:
            side.release()
        self.sides, self._key = [], None

    def release(self) -> None:
        self.release_targets()
        self.vao.release()
