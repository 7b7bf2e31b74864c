"""Messages kept whole: the status line shows as much of the last message as
fits, cut in the middle (a path keeps its file name) and marked with "…";
hovering shows all of it and a click opens the Messages window, which lists
every message of the session."""
from __future__ import annotations

import re
from collections.abc import Callable

from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets, float_window
from app.ui.layout import Layout

ELLIPSIS = "…"
SEPARATORS = ("/", "\\")
TITLE = "Messages"
WINDOW_SIZE = (520.0, 220.0)
MARGIN = 8.0


def fit_text(text: str, width: float, measure: Callable[[str], float]) -> str:
    """`text` if it is no wider than `width`, else its start and end around
    "…", as much of both as fits (the end gets the larger share: it holds a
    path's file name and an error's reason)."""
    if measure(text) <= width:
        return text
    lo, hi = 0, len(text)  # how many characters are kept
    while lo < hi:
        keep = (lo + hi + 1) // 2
        if measure(_cut(text, keep)) <= width:
            lo = keep
        else:
            hi = keep - 1
    return _cut(text, lo)


def wrap_lines(text: str, width: float, measure: Callable[[str], float]) -> list[str]:
    """`text` in lines no wider than `width`, broken at spaces, and a path too
    long for a line after one of its separators: never inside a name."""
    pieces = []
    for word in text.split(" "):
        pieces.extend(_path_pieces(word) if measure(word) > width else [word])
    lines, current = [], ""
    for piece in pieces:
        joined = piece if not current else current + ("" if current.endswith(SEPARATORS) else " ") + piece
        if current and measure(joined) > width:
            lines.append(current)
            current = piece
        else:
            current = joined
    return lines + [current] if current else lines


def _path_pieces(word: str) -> list[str]:
    """A long word cut after each separator (the lines join them again as
    they fit; a name longer than a line stays whole)."""
    parts = re.findall(r"[^/\\]*[/\\]?", word)
    return [p for p in parts if p]


def _cut(text: str, keep: int) -> str:
    head = keep // 3
    return text[:head] + ELLIPSIS + text[len(text) - (keep - head):]


def status_message(state: UiState, ui: Widgets) -> UiState:
    """The last message in the room left on the status line."""
    status = state.status
    if not status.text:
        return state
    shown = fit_text(status.text, ui.avail_width(), ui.text_width)
    ui.line(shown, error=status.error)
    if shown != status.text:
        ui.tooltip(status.text + "\n(click for all messages)")
    if ui.item_clicked():
        state = state.with_(show_messages=True)
    return state


def window_rect(layout: Layout) -> tuple[float, float, float, float]:
    """Docked at the 3D view's bottom left, just above the status line."""
    x, y, w, h = layout.view_rect
    width, height = min(WINDOW_SIZE[0], w - 2 * MARGIN), min(WINDOW_SIZE[1], h - 2 * MARGIN)
    return x + MARGIN, y + h - height - MARGIN, max(width, 100.0), max(height, 60.0)


def messages_window(state: UiState, ui: Widgets, layout: Layout) -> UiState:
    """Every message of the session, whole (wrapped), newest last."""
    if not state.show_messages:
        return state
    return float_window(state, ui, TITLE, window_rect(layout), lambda s: message_lines(s, ui),
                        lambda s: s.with_(show_messages=False))


def message_lines(state: UiState, ui: Widgets) -> UiState:
    if not state.messages:
        ui.text("(no messages yet)", dim=True)
    for message in state.messages:
        ui.text(message.text, error=message.error)
    return state
