"""The status line: GPU frame time and triangle count, always visible, then
the last message (errors in red)."""
from __future__ import annotations

from app.ui.panels.messages import status_message
from app.ui.state.shading import SHADING_LABELS
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets


def _ms(value: float | None) -> str:
    return "…" if value is None else f"{value:.1f} ms"


def frame_summary(state: UiState) -> str:
    """e.g. 'GPU 3D 4.1 ms + UI 0.6 ms | 16,256 triangles | Phong'."""
    stats = state.stats
    triangles = f"{state.mesh.triangles:,} triangles" if state.mesh else "no mesh"
    msaa = f" | MSAA {state.settings.msaa_samples}x" if state.settings.msaa_samples else ""
    partial = " (software GL: timer queries see part of the work)" if stats.partial else ""
    return (f"GPU 3D {_ms(stats.scene_ms)} + UI {_ms(stats.ui_ms)}{partial} | {triangles} | "
            f"{SHADING_LABELS[state.scene.shading]}{msaa}")


def status_panel(state: UiState, ui: Widgets) -> UiState:
    ui.line(frame_summary(state), dim=True)
    if state.status.text:
        ui.same_line()
        state = status_message(state, ui)  # whole, or cut with the rest a hover and a click away
    return state
