"""View panel: camera buttons, field of view, background, MSAA, light marker."""
from __future__ import annotations

from dataclasses import replace

from app.ui.analysis.view_rows import view_mode_rows
from app.ui.analysis.probe_panel import probe_tool_rows
from app.ui.files.settings import MAX_DRAG_ERROR, MSAA_CHOICES
from app.ui.state.keys import key_of
from app.ui.state.ui_state import FRAME_MESH, RESET_CAMERA, UiState
from app.ui.widgets import Widgets

MSAA_LABELS = {0: "Off", 2: "2x", 4: "4x", 8: "8x"}


def camera_rows(state: UiState, ui: Widgets) -> UiState:
    if ui.button(f"Reset camera ({key_of('reset_camera')})"):
        state = state.ask(RESET_CAMERA)
    ui.same_line()
    if ui.button(f"Frame mesh ({key_of('frame_mesh')})"):
        state = state.ask(FRAME_MESH)
    camera = state.scene.camera
    fov = ui.slider("Field of view", camera.fov_y_deg, 5.0, 120.0, "%.0f°")
    if fov != camera.fov_y_deg:
        state = state.with_(scene=replace(state.scene, camera=replace(camera, fov_y_deg=float(fov))))
    ui.text("Left drag: orbit. Right or middle drag: pan. Wheel: zoom.", dim=True)
    return state


def look_rows(state: UiState, ui: Widgets) -> UiState:
    background = ui.colour("Background", state.scene.background)
    if background != tuple(state.scene.background):
        clamped = tuple(min(1.0, max(0.0, float(c))) for c in background)
        state = state.with_(scene=replace(state.scene, background=clamped))
    settings = state.settings
    labels = [MSAA_LABELS[n] for n in MSAA_CHOICES]
    msaa = MSAA_CHOICES[labels.index(ui.combo("MSAA", labels, MSAA_LABELS[settings.msaa_samples]))]
    ui.tooltip("Anti-aliasing; under software GL it costs 3-6x per frame")
    show = ui.checkbox("Show light markers", settings.show_light)
    ui.tooltip("Marker at point and spot lights, the cone's edge, a directional light's line")
    if (msaa, show) != (settings.msaa_samples, settings.show_light):
        state = state.with_(settings=replace(settings, msaa_samples=msaa, show_light=show))
    return drag_rows(state, ui)


def drag_rows(state: UiState, ui: Widgets) -> UiState:
    """How exact the frames of a camera or light drag are (levels of detail)."""
    settings = state.settings
    exact = ui.checkbox("Exact while dragging", settings.exact_while_dragging)
    ui.tooltip("Draw the full mesh while the camera or a light is dragged")
    error = settings.drag_max_error
    if not exact:
        error = float(ui.slider("Max error while dragging", settings.drag_max_error, 0.0, MAX_DRAG_ERROR,
                                "%.1f levels"))
        ui.tooltip("A large mesh may be drawn with fewer triangles while dragged, its picture within this "
                   "many 8-bit levels of the full mesh's (outside 0.1% of its pixels); the frame after the "
                   "drag is exact")
    if (exact, error) != (settings.exact_while_dragging, settings.drag_max_error):
        state = state.with_(settings=replace(settings, exact_while_dragging=exact,
                                             drag_max_error=min(MAX_DRAG_ERROR, max(0.0, error))))
    return state


def view_panel(state: UiState, ui: Widgets) -> UiState:
    if not ui.header("View"):
        return state
    state = view_mode_rows(state, ui)  # Single / Compare / Error first: the views the panel is about
    state = probe_tool_rows(state, ui)
    ui.separator()
    return look_rows(camera_rows(state, ui), ui)
