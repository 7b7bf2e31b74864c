"""The figures window's state (state.feature("figures")) and its Request kind."""
from __future__ import annotations

from dataclasses import dataclass, replace

NAME = "figures"
WRITE_FIGURES = "write_figures"   # a folder for the figures' PNGs and figures.md


@dataclass(frozen=True)
class FiguresState:
    show: bool = False

    def with_(self, **changes) -> "FiguresState":
        return replace(self, **changes)
