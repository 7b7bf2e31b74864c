"""The tour's state as UiState keeps it (state.feature("tour")): open or not,
the language, the step shown, and what the user had before the tour began
(given back when the tour is left)."""
from __future__ import annotations

from dataclasses import dataclass, replace

from app.scene.model import Scene
from app.ui.state.analysis import AnalysisState

NAME = "tour"


@dataclass(frozen=True)
class Before:
    """What the tour replaces and gives back: the scene, the view, the selected light."""
    scene: Scene
    analysis: AnalysisState
    selected_light: int


@dataclass(frozen=True)
class TourState:
    language: str = "en"
    step: int = 0
    before: Before | None = None   # None: the tour is not open

    @property
    def open(self) -> bool:
        return self.before is not None

    def with_(self, **changes) -> "TourState":
        return replace(self, **changes)
