"""One colour as a colour editor plus a strength slider (see app.ui.panels.colour)."""
from __future__ import annotations

from app.ui.panels.colour import strength, tint, with_strength
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets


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
