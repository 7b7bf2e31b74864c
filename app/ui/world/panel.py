"""The World window and the light gizmo: (UiState, WorldWidgets) -> UiState.
The World window shows the scene from its own orbiting camera (drag to
orbit, wheel to zoom) with the gizmo on the selected light; the same gizmo
can show over the main 3D view. Moving it changes only the light."""
from __future__ import annotations

from collections.abc import Callable

import numpy as np

from app.model.probe_arrows import eye_to_pixel
from app.model.transforms import projection_matrix, view_matrix
from app.ui.state.analysis import SINGLE
from app.ui.state.ui_state import UiState
from app.ui.layout import Layout
from app.ui.world.camera import orbited, world_camera, zoomed
from app.ui.world.geometry import PROBE_ARROW, probe_lines, scene_unit
from app.ui.world.handle import handle_matrix, light_from_handle, moves_position, with_light
from app.ui.state.world import MOVE, TURN

TITLE = "World view"
MARGIN = 8.0
FIRST_SIZE = (560.0, 470.0)
OPERATION_LABELS = {MOVE: "Move", TURN: "Turn"}
Render = Callable[[UiState, tuple[int, int]], int]  # (state, size) -> the picture's texture


def window_rect(layout: Layout) -> tuple[float, float, float, float]:
    """Where the window first appears: the 3D view's bottom right."""
    x, y, w, h = layout.view_rect
    width, height = min(FIRST_SIZE[0], w - 2 * MARGIN), min(FIRST_SIZE[1], h - 2 * MARGIN)
    return x + w - width - MARGIN, y + h - height - MARGIN, width, height


def light_gizmo(state: UiState, ui, label: str, view: np.ndarray, projection: np.ndarray, rect) -> UiState:
    """The gizmo on the selected light, for a camera (view, projection) shown in rect."""
    scene, index = state.scene, state.selected_light
    if not 0 <= index < len(scene.lights):
        return state
    light = scene.lights[index]
    operation = MOVE if moves_position(light, state.world.operation) else TURN
    moved = ui.gizmo(label, view, projection, rect, handle_matrix(scene, index), operation)
    if moved is None:
        return state
    return state.with_(scene=with_light(scene, index, light_from_handle(scene, index, moved, operation)))


def probe_labels(state: UiState, ui, view: np.ndarray, projection: np.ndarray, rect) -> None:
    """N, V, L, R beside their arrow tips in the picture."""
    probe = state.analysis.probe
    if probe is None:
        return
    x, y, w, h = rect
    main_view = view_matrix(state.scene.camera)
    for label, _, tip, colour in probe_lines(probe, main_view, PROBE_ARROW * scene_unit(state.scene)):
        at = eye_to_pixel(view[:3, :3] @ tip + view[:3, 3], projection, int(w), int(h))
        if at is not None:
            ui.world_label(x + at[0] + 3.0, y + at[1] - 7.0, label, colour)


def picture(state: UiState, ui, render: Render) -> UiState:
    size = ui.picture_size()
    rect, drag, wheel = ui.picture("##world", render(state, size), size)
    camera = world_camera(state.scene, state.world)
    view, projection = view_matrix(camera), projection_matrix(camera, *size)
    state = light_gizmo(state, ui, "world", view, projection, rect)
    probe_labels(state, ui, view, projection, rect)
    world = zoomed(orbited(state.world, *drag), wheel) if drag != (0.0, 0.0) or wheel else state.world
    return state if world == state.world else state.with_(world=world)


def controls(state: UiState, ui) -> UiState:
    world = state.world
    labels = list(OPERATION_LABELS.values())
    chosen = ui.radio("Gizmo##world", labels, OPERATION_LABELS[world.operation])
    operation = next(op for op, text in OPERATION_LABELS.items() if text == chosen)
    ui.same_line()
    in_view = ui.checkbox("Gizmo in the 3D view", world.gizmo_in_view)
    if (operation, in_view) != (world.operation, world.gizmo_in_view):
        state = state.with_(world=world.with_(operation=operation, gizmo_in_view=in_view))
    return state


def world_window(state: UiState, ui, layout: Layout, render: Render) -> UiState:
    """ui: WorldWidgets; render draws the picture (app.ui.world.draw)."""
    if not state.world.show:
        return state
    visible, still_open = ui.begin_world(TITLE, window_rect(layout))
    if visible:
        state = picture(controls(state, ui), ui, render)
    ui.end_window()
    return state if still_open else state.with_(world=state.world.with_(show=False))


def view_gizmo_drawn(state: UiState) -> bool:
    """The gizmo is drawn over the main 3D view: asked for, one picture only
    (not over compare panes), and a light selected to put it on."""
    return (state.world.gizmo_in_view and state.analysis.view_mode == SINGLE
            and 0 <= state.selected_light < len(state.scene.lights))


def view_gizmo(state: UiState, ui, layout: Layout) -> UiState:
    """The gizmo over the main 3D view, where view_gizmo_drawn."""
    if not view_gizmo_drawn(state):
        return state
    _, _, width, height = layout.viewport()
    ui.begin_overlay(layout.view_rect)
    camera = state.scene.camera
    state = light_gizmo(state, ui, "view", view_matrix(camera), projection_matrix(camera, width, height),
                        layout.view_rect)
    ui.end_overlay()
    return state


def world_menu_item(state: UiState, ui) -> UiState:
    """View menu: World view, checked while open."""
    if ui.menu_item("World view", selected=state.world.show):
        state = state.with_(world=state.world.with_(show=not state.world.show))
    return state
