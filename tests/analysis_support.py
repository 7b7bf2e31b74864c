"""Helpers for the analysis tests: a UiState with given analysis tools, and
scripted widgets that also record plots, labels and colour bars."""
from __future__ import annotations

from contextlib import contextmanager

from app.render.targets import OffscreenTarget
from app.scene.model import Scene
from app.ui.analysis.draw import AnalysisView
from app.ui.state.analysis import AnalysisState
from app.ui.state.ui_state import UiState
from app.ui.view.draw import View3D
from ui_support import ScriptedWidgets


def analysis_state(scene: Scene | None = None, **analysis) -> UiState:
    return UiState(scene=scene or Scene(), analysis=AnalysisState(**analysis))


@contextmanager
def analysis_views(ctx, clear, width: int, height: int):
    """(AnalysisView over a View3D clearing to `clear`, a width x height
    OffscreenTarget to draw into), released afterwards."""
    view = View3D(ctx, clear)
    analysis = AnalysisView(view)
    screen = OffscreenTarget(ctx, width, height)
    try:
        yield analysis, screen
    finally:
        screen.release()
        analysis.release()
        view.release()


class ScriptedAnalysisWidgets(ScriptedWidgets):
    """ScriptedWidgets plus `plots` {title: (curve, x_label, y_label, mark, y_max)},
    `labels` [(x, y, text)] and `bars` [(rect, colours, ticks, caption)]."""

    def __init__(self, edits=None, clicks=()):
        super().__init__(edits, clicks)
        self.plots, self.labels, self.bars = {}, [], []

    def plot(self, title, curve, x_label, y_label, mark=None, y_max=1.05):
        self.seen.append(title)
        self.plots[title.split("##")[-1]] = (curve, x_label, y_label, mark, y_max)

    def label(self, x, y, text, colour=(1.0, 1.0, 1.0)):
        self.labels.append((x, y, text))

    def colour_bar(self, rect, colours, ticks, caption):
        self.bars.append((rect, colours, ticks, caption))

    def frame(self, rect, colour=(1.0, 1.0, 1.0)):
        self.frames = [*getattr(self, "frames", []), (rect, colour)]

    def begin_float(self, title, rect):
        self.floats = [*getattr(self, "floats", []), (title, rect)]
        return self.begin_window(title)

    def key_rows(self) -> list[tuple[str, str]]:
        return [(entry[1], entry[2]) for entry in self.seen if isinstance(entry, tuple) and entry[0] == "key"]
