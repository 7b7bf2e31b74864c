"""What the analysis tools' keys and menu items do: V cycles the view
(single, compare, terms, error), P switches the probe tool (the keys: app.ui.state.keys)."""
from __future__ import annotations

from app.ui.state.analysis import CURRENT, COMPARE, SIDE_BY_SIDE, VARY, VIEW_LABELS, VIEW_MODES, AnalysisState
from app.ui.state.keys import key_of
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets

def next_view_mode(mode: str) -> str:
    return VIEW_MODES[(VIEW_MODES.index(mode) + 1) % len(VIEW_MODES)]


def run_analysis_command(state: UiState, name: str) -> UiState:
    analysis = state.analysis
    if name == "view_mode":
        return state.with_(analysis=analysis.with_(view_mode=next_view_mode(analysis.view_mode)))
    tool = not analysis.probe_tool
    return state.with_(analysis=analysis.with_(probe_tool=tool, show_window=analysis.show_window or tool))


OFFERED = ("emerald", "gold", "chrome", "jade")   # beside the current material, first time


def first_materials(current_name: str | None) -> tuple[str, ...]:
    """The current material and three presets other than it."""
    return (CURRENT, *[m for m in OFFERED if m != current_name][:3])


def materials_side_by_side(analysis: AnalysisState, current_name: str | None = None) -> AnalysisState:
    """The compare view with one pane per material (the View panel picks them):
    the ones picked before, else the current one beside three presets."""
    values = analysis.vary_values if analysis.vary_key == "material" else first_materials(current_name)
    if analysis.contrast != VARY and values == AnalysisState().vary_values:
        values = first_materials(current_name)
    return analysis.with_(view_mode=COMPARE, contrast=VARY, compare_layout=SIDE_BY_SIDE, vary_key="material",
                          vary_values=values)


def analysis_menu_items(state: UiState, ui: Widgets) -> UiState:
    """View menu: the three views and the probe tool."""
    for mode in VIEW_MODES:
        if ui.menu_item(f"{VIEW_LABELS[mode]} view", key_of("view_mode"), selected=mode == state.analysis.view_mode):
            state = state.with_(analysis=state.analysis.with_(view_mode=mode))
    materials = state.analysis.view_mode == COMPARE and state.analysis.contrast == VARY
    if ui.menu_item("Materials side by side", selected=materials):
        state = state.with_(analysis=materials_side_by_side(state.analysis, state.scene.material.name))
    if ui.menu_item("Probe tool", key_of("probe_tool"), selected=state.analysis.probe_tool):
        state = run_analysis_command(state, "probe_tool")
    if ui.menu_item("Analysis window", selected=state.analysis.show_window):
        state = state.with_(analysis=state.analysis.with_(show_window=not state.analysis.show_window))
    return state
