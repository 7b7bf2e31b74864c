"""The Lobe window in the real window: its widgets and the lit sphere's
renderer (made the first time the window opens). One per window;
`frame(state, layout)` once per frame inside the imgui frame."""
from __future__ import annotations

from app.ui.layout import Layout
from app.ui.lobe.draw import SphereRenderer
from app.ui.lobe.panel import lobe_state, lobe_window
from app.ui.lobe.sphere import sphere_scene
from app.ui.lobe.widgets import ImguiLobeWidgets
from app.ui.state.ui_state import UiState
from app.ui.view.draw import View3D


class LobeController:
    def __init__(self, view: View3D, imgui_renderer):
        self.view, self.imgui_renderer = view, imgui_renderer
        self.widgets = ImguiLobeWidgets()
        self.renderer: SphereRenderer | None = None

    def _render(self, state: UiState, size: int) -> int:
        if self.renderer is None:
            self.renderer = SphereRenderer(self.view, self.imgui_renderer)
        return self.renderer.render(sphere_scene(state.scene, lobe_state(state)), size)

    def frame(self, state: UiState, layout: Layout) -> UiState:
        self.widgets.area = layout.float_area
        return lobe_window(state, self.widgets, layout, self._render)

    def release(self) -> None:
        if self.renderer is not None:
            self.renderer.release()
            self.renderer = None
