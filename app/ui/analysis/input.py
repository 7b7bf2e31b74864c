"""Mouse gestures of the analysis tools in the 3D view: probing (Alt + left
click anywhere, or a plain left click or drag while the probe tool is on)
and dragging the wipe's divider. Everything else stays the camera's."""
from __future__ import annotations

import time
from dataclasses import dataclass

from app.ui.state.analysis import COMPARE, TERMS, WIPE, ProbeTarget
from app.ui.view.input import LEFT
from app.ui.layout import Layout
from app.ui.view.panes import pixel_at
from app.ui.state.ui_state import UiState

DIVIDER_REACH = 6.0   # window units either side of the wipe's divider that grab it
DOUBLE_CLICK_S = 0.4  # two presses on one terms pane this close pick it (one press orbits, as anywhere)


def picked_term(state: UiState, layout: Layout, x: float, y: float) -> UiState:
    """The terms view with the pane under (x, y) enlarged, or back to four
    equal panes when it is the enlarged one (its large or its small pane)."""
    hit = pixel_at(layout, state.analysis, x, y)
    if hit is None:
        return state
    term = hit[1].term
    picked = None if term == state.analysis.terms_pane else term
    return state.with_(analysis=state.analysis.with_(terms_pane=picked).cleared_probe())


def probed(state: UiState, layout: Layout, x: float, y: float) -> UiState:
    """The state probing the pixel under (x, y); unchanged off every pane."""
    hit = pixel_at(layout, state.analysis, x, y)
    if hit is None:
        return state
    index, pane, pixel = hit
    target = ProbeTarget(index, pixel, pane.size)
    return state.with_(analysis=state.analysis.with_(probe_at=target, show_window=True))


def divider_x(state: UiState, layout: Layout) -> float | None:
    """The wipe divider's x in window units, or None when no wipe is shown."""
    analysis = state.analysis
    if analysis.view_mode != COMPARE or analysis.compare_layout != WIPE:
        return None
    x, _, w, _ = layout.view_rect
    return x + analysis.wipe_split * w


def moved_divider(state: UiState, layout: Layout, x: float) -> UiState:
    vx, _, w, _ = layout.view_rect
    split = min(1.0, max(0.0, (x - vx) / w))
    return state.with_(analysis=state.analysis.with_(wipe_split=split))


@dataclass
class AnalysisGesture:
    """The gesture a left press in the view started: "probe", "divider" or
    None (then the camera's MouseDrag has it)."""
    mode: str | None = None
    last_press: tuple[float, float, float] | None = None   # (time, x, y) of the last plain press on terms panes

    def double_press(self, x: float, y: float, now: float | None = None) -> bool:
        now = time.monotonic() if now is None else now
        last, self.last_press = self.last_press, (now, x, y)
        if last is None or now - last[0] > DOUBLE_CLICK_S or abs(x - last[1]) > 4 or abs(y - last[2]) > 4:
            return False
        self.last_press = None
        return True

    def press(self, state: UiState, layout: Layout, x: float, y: float, button: int,
              alt: bool) -> UiState | None:
        """The new state if this press is ours, else None."""
        if button != LEFT or self.mode is not None:
            return None
        divider = divider_x(state, layout)
        if divider is not None and abs(x - divider) <= DIVIDER_REACH:
            self.mode = "divider"
            return moved_divider(state, layout, x)
        if alt or state.analysis.probe_tool:
            self.mode = "probe"
            return probed(state, layout, x, y)
        if state.analysis.view_mode == TERMS and self.double_press(x, y):
            return picked_term(state, layout, x, y)
        return None

    def move(self, state: UiState, layout: Layout, x: float, y: float) -> UiState:
        if self.mode == "probe":
            return probed(state, layout, x, y)
        if self.mode == "divider":
            return moved_divider(state, layout, x)
        return state

    def release(self, button: int) -> None:
        if button == LEFT:
            self.mode = None

    @property
    def active(self) -> bool:
        return self.mode is not None
