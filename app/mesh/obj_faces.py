"""Face corners (``v``, ``v/vt``, ``v//vn``, ``v/vt/vn``) out of ``f`` payloads.

Files almost always write every corner the same way, which is recognised
from slash counts and checked exactly; only mixed files take the general path
that works out each corner's layout on its own.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .obj_numbers import PayloadError, parse_numbers, token_starts, tokens_per_line
from .obj_records import SPACE

SLASH = ord("/")
_SLASH_TO_SPACE = bytes.maketrans(b"/", b" ")


@dataclass(frozen=True)
class FaceCorners:
    """Raw OBJ indices per corner, faces concatenated in file order.

    vertex: (C,) 1-based or negative ``v`` index as written.
    normal: (C,) ``vn`` index as written, 0 where the corner gives none.
    sizes:  (F,) corners per face (3 or more).
    """
    vertex: np.ndarray
    normal: np.ndarray
    sizes: np.ndarray


def parse_face_corners(payload: bytes, line_ends: np.ndarray) -> FaceCorners:
    """Parse face lines; empty slots (``1//``, ``1//3``) give no index."""
    buf = np.frombuffer(payload, np.uint8)
    starts = token_starts(buf)
    _check_no_leading_slash(buf, starts, line_ends)
    sizes = _corners_per_face(starts, line_ends)
    layout = _uniform_layout(buf, starts)
    if layout is None:
        vertex, normal = _mixed_corners(payload, line_ends)
    else:
        numbers = parse_numbers(payload.translate(_SLASH_TO_SPACE), np.int64)
        vertex, normal = _uniform_corners(numbers, starts.shape[0], layout)
    return FaceCorners(vertex, normal, sizes)


def _uniform_layout(buf: np.ndarray, starts: np.ndarray) -> str | None:
    """'v', 'v/vt', 'v//vn' or 'v/vt/vn' when every corner is written alike."""
    slash = np.flatnonzero(buf == SLASH)
    if slash.shape[0] == 0:
        return "v"
    # The byte after each slash (a payload ends in a newline, so there is
    # one): one gather answers both questions below.
    after = buf[1:][slash]
    if np.any(after <= SPACE):
        return None  # trailing empty slots ("1//"): the general path
    corners = starts.shape[0]
    doubles = int(np.count_nonzero(after == SLASH))  # "//": a slash right after a slash
    layout = {(corners, 0): "v/vt", (2 * corners, corners): "v//vn",
              (2 * corners, 0): "v/vt/vn"}.get((slash.shape[0], doubles))
    if layout is None:
        return None
    grid = slash.reshape(corners, -1)
    next_start = np.append(starts[1:], buf.shape[0])
    # Each corner's slashes lie between its start and the next corner's.
    if np.all(grid[:, 0] > starts) and np.all(grid[:, -1] < next_start):
        return layout
    return None


def _uniform_corners(numbers: np.ndarray, corners: int, layout: str):
    width = {"v": 1, "v/vt": 2, "v//vn": 2, "v/vt/vn": 3}[layout]
    if numbers.shape[0] != corners * width:
        raise PayloadError(0, "unreadable face indices")
    grid = numbers.reshape(corners, width)
    normal = grid[:, -1] if layout in ("v//vn", "v/vt/vn") else np.zeros(corners, np.int64)
    return grid[:, 0], normal


def _mixed_corners(payload: bytes, line_ends: np.ndarray):
    """Corners written in different ways: count each corner's slots."""
    # OBJ indices start at 1, so 0 can stand for "no index here".
    payload = payload.replace(b"//", b"/0/")
    payload = payload.replace(b"/ ", b"/0 ").replace(b"/\n", b"/0\n")
    buf = np.frombuffer(payload, np.uint8)
    starts = token_starts(buf)
    line_ends = np.flatnonzero(buf == ord("\n"))
    slashes = np.flatnonzero(buf == SLASH)
    owner = np.searchsorted(starts, slashes, side="right") - 1
    slots = np.bincount(owner, minlength=starts.shape[0])
    over = np.flatnonzero(slots > 2)
    if over.size:
        raise PayloadError(_row_of(starts[over[0]], line_ends), "corner has more than v/vt/vn")
    numbers = parse_numbers(payload.translate(_SLASH_TO_SPACE), np.int64)
    width = slots + 1
    if numbers.shape[0] != int(width.sum()):
        raise PayloadError(0, "unreadable face indices")
    first = np.cumsum(width) - width
    normal = np.where(slots == 2, numbers[np.minimum(first + 2, numbers.shape[0] - 1)], 0)
    return numbers[first], normal


def _check_no_leading_slash(buf, starts, line_ends) -> None:
    bad = np.flatnonzero(buf[starts] == SLASH)
    if bad.size:
        raise PayloadError(_row_of(starts[bad[0]], line_ends), "corner has no vertex index")


def _corners_per_face(starts, line_ends) -> np.ndarray:
    rows = line_ends.shape[0]
    guess = starts.shape[0] // rows if rows else 0
    sizes = tokens_per_line(starts, line_ends, uniform=guess or None)
    short = np.flatnonzero(sizes < 3)
    if short.size:
        raise PayloadError(int(short[0]), f"needs at least 3 corners, has {sizes[short[0]]}",
                           short=True)
    return sizes


def _row_of(offset: int, line_ends: np.ndarray) -> int:
    return int(np.searchsorted(line_ends, offset))
