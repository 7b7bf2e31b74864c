"""Commands shared by the keyboard, the menu bar and the Help panel."""
from __future__ import annotations

from dataclasses import dataclass, replace

from app.ui.analysis.commands import ANALYSIS_COMMANDS, ANALYSIS_MOUSE_HELP, run_analysis_command
from app.ui.state.ui_state import CHOOSE, FRAME_MESH, OPEN, RESET_CAMERA, SAVE_SCENE, SCREENSHOT, UiState


@dataclass(frozen=True)
class Command:
    name: str
    key: str          # as shown to the user
    description: str


COMMANDS = (
    Command("flat", "1", "Flat shading"),
    Command("gouraud", "2", "Gouraud shading"),
    Command("phong", "3", "Phong shading"),
    Command("screenshot", "F12", "Screenshot of the 3D view (scene embedded)"),
    Command("reset_camera", "R", "Reset the camera (default view, framed on the mesh)"),
    Command("frame_mesh", "F", "Frame the mesh from the current direction"),
    Command("open", "Ctrl+O", "Open a scene, mesh, preset or screenshot"),
    Command("save_scene", "Ctrl+S", "Save the scene"),
    Command("help", "F1", "Show or hide this help"),
    *(Command(*entry) for entry in ANALYSIS_COMMANDS),
)
MOUSE_HELP = (
    ("Left drag", "orbit the camera around its target"),
    ("Right or middle drag", "pan"),
    ("Wheel", "zoom"),
    ("Ctrl or Shift + left drag", "move the selected light around the target"),
    ("Drop a file", "open it (OBJ/PLY/STL/OFF/GLB, scene or preset JSON, our PNGs)"),
    *ANALYSIS_MOUSE_HELP,
)


def save_scene(state: UiState) -> UiState:
    """Save to the current scene file once the user has agreed to (over)write
    it; otherwise ask where first."""
    if state.scene_path and state.scene_path_confirmed:
        return state.ask(SAVE_SCENE, state.scene_path, confirmed=True)
    return state.ask(CHOOSE, SAVE_SCENE)


def run_command(state: UiState, name: str) -> UiState:
    """The state after a command (file work is queued as a request)."""
    if name in ("flat", "gouraud", "phong"):
        return state.with_(scene=replace(state.scene, shading=name))
    if name == "save_scene":
        return save_scene(state)
    if name == "open":
        return state.ask(CHOOSE, OPEN)
    if name == "help":
        return state.with_(show_help=not state.show_help)
    if name in ("view_mode", "probe_tool"):
        return run_analysis_command(state, name)
    simple = {"screenshot": SCREENSHOT, "reset_camera": RESET_CAMERA, "frame_mesh": FRAME_MESH}
    return state.ask(simple[name])
