"""The Sweep window's state, plain data kept in UiState.sweep: what the user
picked, the sweep last started (`plan`) and how far its rendering got. The
window's SweepController (app.ui.sweep.controller) runs the plan and fills
in `finished`, `thumbnails` and `error`; the panel only reads them."""
from __future__ import annotations

from dataclasses import dataclass, replace

from app.sweep.plan import Sweep

NO_ROWS = "(none)"
START, CANCEL = "start", "cancel"
SAVE_SHEET = "save_sheet"  # a Request kind and dialog purpose: the sheet's PNG path


@dataclass(frozen=True)
class SweepState:
    show: bool = False
    columns: str = "α (shininess)"       # a parameter label (app.ui.sweep.params)
    column_values: str = "3,10,100"
    rows: str = NO_ROWS
    row_values: str = ""
    cell_size: tuple[int, int] = (160, 120)
    plan: Sweep | None = None
    command: str | None = None           # START or CANCEL, for the controller's next frame
    finished: int = 0                    # cells rendered so far
    running: bool = False
    thumbnails: tuple[tuple[tuple[int, int], int], ...] = ()  # ((row, column), ImTextureID)
    error: str = ""
    fit: bool = True                     # the sheet scaled to the window's width (else full size, scrolled)

    def with_(self, **changes) -> "SweepState":
        return replace(self, **changes)

    def thumbnail(self, index: tuple[int, int]) -> int | None:
        return dict(self.thumbnails).get(index)

    @property
    def complete(self) -> bool:
        """Every cell of the plan rendered: the sheet can be saved."""
        return self.plan is not None and not self.running and self.finished == len(self.thumbnails) \
            and self.finished == self.plan.shape[0] * self.plan.shape[1]
