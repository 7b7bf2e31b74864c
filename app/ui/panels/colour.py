"""One colour as a colour editor plus a strength slider (colour_row), and the
strength itself: the scalar slider beside each colour editor shows the
colour's largest channel and moving it rescales the colour, hue kept.

Scaling a colour to zero would lose its hue; the caller keeps the last tint
(`tint`) and passes it back so raising the strength again restores the hue.
"""
from __future__ import annotations

from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets

Rgb = tuple[float, float, float]
WHITE: Rgb = (1.0, 1.0, 1.0)


def strength(colour: Rgb) -> float:
    """The largest channel."""
    return max(colour)


def tint(colour: Rgb, remembered: Rgb = WHITE) -> Rgb:
    """The colour with its largest channel scaled to 1 (`remembered` when black)."""
    top = strength(colour)
    if top <= 0.0:
        return remembered
    return tuple(c / top for c in colour)


def with_strength(colour: Rgb, value: float, remembered: Rgb = WHITE) -> Rgb:
    """The colour's tint at strength `value` (negative counts as 0)."""
    value = max(0.0, float(value))
    return tuple(c * value for c in tint(colour, remembered))


def _clamped(rgb, top: float | None) -> tuple[float, float, float]:
    return tuple(min(max(0.0, float(c)), top if top is not None else float("inf")) for c in rgb)


def colour_row(state: UiState, ui: Widgets, key: str, label: str, rgb, max_strength: float,
               hdr: bool = False) -> tuple[UiState, tuple[float, float, float]]:
    """Draw the editor and slider for `rgb`; return the state (with the tint
    remembered) and the colour to keep. Material colours stay in [0, 1]
    (max_strength 1), light colours may exceed 1 (hdr)."""
    top = None if hdr else 1.0
    rgb = tuple(rgb)
    picked = _clamped(ui.colour(f"{label}##{key}", rgb, hdr=hdr), top)
    value = ui.slider(f"strength##{key}", strength(picked), 0.0, max_strength, "%.3f")
    ui.tooltip(f"{label}: strength (largest channel); the colour keeps its hue")
    if value == strength(picked):
        return state, picked
    if strength(picked) > 0.0 and value <= 0.0:  # about to lose the hue: keep it for later
        state = state.remember_tint(key, tint(picked))
    return state, _clamped(with_strength(picked, value, state.remembered_tint(key)), top)
