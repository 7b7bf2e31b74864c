"""What each command does, for the keyboard, the menu bar and the Help
panel alike (which key runs which: app.ui.state.keys)."""
from __future__ import annotations

from dataclasses import replace

from app.scene.model import SHADING_MODES
from app.ui.state import features
from app.ui.state.ui_state import (CANCEL_LOAD, CHOOSE, FRAME_MESH, OPEN, QUIT, RESET_CAMERA, SAVE_SCENE,
                                   SCREENSHOT, Request, UiState)
from app.ui.state.history import redone, shown_scene, undone


def save_scene(state: UiState) -> UiState:
    """Save to the current scene file once the user has agreed to (over)write
    it; otherwise ask where first."""
    if state.scene_path and state.scene_path_confirmed:
        return state.ask(SAVE_SCENE, state.scene_path, confirmed=True)
    return state.ask(CHOOSE, SAVE_SCENE)


def save_then(state: UiState, then: Request) -> UiState:
    """The unsaved-changes question's Save: save the scene to its file (asking
    before replacing one the user has not saved to yet), then do what was
    asked, only once the file is written. With no scene file yet the chooser
    asks where, and the user asks once more."""
    if not state.scene_path:
        return state.ask(CHOOSE, SAVE_SCENE)
    return state.ask(SAVE_SCENE, state.scene_path, confirmed=state.scene_path_confirmed,
                     then=replace(then, confirmed=False))


def step_history(state: UiState, name: str) -> UiState:
    """Undo or redo one step: the scene as it was before (after) it, said in the status line."""
    history = state.history
    label = history.undo_label if name == "undo" else history.redo_label
    if label is None:
        return state.report(f"Nothing to {name}")
    history = undone(history) if name == "undo" else redone(history)
    scene = shown_scene(history)
    selected = min(state.selected_light, len(scene.lights) - 1)
    verb = "Undone" if name == "undo" else "Redone"
    return state.with_(scene=scene, history=history, selected_light=selected).report(f"{verb}: {label}")


def run_command(state: UiState, name: str) -> UiState:
    """The state after a command (file work is queued as a request)."""
    if name in SHADING_MODES:
        return state.with_(scene=replace(state.scene, shading=name))
    if name in ("undo", "redo"):
        return step_history(state, name)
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
