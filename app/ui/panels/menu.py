"""The menu bar's menus: File, View, Help."""
from __future__ import annotations

import os

from app.ui.analysis.commands import analysis_menu_items
from app.ui.state.commands import run_command
from app.ui.state.ui_state import CHOOSE, OPEN, OPEN_MESH, SAVE_SCENE, SCREENSHOT, UiState
from app.ui.widgets import Widgets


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
    if ui.menu_item("Open...", "Ctrl+O"):
        state = run_command(state, "open")
    state = recent_menu(state, ui)
    if ui.menu_item("Open mesh..."):
        state = state.ask(CHOOSE, OPEN_MESH)
    ui.separator()
    if ui.menu_item("Save scene", "Ctrl+S"):
        state = run_command(state, "save_scene")
    if ui.menu_item("Save scene as..."):
        state = state.ask(CHOOSE, SAVE_SCENE)
    ui.separator()
    if ui.menu_item("Screenshot", "F12"):
        state = state.ask(SCREENSHOT)
    if ui.menu_item("Screenshot with panels"):
        state = state.ask(SCREENSHOT, include_ui=True)
    ui.end_menu()
    return state


def view_menu(state: UiState, ui: Widgets) -> UiState:
    if not ui.begin_menu("View"):
        return state
    for name, label, key in (("flat", "Flat", "1"), ("gouraud", "Gouraud", "2"), ("phong", "Phong", "3")):
        if ui.menu_item(f"{label} shading", key):
            state = run_command(state, name)
    ui.separator()
    if ui.menu_item("Reset camera", "R"):
        state = run_command(state, "reset_camera")
    if ui.menu_item("Frame mesh", "F"):
        state = run_command(state, "frame_mesh")
    ui.separator()
    state = analysis_menu_items(state, ui)
    ui.end_menu()
    return state


def menu_panel(state: UiState, ui: Widgets) -> UiState:
    state = view_menu(file_menu(state, ui), ui)
    if ui.begin_menu("Help"):
        if ui.menu_item("Keys and mouse", "F1"):
            state = run_command(state, "help")
        ui.end_menu()
    return state
