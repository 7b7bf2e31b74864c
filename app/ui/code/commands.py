"""The View menu's items for the code view and the shader lab."""
from __future__ import annotations

from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets

CODE_VIEW, SHADER_LAB = "Code view", "Shader lab"


def code_menu_items(state: UiState, ui: Widgets) -> UiState:
    if ui.menu_item(CODE_VIEW, selected=state.code.show):  # checked while open, as the other windows' items
        state = state.with_(code=state.code.with_(show=not state.code.show))
    ui.tooltip("The GLSL drawing this frame, its uniforms and formula (6) at the probed pixel")
    if ui.menu_item(SHADER_LAB, selected=state.lab.show):
        state = state.with_(lab=state.lab.with_(show=not state.lab.show))
    ui.tooltip("Write your own lighting function and see its error against the exact one")
    return state
