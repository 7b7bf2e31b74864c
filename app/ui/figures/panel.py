"""The Lecture figures window: (UiState, FiguresWidgets) -> UiState. Each
figure (a)–(e), the terms figure and emerald as `lighting-explorer figures`
writes it, scaled to the window's width, with its one sentence; a button
writes them all (PNGs with their scenes, figures.md) to a folder."""
from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Protocol

from app.lecture.gallery import FIGURES, MARKDOWN, Figure
from app.ui.figures.state import NAME, WRITE_FIGURES, FiguresState
from app.ui.layout import Layout
from app.ui.state.ui_state import CHOOSE, Confirm, Request, UiState
from app.ui.widgets import Widgets

TITLE = "Lecture figures"   # stable: the docking layout knows the window by it
FIRST_SIZE = (560.0, 640.0)
MARGIN = 8.0
GAP = 8.0
# The figures as the lecture sets them: (a)–(c) in a row, (d) beside (e), the terms, emerald.
ROWS = (("alpha-3", "alpha-10", "alpha-100"), ("gouraud", "phong"), ("terms",), ("emerald",))
Picture = Callable[[Figure], tuple[int, tuple[int, int]] | None]   # (texture, size), None: not drawn yet


class FiguresWidgets(Widgets, Protocol):
    def image(self, texture: int, size: tuple[float, float]) -> None: ...


def figures_state(state: UiState) -> FiguresState:
    return state.feature(NAME)


def window_rect(layout: Layout) -> tuple[float, float, float, float]:
    x, y, w, h = layout.view_rect
    width, height = min(FIRST_SIZE[0], w - 2 * MARGIN), min(FIRST_SIZE[1], h - 2 * MARGIN)
    return x + (w - width) / 2, y + MARGIN, width, height


def shown_size(size: tuple[int, int], width: float) -> tuple[float, float]:
    """A picture scaled to `width` (never up), its aspect kept."""
    scale = min(1.0, width / size[0]) if size[0] else 1.0
    return size[0] * scale, size[1] * scale


def figures_contents(state: UiState, ui: FiguresWidgets, picture: Picture) -> UiState:
    if ui.button("Write them to a folder..."):
        state = state.ask(CHOOSE, WRITE_FIGURES)
    ui.text("Each PNG holds its scene: open one in the window, or `lighting-explorer render` it, "
            "to get the same picture.", dim=True)
    by_name = {f.name: f for f in FIGURES}
    for row in ROWS:
        ui.separator()
        width = (ui.avail_width() - GAP * (len(row) - 1)) / len(row)
        for k, name in enumerate(row):
            if k:
                ui.same_line()
            drawn = picture(by_name[name])
            if drawn is None:
                ui.line("Drawing...", dim=True)
            else:
                ui.image(drawn[0], shown_size(drawn[1], width))
        for name in row:
            ui.text(by_name[name].caption)
    return state


def figures_window(state: UiState, ui: FiguresWidgets, layout: Layout, picture: Picture) -> UiState:
    if not figures_state(state).show:
        return state
    visible, still_open = ui.begin_float(TITLE, window_rect(layout))
    if visible:
        state = figures_contents(state, ui, picture)
    ui.end_window()
    return state if still_open else state.with_feature(NAME, figures_state(state).with_(show=False))


def figures_help_item(state: UiState, ui: Widgets) -> UiState:
    """Help → Lecture figures, checked while open."""
    shown = figures_state(state).show
    if ui.menu_item("Lecture figures", selected=shown):
        state = state.with_feature(NAME, figures_state(state).with_(show=not shown))
    return state


def figure_names() -> tuple[str, ...]:
    return (*(f"{f.name}.png" for f in FIGURES), MARKDOWN)


def write_requested(state: UiState, request: Request, host) -> UiState:
    """The chosen folder: asked first where it holds figures already, then
    handed to the figures window (app.ui.figures.controller), which has the pictures."""
    folder = Path(os.path.expanduser(request.path)).absolute()
    existing = [n for n in figure_names() if (folder / n).exists()] if folder.is_dir() else []
    if existing and not request.confirmed:
        question = f"{folder} already holds {', '.join(existing[:3])}{'…' if len(existing) > 3 else ''}. Replace them?"
        return state.with_(confirm=Confirm(question, replace(request, path=str(folder), confirmed=True)))
    return state.with_(requests=(*state.requests, replace(request, path=str(folder), confirmed=True)))


def figures_feature_state() -> FiguresState:
    return FiguresState()
