"""What each command does, for the keyboard, the menu bar and the Help
panel alike (which key runs which: app.ui.state.keys)."""
from __future__ import annotations

from dataclasses import replace

from app.scene.model import SHADING_MODES
from app.ui.state import features
from app.ui.state.ui_state import (CANCEL_LOAD, CHOOSE, FRAME_MESH, OPEN, QUIT, RESET_CAMERA, SAVE_SCENE,
                                   SCREENSHOT, UiState)


def save_scene(state: UiState) -> UiState:
    """Save to the current scene file once the user has agreed to (over)write
    it; otherwise ask where first."""
    if state.scene_path and state.scene_path_confirmed:
        return state.ask(SAVE_SCENE, state.scene_path, confirmed=True)
    return state.ask(CHOOSE, SAVE_SCENE)


def run_command(state: UiState, name: str) -> UiState:
    """The state after a command (file work is queued as a request)."""
    if name in SHADING_MODES:
        return state.with_(scene=replace(state.scene, shading=name))
    if name == "save_scene":
        return save_scene(state)
    if name == "open":
        return state.ask(CHOOSE, OPEN)
    if name == "help":
        return state.with_(show_help=not state.show_help)
    feature_command = features.command(name)  # e.g. the analysis tools' view_mode, probe_tool
    if feature_command:
        return feature_command(state, name)
    simple = {"quit": QUIT, "screenshot": SCREENSHOT, "reset_camera": RESET_CAMERA, "frame_mesh": FRAME_MESH,
              "cancel_load": CANCEL_LOAD}
    return state.ask(simple[name])
