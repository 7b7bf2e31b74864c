"""The menu bar's menus: File, Edit, View, Help."""
from __future__ import annotations

import os

from app.scene.model import SHADING_MODES
from app.ui.state import features
from app.ui.state.commands import run_command
from app.ui.state.keys import key_of
from app.ui.state.shading import SHADING_LABELS
from app.ui.state.ui_state import EXPORT_GLSL
from app.ui.state.ui_state import CHOOSE, OPEN, OPEN_MESH, SAVE_SCENE, SCREENSHOT, UiState
from app.ui.widgets import Widgets


def command_item(state: UiState, ui: Widgets, label: str, command: str, selected: bool = False) -> UiState:
    """A menu item that runs a key's command, its key shown beside it."""
    return run_command(state, command) if ui.menu_item(label, key_of(command), selected=selected) else state


def recent_menu(state: UiState, ui: Widgets) -> UiState:
    if not ui.begin_menu("Open recent"):
        return state
    if not state.settings.recent:
        ui.menu_item("(none yet)", enabled=False)
    for path in state.settings.recent:
        if ui.menu_item(f"{os.path.basename(path)}##{path}"):
            state = state.ask(OPEN, path)
        ui.tooltip(path)
    ui.end_menu()
    return state


def file_menu(state: UiState, ui: Widgets) -> UiState:
    if not ui.begin_menu("File"):
        return state
    state = command_item(state, ui, "Open...", "open")
    state = recent_menu(state, ui)
    if ui.menu_item("Open mesh..."):
        state = state.ask(CHOOSE, OPEN_MESH)
    ui.separator()
    state = command_item(state, ui, "Save scene", "save_scene")
    if ui.menu_item("Save scene as..."):
        state = state.ask(CHOOSE, SAVE_SCENE)
    ui.separator()
    state = command_item(state, ui, "Screenshot", "screenshot")
    if ui.menu_item("Screenshot with panels"):
        state = state.ask(SCREENSHOT, include_ui=True)
    ui.separator()
    if ui.menu_item("Export GLSL..."):
        state = state.ask(CHOOSE, EXPORT_GLSL)
    ui.separator()
    state = command_item(state, ui, "Quit", "quit")
    ui.end_menu()
    return state


def edit_menu(state: UiState, ui: Widgets) -> UiState:
    """Undo and redo, each naming the change it takes back (app.ui.state.history)."""
    if not ui.begin_menu("Edit"):
        return state
    for command, label in (("undo", state.history.undo_label), ("redo", state.history.redo_label)):
        text = f"{command.capitalize()} {label}" if label else command.capitalize()
        if ui.menu_item(f"{text}###{command}", key_of(command), enabled=label is not None):
            state = run_command(state, command)
    ui.end_menu()
    return state


def view_menu(state: UiState, ui: Widgets) -> UiState:
    if not ui.begin_menu("View"):
        return state
    for mode in SHADING_MODES:
        state = command_item(state, ui, f"{SHADING_LABELS[mode]} shading", mode, mode == state.scene.shading)
    ui.separator()
    state = command_item(state, ui, "Reset camera", "reset_camera")
    state = command_item(state, ui, "Frame mesh", "frame_mesh")
    # Each feature's items (app.ui.state.features). A window's item is checked while it is open and
    # closes it, as the Analysis window's.
    for feature in features.registered():
        if feature.menu:
            if feature.menu_separator:
                ui.separator()
            state = feature.menu(state, ui)
    ui.end_menu()
    return state


def menu_panel(state: UiState, ui: Widgets) -> UiState:
    state = view_menu(edit_menu(file_menu(state, ui), ui), ui)
    if ui.begin_menu("Help"):
        state = command_item(state, ui, "Keys and mouse", "help")
        if ui.menu_item("Messages"):
            state = state.with_(show_messages=True)
        for feature in features.registered():
            if feature.help_menu:
                state = feature.help_menu(state, ui)
        ui.end_menu()
    return state
