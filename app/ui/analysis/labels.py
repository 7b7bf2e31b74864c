"""Labels over the 3D view: each compare pane's mode or contrast side (and
the frame time of all the panes), the wipe's two sides, the error view's
colour legend and numbers, and N, L, V, R at the tips of the probe's arrows.
ui: AnalysisWidgets (window units)."""
from __future__ import annotations

import numpy as np

from app.accuracy.heat_map import full_scale, heat_lut, legend_ticks
from app.accuracy.reference import reference_words
from app.model.transforms import projection_matrix
from app.model.probe_arrows import arrow_length, eye_to_pixel, probe_arrows
from app.ui.analysis.contrast_rows import difference_title, side_labels
from app.ui.analysis.view_rows import TERM_LABELS
from app.ui.state.analysis import COMPARE, ERROR, TERMS, VARY, WIPE
from app.ui.layout import Layout
from app.ui.analysis.view_rows import error_text
from app.ui.state.shading import SHADING_LABELS
from app.ui.view.panes import pixel_to_window, view_panes
from app.ui.state.ui_state import FrameStats, UiState, frame_time

MARGIN = 8.0
LINE = 22.0   # a label's height and a little
LEGEND_SIZE = (260.0, 14.0)
LEGEND_STEPS = 64
FRAME_COLOUR = (0.55, 0.55, 0.6)
PICKED_COLOUR = (1.0, 0.8, 0.25)   # the enlarged terms pane's small one


def panes_time(stats: FrameStats, count: int) -> str:
    """The panes (three modes, or a contrast pair's two) are drawn in one frame
    and timed together: a finish per pane would stall the pipeline and make
    the frame slower than it is."""
    return f"all {count} panes, one frame: {frame_time(stats)}"


def compare_labels(state: UiState, ui, layout: Layout) -> None:
    analysis = state.analysis
    panes = view_panes(layout, analysis)
    sides = side_labels(state.scene, analysis)
    if analysis.compare_layout == WIPE:
        x, y, w, _ = panes[0].rect
        left, right = (sides or tuple(SHADING_LABELS[m] for m in analysis.wipe_modes))[:2]
        split = x + analysis.wipe_split * w
        ui.label(x + MARGIN, y + MARGIN, left)
        ui.label(split + MARGIN, y + MARGIN, right)
        return
    for pane in panes:
        x, y, _, _ = pane.rect
        if analysis.contrast == VARY:
            ui.frame(pane.rect, FRAME_COLOUR)
        if pane.side is not None and sides is not None:
            ui.label(x + MARGIN, y + MARGIN, sides[pane.side])
        else:
            ui.label(x + MARGIN, y + MARGIN, SHADING_LABELS[pane.shading])
    x, y, _, h = layout.view_rect
    ui.label(x + MARGIN, y + h - 3 * MARGIN, panes_time(state.stats, len(panes)))


def terms_labels(state: UiState, ui, layout: Layout) -> None:
    """Each terms pane framed and named by its equation: (1) ambient, (2)
    diffuse, (4) specular, (6) sum; the picked one's small pane framed in gold."""
    panes = view_panes(layout, state.analysis)
    picked = state.analysis.terms_pane
    for index, pane in enumerate(panes):
        small_of_picked = len(panes) > 4 and index > 0 and pane.term == picked
        ui.frame(pane.rect, PICKED_COLOUR if small_of_picked else FRAME_COLOUR)
        x, y, _, _ = pane.rect
        ui.label(x + MARGIN, y + MARGIN, TERM_LABELS[pane.term])
    x, y, _, h = layout.view_rect
    at = y + MARGIN + LINE if picked else y + h - 3 * MARGIN   # clear of the small panes
    ui.label(x + MARGIN, at, "ambient + diffuse + specular = sum (before clamping)")


def error_legend(state: UiState, ui, layout: Layout) -> None:
    x, y, w, h = layout.view_rect
    analysis = state.analysis
    ui.label(x + MARGIN, y + MARGIN, f"Error: {difference_title(state.scene, analysis)}")
    if side_labels(state.scene, analysis) is None:  # the shading modes' error: against the finer surface
        triangles = state.mesh.triangles if state.mesh else None
        ui.label(x + MARGIN, y + MARGIN + LINE, f"Reference: {reference_words(state.scene.mesh, triangles)}")
    scale = full_scale(analysis.error_scale, analysis.error)
    colours = heat_lut()[np.linspace(0, len(heat_lut()) - 1, LEGEND_STEPS).round().astype(int)]
    ticks = [(level / scale, str(level)) for level in legend_ticks(scale)]
    if analysis.error is not None and analysis.error.max_level > scale:   # the top colour is saturated
        ticks[-1] = (1.0, f"{scale}+")
    bar_w, bar_h = min(LEGEND_SIZE[0], w - 4 * MARGIN), LEGEND_SIZE[1]
    rect = (x + 2 * MARGIN, y + h - 4 * MARGIN - bar_h, bar_w, bar_h)
    named = {"auto": f"scale: 99th percentile ({scale})", "max": f"scale: max ({scale})"}.get(analysis.error_scale)
    caption = "levels (8-bit)" + (f", {named}" if named else "")
    ui.colour_bar(rect, colours, ticks, f"{caption}.  " + error_text(analysis.error))


def probe_labels(state: UiState, ui, layout: Layout) -> None:
    analysis = state.analysis
    probe, at = analysis.probe, analysis.probe_at
    panes = view_panes(layout, analysis)
    if probe is None or at is None or at.pane >= len(panes):
        return
    pane = panes[at.pane]
    projection = projection_matrix(state.scene.camera, *pane.size)
    length = arrow_length(probe)
    for arrow in probe_arrows(probe):
        tip = eye_to_pixel(arrow.tip(1.08 * length), projection, *pane.size)
        if tip is not None:
            x, y = pixel_to_window(layout, pane, *tip)
            ui.label(x - 4.0, y - 8.0, arrow.label, arrow.colour)


def view_overlay(state: UiState, ui, layout: Layout) -> UiState:
    """Everything drawn over the 3D view this frame; changes nothing."""
    mode = state.analysis.view_mode
    if mode == COMPARE:
        compare_labels(state, ui, layout)
    elif mode == TERMS:
        terms_labels(state, ui, layout)
    elif mode == ERROR:
        error_legend(state, ui, layout)
    probe_labels(state, ui, layout)
    return state
