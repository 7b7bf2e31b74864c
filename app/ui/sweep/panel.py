"""The Sweep window: pick a parameter for the columns (and one for the rows)
and their values, Render, and watch the grid fill in; clicking a cell adopts
its scene, Save sheet… writes the PNG `lighting-explorer sweep` would.
(UiState, SweepWidgets) -> UiState; the SweepController does the rendering."""
from __future__ import annotations

from dataclasses import replace

from app.scene.errors import SceneError
from app.sweep.plan import Sweep
from app.ui.state.ui_state import CHOOSE, UiState
from app.ui.sweep.params import parameter, sweep_parameters
from app.ui.sweep.plan_of import cell_at, cell_caption, planned_sweep
from app.ui.state.sweep import CANCEL, NO_ROWS, SAVE_SHEET, START, SweepState
from app.ui.widgets import float_window
from app.ui.layout import Layout

TITLE = "Sweep"
MARGIN = 8.0
FIRST_SIZE = (720.0, 560.0)


def window_rect(layout: Layout) -> tuple[float, float, float, float]:
    """Where the window first appears: the 3D view's top left."""
    x, y, w, h = layout.view_rect
    return x + MARGIN, y + MARGIN, min(FIRST_SIZE[0], w - 2 * MARGIN), min(FIRST_SIZE[1], h - 2 * MARGIN)


def axis_picker(setup: SweepState, ui, which: str) -> SweepState:
    """The parameter of one axis and its values; a new parameter brings its own values."""
    field, values_field = ("columns", "column_values") if which == "columns" else ("rows", "row_values")
    labels = [p.label for p in sweep_parameters()]
    options = labels if which == "columns" else [NO_ROWS, *labels]
    current = getattr(setup, field)
    chosen = ui.combo(f"{which.capitalize()}##{which}", options, current)
    if chosen != current:
        values = parameter(chosen).values if chosen != NO_ROWS else ""
        setup = replace(setup, **{field: chosen, values_field: values})
    if chosen != NO_ROWS and parameter(chosen).mistake is None:
        values = ui.input_text(f"Values##{which}", getattr(setup, values_field))
        setup = replace(setup, **{values_field: values})
    return setup


def start(state: UiState) -> UiState:
    """Render pressed: the sweep built and validated here, run by the controller."""
    setup = state.sweep
    try:
        plan = planned_sweep(setup, state.scene, state.selected_light)
    except SceneError as exc:
        return state.with_(sweep=setup.with_(error=str(exc)))
    rows, columns = plan.shape
    return state.with_(sweep=setup.with_(plan=plan, command=START, error="", finished=0, thumbnails=(),
                                         running=True)).report(f"Sweep: rendering {rows * columns} cells")


def controls(state: UiState, ui) -> UiState:
    setup = axis_picker(axis_picker(state.sweep, ui, "columns"), ui, "rows")
    setup = setup.with_(cell_size=ui.input_int2("Cell size", setup.cell_size))
    state = state.with_(sweep=setup)
    if ui.button("Render"):
        state = start(state)
    ui.same_line()
    if state.sweep.running and ui.button("Cancel##sweep"):
        state = state.with_(sweep=state.sweep.with_(command=CANCEL))
    if state.sweep.complete:
        if ui.button("Save sheet..."):
            state = state.ask(CHOOSE, SAVE_SHEET)
    if state.sweep.error:
        ui.text(state.sweep.error, error=True)
    return state


def progress(setup: SweepState, ui) -> None:
    rows, columns = setup.plan.shape
    total = rows * columns
    word = "rendering" if setup.running else ("done" if setup.finished == total else "stopped")
    ui.progress(setup.finished / total, f"{setup.finished} / {total} {word}")


def adopt(state: UiState, plan: Sweep, index: tuple[int, int]) -> UiState:
    """The cell's scene becomes the window's (at the window's image size)."""
    scene = cell_at(plan, index).scene.with_(image=state.scene.image)
    light = min(state.selected_light, len(scene.lights) - 1)
    return state.with_(scene=scene, selected_light=light).report(f"Adopted {cell_caption(plan, index)}")


CELL_PADDING = 18.0   # a cell beside its content: the image button's frame and the table's cell padding (imgui default style)
MIN_SCALE = 0.1


def fitted_size(size: tuple[int, int], column_captions, row_captions, width: float, measure) -> tuple[int, int]:
    """The thumbnails' shown size for a sheet that fits `width`: each column as
    wide as its thumbnail or its caption, the row labels' column beside them;
    never larger than the cells are rendered, and at least MIN_SCALE of them
    (then the sheet scrolls)."""
    label_w = max([measure(c) for c in row_captions] + [0.0]) + CELL_PADDING
    caption_w = [measure(c) + CELL_PADDING for c in column_captions]
    scale = 1.0
    while scale > MIN_SCALE:
        total = label_w + sum(max(size[0] * scale + CELL_PADDING, c) for c in caption_w)
        if total <= width:
            break
        scale *= 0.95
    scale = max(scale, MIN_SCALE)
    return max(1, int(size[0] * scale)), max(1, int(size[1] * scale))


def grid(state: UiState, ui) -> UiState:
    """Column labels on top, row labels on the left, a thumbnail per cell: fitted
    to the window's width, or at full size in a region that scrolls both ways."""
    setup, plan = state.sweep, state.sweep.plan
    rows, columns = plan.shape
    ui.text(f"Columns: {plan.columns.key}" + (f"    Rows: {plan.rows.key}" if plan.rows else ""), dim=True)
    fit = ui.checkbox("Fit to window", setup.fit)
    if fit != setup.fit:
        state = state.with_(sweep=setup.with_(fit=fit))
    size = (plan.size.width, plan.size.height)
    if fit:
        size = fitted_size(size, plan.columns.labels, plan.rows.labels if plan.rows else (), ui.avail_width(),
                           ui.text_width)
    ui.begin_scroll("##sheet_area")
    state = _cells(state, ui, plan, size)
    ui.end_scroll()
    return state


def _cells(state: UiState, ui, plan: Sweep, size: tuple[int, int]) -> UiState:
    setup = state.sweep
    rows, columns = plan.shape
    if not ui.begin_grid("##sheet", columns + 1):
        return state
    ui.next_cell()
    for label in plan.columns.labels:
        ui.next_cell()
        ui.caption(label)
    for row in range(rows):
        ui.next_cell()
        ui.caption(plan.rows.labels[row] if plan.rows else "")
        for column in range(columns):
            ui.next_cell()
            if ui.thumbnail(f"##cell{row},{column}", setup.thumbnail((row, column)), size):
                state = adopt(state, plan, (row, column))
            ui.tooltip(cell_caption(plan, (row, column)))
    ui.end_grid()
    return state


def sweep_window(state: UiState, ui, layout: Layout) -> UiState:
    """ui: SweepWidgets."""
    if not state.sweep.show:
        return state
    return float_window(state, ui, TITLE, window_rect(layout), lambda s: window_contents(s, ui),
                        lambda s: s.with_(sweep=s.sweep.with_(show=False)))


def window_contents(state: UiState, ui) -> UiState:
    """The controls, then (once planned) the progress and the grid."""
    state = controls(state, ui)
    if state.sweep.plan is not None:
        progress(state.sweep, ui)
        state = grid(state, ui)
    return state


def sweep_menu_item(state: UiState, ui) -> UiState:
    """View menu: Sweep..., checked while open."""
    if ui.menu_item("Sweep...", selected=state.sweep.show):
        state = state.with_(sweep=state.sweep.with_(show=not state.sweep.show))
    return state
