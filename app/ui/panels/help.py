"""Help panel: every key and mouse gesture, in a window of its own (F1)."""
from __future__ import annotations

from app.ui.state.keys import BINDINGS, MOUSE
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets


def help_panel(state: UiState, ui: Widgets) -> UiState:
    """Shown while state.show_help; its close button hides it."""
    if not state.show_help:
        return state
    visible, still_open = ui.begin_window("Help")
    if visible:
        for binding in BINDINGS:
            ui.key_row(binding.shown(), binding.description)
        ui.separator()
        for gesture, effect in MOUSE:
            ui.key_row(gesture, effect)
        ui.text("Keys act when no text field has the keyboard; the mouse works "
                "the view when it is not over a panel.", dim=True)
    ui.end_window()
    return state if still_open else state.with_(show_help=False)
