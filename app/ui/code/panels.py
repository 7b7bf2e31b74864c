"""The code view's panels as functions of (state, rows, widgets): the uniform
table (its scene values draggable) and the probed pixel's formula (6).
`ui` is a CodeWidgets: Widgets with a table and a formula."""
from __future__ import annotations

from typing import Protocol

from app.ui.code.formula import (GENERAL_LATEX, GENERAL_TEXT, formula_terms, not_formula_six, term_latex,
                                 term_text, total_latex, total_text)
from app.ui.code.uniform_rows import ATTENUATION, CONE, EXPONENT, POSITION, SHININESS, UniformRow, edited_scene
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets, number_text

# drag speed and format per editable parameter (the value is the uniform's)
DRAGS = {SHININESS: (0.5, "%.3f"), ATTENUATION: (0.01, "%.4f"), EXPONENT: (0.1, "%.3f"),
         CONE: (0.002, "%.5f"), POSITION: (0.02, "%.3f")}
PROBE_HINT = "Alt+click the mesh (or switch the probe tool on) to see formula (6) with that pixel's numbers."


class CodeWidgets(Widgets, Protocol):
    # the first columns fit their widest line (never wrapped), the last takes the rest
    def begin_table(self, label: str, columns: tuple[str, ...]) -> bool: ...
    def matrix(self, label: str, lines: list[str]) -> None: ...   # one line per row, monospaced, never wrapped
    def next_cell(self) -> None: ...
    def end_table(self) -> None: ...
    def formula(self, latex: str, text: str) -> None: ...


def matrix_lines(row: UniformRow) -> list[str]:
    """A matrix as its rows, one line each, every column right-aligned to its widest number
    (in a monospaced font the numbers line up as the matrix's columns)."""
    rows, columns = row.shape
    numbers = [number_text(v) for v in row.value]
    widths = [max(len(numbers[r * columns + c]) for r in range(rows)) for c in range(columns)]
    return [" ".join(numbers[r * columns + c].rjust(widths[c]) for c in range(columns)) for r in range(rows)]


def value_text(row: UniformRow) -> str:
    """A scalar or a vector (value_cell shows a matrix by its lines)."""
    numbers = [number_text(v) for v in row.value]
    return numbers[0] if not row.shape else "(" + ", ".join(numbers) + ")"


def value_cell(state: UiState, row: UniformRow, ui: CodeWidgets) -> UiState:
    """The value, a drag where it is a scene parameter (the scene changes with it)."""
    if len(row.shape) == 2:
        ui.matrix(row.label, matrix_lines(row))
        return state
    if row.param is None:
        ui.text(value_text(row))
        return state
    speed, fmt = DRAGS[row.param]
    label = f"##{row.label}"
    if row.shape == (3,):
        new = ui.drag3(label, row.value, speed, fmt)
    else:
        new = ui.drag(label, row.value[0], speed, 0.0, 0.0, fmt)
    if (tuple(new) if row.shape else (new,)) == row.value:
        return state
    return state.with_(scene=edited_scene(state.scene, row, new))


def uniform_table(state: UiState, rows: list[UniformRow], ui: CodeWidgets) -> UiState:
    """Every uniform the frame writes, with its value; drag a value to edit the scene."""
    ui.text(f"{len(rows)} uniform values written this frame (drag the scene's own).", dim=True)
    if not ui.begin_table("##uniforms", ("uniform", "value", "meaning")):
        return state
    for row in rows:
        ui.next_cell()
        ui.line(row.label)   # a name has no space to wrap at: its column fits the longest
        ui.next_cell()
        state = value_cell(state, row, ui)
        ui.next_cell()
        ui.text(row.meaning, dim=True)
    ui.end_table()
    return state


def formula_lines(ui: CodeWidgets, latex_lines: tuple[str, ...], text: str) -> None:
    """One formula as its lines of LaTeX, or as `text` where LaTeX cannot render."""
    for k, latex in enumerate(latex_lines):
        ui.formula(latex, text if k == 0 else "")


def formula_panel(state: UiState, ui: CodeWidgets) -> None:
    """Formula (6), then with the probed pixel's numbers, light by light."""
    ui.text("The lecture's formula (6):")
    formula_lines(ui, GENERAL_LATEX, GENERAL_TEXT)
    probe = state.analysis.probe
    if probe is None:
        ui.text(PROBE_HINT, dim=True)
        return
    unlike = not_formula_six(state.scene)
    if unlike is not None:
        ui.text(f"This scene's model is not formula (6) ({unlike}): the Analysis window's probe "
                "shows its terms.", dim=True)
        return
    ui.text(f"At pixel {probe.pixel} (evaluated per fragment, float64):")
    if not probe.has_normal:
        ui.text("No usable normal here: ambient only.", error=True)
    else:
        for i, term in enumerate(formula_terms(state.scene, probe)):
            formula_lines(ui, term_latex(i, term), term_text(i, term))
    ui.formula(total_latex(probe), total_text(probe))
