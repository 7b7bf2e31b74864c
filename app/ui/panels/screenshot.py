"""Screenshot panel: where shots go, at what size, and the buttons."""
from __future__ import annotations

from dataclasses import replace

from app.ui.state.keys import key_of
from app.ui.state.ui_state import CHOOSE, SCREENSHOT, SET_SCREENSHOT_DIR, UiState
from app.ui.widgets import Widgets
from app.scene.validate import DEFAULT_MAX_SIZE

VIEW_SIZE, CUSTOM_SIZE = "3D view size", "Custom"
DEFAULT_CUSTOM = (1920, 1080)
MAX_SIDE = DEFAULT_MAX_SIZE


def size_rows(state: UiState, ui: Widgets) -> UiState:
    settings = state.settings
    mode = ui.radio("size", (VIEW_SIZE, CUSTOM_SIZE),
                    VIEW_SIZE if settings.screenshot_size is None else CUSTOM_SIZE)
    size = None if mode == VIEW_SIZE else (settings.screenshot_size or DEFAULT_CUSTOM)
    if size is not None:
        width, height = ui.input_int2("Width x height", size)
        size = (max(1, min(MAX_SIDE, int(width))), max(1, min(MAX_SIDE, int(height))))
    if size != settings.screenshot_size:
        state = state.with_(settings=replace(settings, screenshot_size=size))
    return state


def capture_panel(state: UiState, ui: Widgets) -> UiState:
    if not ui.header("Screenshot", default_open=False):
        return state
    ui.text(f"Folder: {state.settings.screenshot_dir}", dim=True)
    if ui.button("Change folder..."):
        state = state.ask(CHOOSE, SET_SCREENSHOT_DIR)
    state = size_rows(state, ui)
    if ui.button(f"Screenshot ({key_of('screenshot')})"):
        state = state.ask(SCREENSHOT)
    ui.tooltip("The 3D view without panels, the scene embedded in the PNG")
    ui.same_line()
    if ui.button("Whole window"):
        state = state.ask(SCREENSHOT, include_ui=True)
    ui.tooltip("The window as shown, panels included (at the window's size)")
    return state
