"""Scripted widgets for the Sweep window's panel (tests/ui/sweep/test_ui_sweep.py)."""
from __future__ import annotations

from analysis_support import ScriptedAnalysisWidgets


class ScriptedSweepWidgets(ScriptedAnalysisWidgets):
    """Also records the grid: `captions` in drawing order and `cells`
    {label: texture or None}; a thumbnail's label in `clicks` is a click."""

    def __init__(self, edits=None, clicks=()):
        super().__init__(edits, clicks)
        self.captions, self.cells, self.bars_drawn = [], {}, []

    def begin_grid(self, label, columns): self.columns = columns; return True
    def next_cell(self): pass
    def begin_scroll(self, label): self.scrolled = True
    def end_scroll(self): pass
    def end_grid(self): pass
    def caption(self, text): self.captions.append(text)
    def progress(self, fraction, text): self.bars_drawn.append((fraction, text))

    def thumbnail(self, label, texture, size):
        self.cells[label] = texture
        self.sizes = {**getattr(self, "sizes", {}), label: size}
        return texture is not None and label in self.clicks
