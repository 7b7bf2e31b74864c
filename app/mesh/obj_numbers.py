"""Numbers out of OBJ record payloads, parsed in C by numpy.

Token boundaries are found on the raw bytes (a token starts where a non-space
follows a space or newline). When every line has the same layout, which is the
common case, checking that cheaply avoids any per-line work; only irregular
files pay for a binary search per token.
"""
from __future__ import annotations

import numpy as np

from app.messages import quoted

from .obj_records import SPACE


class PayloadError(Exception):
    """A payload line is malformed; ``row`` is its index among the records."""

    def __init__(self, row: int, problem: str, short: bool = False):
        super().__init__(problem)
        self.row = row
        self.problem = problem
        self.short = short  # too few numbers or corners on the line


def token_starts(buf: np.ndarray) -> np.ndarray:
    """Byte offsets where whitespace-split tokens start.

    After cleaning, the only bytes <= 32 are spaces and newlines; every
    payload line starts with a blanked keyword, so offset 0 is never a start.
    """
    solid = np.greater(buf, SPACE)
    start = np.zeros(buf.shape[0], bool)
    np.greater(solid[1:], solid[:-1], out=start[1:])  # solid here, blank before
    return np.flatnonzero(start)


def tokens_per_line(starts: np.ndarray, line_ends: np.ndarray,
                    uniform: int | None = None) -> np.ndarray:
    """How many tokens each line holds (line_ends: its newline offsets)."""
    lines = line_ends.shape[0]
    if uniform and starts.shape[0] == uniform * lines:
        grid = starts.reshape(lines, uniform)
        line_starts = np.concatenate(([0], line_ends[:-1]))
        if np.all(grid[:, 0] > line_starts) and np.all(grid[:, -1] < line_ends):
            return np.full(lines, uniform, np.int64)
    before_end = np.searchsorted(starts, line_ends)
    return np.diff(before_end, prepend=0)


def parse_float_rows(payload: bytes, line_ends: np.ndarray) -> np.ndarray:
    """(rows, 3) float64 from lines of at least three numbers each.

    Extra numbers (a ``w`` weight, vertex colours) are ignored, as every
    common exporter and reader does for polygon meshes.
    """
    rows = line_ends.shape[0]
    if rows == 0:
        return np.zeros((0, 3))
    values = parse_numbers(payload, np.float64)
    starts = token_starts(np.frombuffer(payload, np.uint8))
    counts = tokens_per_line(starts, line_ends, uniform=3)
    short = np.flatnonzero(counts < 3)
    if short.size:
        raise PayloadError(int(short[0]), f"needs 3 numbers, has {counts[short[0]]}", short=True)
    if values.shape[0] == 3 * rows:
        return values.reshape(rows, 3)
    first = np.cumsum(counts) - counts
    return values[first[:, None] + np.arange(3)]


def parse_numbers(payload: bytes, dtype) -> np.ndarray:
    """All numbers of a payload, or PayloadError naming the first bad token."""
    try:
        return np.fromstring(payload, dtype=dtype, sep=" ")
    except ValueError:
        raise PayloadError(*_first_bad_line(payload, dtype)) from None


def _first_bad_line(payload: bytes, dtype) -> tuple[int, str]:
    """Slow path, only for a file already known to be bad: say where."""
    for row, line in enumerate(payload.split(b"\n")):
        for token in line.replace(b"/", b" ").split():
            try:
                np.fromstring(token, dtype=dtype, sep=" ")
            except ValueError:
                text = token.decode("utf-8", "replace")
                kind = "a number" if dtype == np.float64 else "an index"
                return row, f"{quoted(text)} is not {kind}"
    return 0, "unreadable numbers"
