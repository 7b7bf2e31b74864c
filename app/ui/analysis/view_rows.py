"""The View panel's analysis rows: Single / Compare / Error, the compare
layout (side by side, or a wipe between two modes), and the error view's
numbers and colour-map scale."""
from __future__ import annotations

from app.accuracy.error_stats import ErrorStats
from app.accuracy.heat_map import SCALES
from app.accuracy.reference import reference_words
from app.scene.model import SHADING_MODES
from app.ui.analysis.contrast import SHADING
from app.ui.analysis.contrast_rows import contrast_rows, difference_title
from app.model.lighting import TERMS as TERM_NAMES
from app.ui.state.analysis import (COMPARE, ERROR, SIDE_BY_SIDE, TERMS, VARY, VIEW_LABELS, VIEW_MODES, WIPE,
                                   AnalysisState)
from app.ui.state.shading import SHADING_LABELS
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets

SCALE_LABELS = {s: {"auto": "auto (99th percentile)", "max": "max"}.get(s, f"{s} levels") for s in SCALES}
LAYOUT_LABELS = {SIDE_BY_SIDE: "Side by side", WIPE: "Wipe"}


def error_text(stats: ErrorStats | None) -> str:
    """The numbers under the heat map, in 8-bit levels."""
    if stats is None:
        return "Building the reference mesh (once per mesh), then measuring..."
    if stats.covered == 0:
        return "No pixel shows the mesh."
    return f"RMSE {stats.rmse:.3f}, max {stats.max_level} levels over {stats.covered} pixels"


def _choice(ui: Widgets, label: str, labels: dict, current: str) -> str:
    names = list(labels)
    shown = ui.combo(label, [labels[n] for n in names], labels[current])
    return names[[labels[n] for n in names].index(shown)]


def compare_rows(state: UiState, analysis: AnalysisState, ui: Widgets) -> AnalysisState:
    """What to compare, side by side or as a wipe; a contrast pair's wipe has its two sides fixed."""
    analysis = contrast_rows(state.scene, analysis, ui, "Compare")
    if analysis.contrast == VARY:   # 2–4 panes: side by side only
        return analysis.with_(compare_layout=SIDE_BY_SIDE)
    layout = _choice(ui, "Compare as", LAYOUT_LABELS, analysis.compare_layout)
    analysis = analysis.with_(compare_layout=layout)
    if layout != WIPE:
        return analysis
    if analysis.contrast != SHADING:
        ui.text("Drag the divider in the view.", dim=True)
        return analysis
    left = _choice(ui, "Left of divider", {m: SHADING_LABELS[m] for m in SHADING_MODES}, analysis.wipe_modes[0])
    right = _choice(ui, "Right of divider", {m: SHADING_LABELS[m] for m in SHADING_MODES}, analysis.wipe_modes[1])
    ui.text("Drag the divider in the view.", dim=True)
    return analysis.with_(wipe_modes=(left, right))


def reference_text(scene, triangles: int | None = None) -> str:
    """What the error map measures against (app.accuracy.reference), in words."""
    mode = SHADING_LABELS[scene.shading]
    return (f"|{mode} - Phong (per fragment) on the finer surface|, largest channel. "
            f"Reference: {reference_words(scene.mesh, triangles)}.")


def error_rows(state: UiState, analysis: AnalysisState, ui: Widgets) -> AnalysisState:
    ui.text(reference_text(state.scene, state.mesh.triangles if state.mesh else None), dim=True)
    ui.text(error_text(analysis.error))
    scale = _choice(ui, "Colour scale", SCALE_LABELS, analysis.error_scale)
    return analysis.with_(error_scale=scale)


def measure_rows(state: UiState, analysis: AnalysisState, ui: Widgets) -> AnalysisState:
    """What the error view measures: the shading mode against its reference
    (error_rows), or a contrast pair's |mistake - correct| / |option - lecture|."""
    analysis = contrast_rows(state.scene, analysis, ui, "Measure")
    if analysis.contrast == SHADING:
        return error_rows(state, analysis, ui)
    ui.text(f"{difference_title(state.scene, analysis)}, largest channel", dim=True)
    ui.text(error_text(analysis.error))
    scale = _choice(ui, "Colour scale", SCALE_LABELS, analysis.error_scale)
    return analysis.with_(error_scale=scale)


# Each pane of the terms view and the lecture's equation it shows.
TERM_EQUATIONS = {"ambient": 1, "diffuse": 2, "specular": 4, "sum": 6}
TERM_LABELS = {t: f"({TERM_EQUATIONS[t]}) {t}" for t in TERM_NAMES}
ALL_FOUR = "all four"


def terms_rows(analysis: AnalysisState, ui: Widgets) -> AnalysisState:
    """Which pane is enlarged (double-click a pane in the view does the same)."""
    labels = {ALL_FOUR: "All four, equal", **TERM_LABELS}
    picked = _choice(ui, "Enlarge", labels, analysis.terms_pane or ALL_FOUR)
    ui.text("Double-click a pane to enlarge it, again to go back.", dim=True)
    return analysis.with_(terms_pane=None if picked == ALL_FOUR else picked)


def view_mode_rows(state: UiState, ui: Widgets) -> UiState:
    """Single / Compare / Error (key V cycles) and each mode's options."""
    analysis = state.analysis
    labels = [VIEW_LABELS[m] for m in VIEW_MODES]
    chosen = ui.radio("view mode", labels, VIEW_LABELS[analysis.view_mode])
    edited = analysis.with_(view_mode=VIEW_MODES[labels.index(chosen)])
    if edited.view_mode == COMPARE:
        edited = compare_rows(state, edited, ui)
    elif edited.view_mode == TERMS:
        edited = terms_rows(edited, ui)
    elif edited.view_mode == ERROR:
        edited = measure_rows(state, edited, ui)
    return state if edited == analysis else state.with_(analysis=edited)
