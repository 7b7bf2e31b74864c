"""The sweep the Sweep window's pickers describe, built and validated by
app.sweep.plan exactly as the command line's would be."""
from __future__ import annotations

from app.scene.errors import SceneError
from app.scene.model import ImageSize, Scene
from app.sweep.plan import MAX_VARIED_KEYS, Cell, Sweep, cells, checked_cells
from app.sweep.sheet import check_sheet
from app.ui.sweep.params import make_vary, parameter
from app.ui.state.sweep import NO_ROWS, SweepState

CELL_SIZES = (16, 1024)  # a thumbnail's width and height, pixels: readable, and a sheet that fits memory


def planned_sweep(setup: SweepState, base: Scene, light: int) -> Sweep:
    """The Sweep of the picked parameters over `base`; SceneError (one line)
    when a value, a combination, the cell size or the sheet does not fit."""
    axes = [(setup.columns, setup.column_values)]
    if setup.rows != NO_ROWS:
        axes.append((setup.rows, setup.row_values))
    varies = tuple(make_vary(parameter(label), values, base, light) for label, values in axes[:MAX_VARIED_KEYS])
    if len(varies) == 2 and varies[0].key == varies[1].key:
        raise SceneError("Sweep", varies[1].key, "is varied along both the columns and the rows")
    lo, hi = CELL_SIZES
    width, height = setup.cell_size
    if not (lo <= width <= hi and lo <= height <= hi):
        raise SceneError("Sweep", "cell size", f"expected width and height from {lo} to {hi}, got {width}x{height}")
    sweep = Sweep(base, varies, ImageSize(width, height))
    # As the command line: not too many cells, each a valid scene, and a sheet
    # that Save sheet… can compose, all before anything renders.
    check_sheet(sweep, checked_cells(sweep, "Sweep"), "Sweep")
    return sweep


def cell_at(sweep: Sweep, index: tuple[int, int]) -> Cell:
    row, column = index
    return cells(sweep)[row * sweep.shape[1] + column]


def cell_caption(sweep: Sweep, index: tuple[int, int]) -> str:
    """`key = value` of the cell's column (and row)."""
    row, column = index
    parts = [f"{sweep.columns.key} = {sweep.columns.labels[column]}"]
    if sweep.rows:
        parts.append(f"{sweep.rows.key} = {sweep.rows.labels[row]}")
    return ", ".join(parts)
