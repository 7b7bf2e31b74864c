"""The Analysis window: the probed point's numbers and the live plots, in a
movable window first placed along the right edge of the 3D view. Opened
from the View panel or by probing; closing it ends the probe tool."""
from __future__ import annotations

from app.ui.layout import Layout
from app.ui.analysis.curves_panel import curves_panel
from app.ui.analysis.labels import view_overlay
from app.ui.analysis.probe_panel import probe_panel
from app.ui.state.ui_state import UiState

WINDOW_WIDTH = 370.0
MARGIN = 8.0
TITLE = "Analysis"


def window_rect(layout: Layout) -> tuple[float, float, float, float]:
    """Where the window first appears: the view's right edge, full height."""
    x, y, w, h = layout.view_rect
    width = min(WINDOW_WIDTH, max(120.0, w - 2 * MARGIN))
    return x + w - width - MARGIN, y + MARGIN, width, max(120.0, h - 2 * MARGIN)


def analysis_window(state: UiState, ui, layout: Layout) -> UiState:
    """ui: AnalysisWidgets."""
    if not state.analysis.show_window:
        return state
    visible, still_open = ui.begin_float(TITLE, window_rect(layout))
    if visible:
        state = curves_panel(probe_panel(state, ui), ui)
    ui.end_window()
    if still_open:
        return state
    return state.with_(analysis=state.analysis.with_(show_window=False, probe_tool=False))


def analysis_windows(state: UiState, ui, layout: Layout) -> UiState:
    """The labels over the 3D view, then the Analysis window: the feature's window each frame."""
    return analysis_window(view_overlay(state, ui, layout), ui, layout)
