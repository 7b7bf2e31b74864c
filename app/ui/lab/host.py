"""The GL side of the shader lab: compiling the editor's text when it is due,
handing the renderer the lab's programs while the lab draws, and measuring
the edited program against the exact one (the error map of
app/render/error_map.py, drawn small for the lab window)."""
from __future__ import annotations

import time

import moderngl

from app.accuracy.heat_map import full_scale
from app.render.error_map import ErrorMap
from app.render.lab import CompileMessage, LightingLab
from app.render.renderer import Renderer
from app.render.texture_target import TextureTarget
from app.render.uniforms import set_uniforms
from app.render.variant import Variant
from app.ui.state.lab import compiled, drawing_text, due
from app.ui.state.ui_state import UiState

HEAT_WIDTH = 360   # pixels of the lab window's heat map (the measurement is at the 3D view's size)


class LabHost:
    def __init__(self, renderer: Renderer, imgui_renderer):
        self.renderer, self.ctx, self.imgui_renderer = renderer, renderer.ctx, imgui_renderer
        self.lab = LightingLab(renderer.ctx)
        self._error_map: ErrorMap | None = None   # made when the lab first measures: not compiled at start-up
        self.heat: TextureTarget | None = None   # the heat map at HEAT_WIDTH, redrawn each frame (one small pass)
        # A heat map replaced this frame (the view was resized: docking a
        # window does that): the lab window, drawn before, shows it in this
        # frame's draw data, so it is released only at the next update.
        self._retired: TextureTarget | None = None
        self.variant_messages: tuple[CompileMessage, ...] = ()   # the drawing text's, for this variant

    @property
    def error_map(self) -> ErrorMap:
        self._error_map = self._error_map or ErrorMap(self.renderer)
        return self._error_map

    def update(self, state: UiState, size: tuple[int, int], now: float | None = None) -> UiState:
        """Compile a due edit, put the lab's program in (or out of) the frame,
        and measure it while the lab window is open."""
        now = time.monotonic() if now is None else now
        self._release_retired()
        lab, variant = state.lab, Variant.of(state.scene)
        if lab.show and due(lab, now):  # a text kept from the last session waits for the lab to open
            build = self.lab.build(lab.current_text, variant)
            lab = compiled(lab, build.ok, build.messages)
        text = drawing_text(lab)
        self.lab.use(text)
        self.renderer.lighting_override = self.lab if text is not None else None
        self.variant_messages = () if text is None else self.lab.build(text, variant).messages
        if lab.show:
            lab = lab.with_(error=self._measure(state, text, variant, size))
        return state if lab == state.lab else state.with_(lab=lab)

    def _measure(self, state: UiState, text: str | None, variant: Variant, size: tuple[int, int]):
        """The edited program's picture against the exact one's, at the view's size."""
        exact = self.renderer.program(variant)
        edited = self.lab.program(variant) if text is not None else None
        edited = edited or exact
        scene = state.scene
        stats = self.error_map.measure(
            (scene, tuple(size), text, edited), size,
            lambda fbo, viewport: self.renderer.draw_with(edited, set_uniforms, scene, fbo, viewport),
            lambda fbo, viewport: self.renderer.draw_with(exact, set_uniforms, scene, fbo, viewport))
        self._draw_heat(state, size)
        return stats

    def _draw_heat(self, state: UiState, size: tuple[int, int]) -> None:
        width, height = HEAT_WIDTH, max(1, round(HEAT_WIDTH * size[1] / max(1, size[0])))
        if self.heat is None or self.heat.size != (width, height):
            self._release_retired()
            self._retired, self.heat = self.heat, TextureTarget(self.ctx, width, height)
            self.imgui_renderer.register_texture(self.heat.colour)
        scale = full_scale(state.analysis.error_scale, self.error_map.stats)
        self.error_map.draw(self.heat.framebuffer, self.heat.viewport, scale)
        self.ctx.enable_only(moderngl.NOTHING)

    def heat_texture(self) -> moderngl.Texture | None:
        return self.heat.colour if self.heat is not None else None

    def _release_retired(self) -> None:
        if self._retired is not None:
            self.imgui_renderer.forget_texture(self._retired.colour)
            self._retired.release()
            self._retired = None

    def _drop_heat(self) -> None:
        if self.heat is not None:
            self.imgui_renderer.forget_texture(self.heat.colour)
            self.heat.release()
            self.heat = None

    def release(self) -> None:
        self.renderer.lighting_override = None
        self._release_retired()
        self._drop_heat()
        if self._error_map is not None:
            self._error_map.release()
        self.lab.release()
