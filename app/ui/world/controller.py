"""The World view in the window: its widgets and its GL renderer (made the
first time the window opens). A press on the 3D view's gizmo never orbits
the camera: ImGuizmo sets imgui's WantCaptureMouse while the pointer is on
it, which the window already honours, and a press that comes with the
pointer's move onto it (before ImGuizmo saw the pointer there) waits for
the answer of the frame that takes the click in (`gizmo_in_view`, `gizmo_took_press`)."""
from __future__ import annotations

from app.ui.state.ui_state import UiState
from app.ui.view.draw import View3D
from app.ui.layout import Layout
from app.ui.world.draw import WorldRenderer
from app.ui.world.panel import view_gizmo, view_gizmo_drawn, world_window
from app.ui.world.widgets import ImguiWorldWidgets, gizmo
from app.ui.world.handle import rounded_light, with_light


def settled_light(state: UiState) -> UiState:
    """The selected light as a finished drag leaves it (rounded_light)."""
    index = state.selected_light
    if not 0 <= index < len(state.scene.lights):
        return state
    light = state.scene.lights[index]
    rounded = rounded_light(light)
    return state if rounded == light else state.with_(scene=with_light(state.scene, index, rounded))


class WorldController:
    """One per window; `frame(state, layout)` once per frame inside the imgui frame."""

    def __init__(self, view: View3D, imgui_renderer):
        self.view, self.imgui_renderer = view, imgui_renderer
        self.widgets = ImguiWorldWidgets()
        self.renderer: WorldRenderer | None = None
        self.main_aspect = 4.0 / 3.0
        self._was_dragged = False  # a gizmo was being dragged last frame

    def _render(self, state: UiState, size: tuple[int, int]) -> int:
        if self.renderer is None:
            self.renderer = WorldRenderer(self.view, self.imgui_renderer)
        probe = state.analysis.probe
        return self.renderer.render(state.scene, state.world, size, self.main_aspect, state.selected_light, probe)

    def frame(self, state: UiState, layout: Layout) -> UiState:
        gizmo.begin_frame()
        self.widgets.gizmo_using.clear()  # a gizmo not drawn this frame is not being dragged
        self.widgets.area = layout.float_area  # its window stays between menu bar and status line
        _, _, width, height = layout.viewport()
        self.main_aspect = width / height
        state = world_window(state, self.widgets, layout, self._render)
        state = view_gizmo(state, self.widgets, layout)
        dragged, self._was_dragged = self._was_dragged, any(self.widgets.gizmo_using.values())
        return settled_light(state) if dragged and not self._was_dragged else state

    @staticmethod
    def gizmo_in_view(state: UiState) -> bool:
        """The light's gizmo is drawn over the 3D view (as view_gizmo decides)."""
        return view_gizmo_drawn(state)

    def gizmo_took_press(self) -> bool:
        """The view's gizmo is being dragged this frame. Asked in the frame of a
        click (ImGuizmo starts its drag there): whether the click was on it.
        Its is_over is no answer: right after one of its drags it stays true
        wherever the pointer is, for a frame."""
        return bool(self.widgets.gizmo_using.get("view"))

    def release(self) -> None:
        if self.renderer is not None:
            self.renderer.release()
            self.renderer = None
