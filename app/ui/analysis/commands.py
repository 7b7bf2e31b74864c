"""Keys, menu items and help lines of the analysis tools: V cycles the view
(single, compare, error), P switches the probe tool."""
from __future__ import annotations

from app.ui.analysis.state import VIEW_LABELS, VIEW_MODES
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets

# (name, key as shown, description), made into app.ui.state.commands.Command there.
ANALYSIS_COMMANDS = (
    ("view_mode", "V", "Next view: single, compare (flat | Gouraud | Phong), error map"),
    ("probe_tool", "P", "Probe tool on/off: left click probes a point instead of orbiting"),
)
ANALYSIS_MOUSE_HELP = (
    ("Alt + left click", "probe the point under the pointer (see the Analysis window)"),
    ("Drag the wipe's divider", "move it (View: Compare as Wipe)"),
)
_KEYS = {"V": "view_mode", "P": "probe_tool"}


def analysis_keys(keys) -> dict:
    """{key code: command} for the backend's key codes (missing keys skipped)."""
    return {getattr(keys, name): command for name, command in _KEYS.items() if hasattr(keys, name)}


def next_view_mode(mode: str) -> str:
    return VIEW_MODES[(VIEW_MODES.index(mode) + 1) % len(VIEW_MODES)]


def run_analysis_command(state: UiState, name: str) -> UiState:
    analysis = state.analysis
    if name == "view_mode":
        return state.with_(analysis=analysis.with_(view_mode=next_view_mode(analysis.view_mode)))
    tool = not analysis.probe_tool
    return state.with_(analysis=analysis.with_(probe_tool=tool, show_window=analysis.show_window or tool))


def analysis_menu_items(state: UiState, ui: Widgets) -> UiState:
    """View menu: the three views and the probe tool."""
    for mode in VIEW_MODES:
        if ui.menu_item(f"{VIEW_LABELS[mode]} view", "V"):
            state = state.with_(analysis=state.analysis.with_(view_mode=mode))
    if ui.menu_item("Probe tool", "P"):
        state = run_analysis_command(state, "probe_tool")
    if ui.menu_item("Analysis window"):
        state = state.with_(analysis=state.analysis.with_(show_window=not state.analysis.show_window))
    return state
