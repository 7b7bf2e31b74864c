"""Shading panel: where the lighting model is evaluated."""
from __future__ import annotations

from dataclasses import replace

from app.scene.model import SHADING_MODES
from app.ui.state.shading import SHADING_HINTS, SHADING_LABELS
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets

def shading_panel(state: UiState, ui: Widgets) -> UiState:
    """Flat / Gouraud / Phong (keys 1, 2, 3) and two-sided lighting."""
    scene = state.scene
    if not ui.header("Shading"):
        return state
    labels = [SHADING_LABELS[m] for m in SHADING_MODES]
    chosen = ui.radio("shading", labels, SHADING_LABELS[scene.shading])
    shading = SHADING_MODES[labels.index(chosen)]
    ui.text(f"Evaluated {SHADING_HINTS[shading]}.", dim=True)
    two_sided = ui.checkbox("Two-sided lighting", scene.two_sided)
    ui.tooltip("Light back faces with the normal flipped (as OpenGL's two-sided lighting)")
    if (shading, two_sided) == (scene.shading, scene.two_sided):
        return state
    return state.with_(scene=replace(scene, shading=shading, two_sided=two_sided))
