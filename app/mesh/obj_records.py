"""Sort OBJ lines by keyword without a Python loop per line.

Each line's first bytes give its keyword. The lines of one kind are then cut
out of the buffer as one ``bytes`` payload (keyword blanked to spaces), which
numpy parses in C. Everything but ``v``, ``vn`` and ``f`` is ignored: ``vt``,
``o``, ``g``, ``s``, ``mtllib``, ``usemtl``, curves, lines and points.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .obj_text import strip_leading_spaces

SPACE, NEWLINE = 32, 10
_V, _N, _F = ord("v"), ord("n"), ord("f")
# Gathering slices one run at a time is fastest while lines of one kind come
# in few blocks (the usual layout); past this many runs a byte mask is used.
_MAX_RUNS = 2000


@dataclass(frozen=True)
class Records:
    """The lines of one keyword: their logical indices and joined payload."""
    lines: np.ndarray      # (n,) int64 logical line indices, ascending
    payload: bytes         # those lines, keyword blanked, each ending in b"\n"
    line_ends: np.ndarray  # (n,) offset of each line's newline in payload

    @property
    def count(self) -> int:
        return int(self.lines.shape[0])


@dataclass(frozen=True)
class ObjRecords:
    """The vertex, normal and face lines of an OBJ file."""
    vertices: Records
    normals: Records
    faces: Records
    line_count: int


def split_records(data: bytes) -> ObjRecords:
    """Find the ``v``, ``vn`` and ``f`` lines of cleaned OBJ text."""
    buf = np.frombuffer(data, np.uint8)
    ends = np.flatnonzero(buf == NEWLINE)
    starts = np.concatenate(([0], ends[:-1] + 1))
    # A writable copy (keywords get blanked) padded so that the bytes after
    # a short last line can be read without bounds checks.
    work = np.empty(buf.shape[0] + 2, np.uint8)
    work[:buf.shape[0]] = buf
    work[buf.shape[0]:] = NEWLINE
    first, second, third = work[starts], work[starts + 1], work[starts + 2]
    if np.any(first == SPACE):
        return split_records(strip_leading_spaces(data))
    after_one = second <= SPACE  # space or newline: the only bytes that low
    after_two = third <= SPACE
    is_vertex = (first == _V) & after_one
    is_normal = (first == _V) & (second == _N) & after_two
    is_face = (first == _F) & after_one
    work[starts[is_vertex | is_normal | is_face]] = SPACE
    work[starts[is_normal] + 1] = SPACE
    return ObjRecords(
        vertices=_gather(work, starts, ends, np.flatnonzero(is_vertex)),
        normals=_gather(work, starts, ends, np.flatnonzero(is_normal)),
        faces=_gather(work, starts, ends, np.flatnonzero(is_face)),
        line_count=int(ends.shape[0]),
    )


def _gather(work: np.ndarray, starts: np.ndarray, ends: np.ndarray,
            lines: np.ndarray) -> Records:
    if lines.shape[0] == 0:
        return Records(lines, b"", np.zeros(0, np.int64))
    breaks = np.flatnonzero(np.diff(lines) != 1) + 1
    run_first = lines[np.concatenate(([0], breaks))]
    run_last = lines[np.concatenate((breaks - 1, [lines.shape[0] - 1]))]
    if run_first.shape[0] <= _MAX_RUNS:
        view = memoryview(work)
        payload = b"".join(view[starts[a]:ends[b] + 1] for a, b in zip(run_first, run_last))
    else:
        payload = _gather_by_mask(work, starts, ends, lines)
    line_ends = np.cumsum(ends[lines] - starts[lines] + 1) - 1
    return Records(lines, payload, line_ends)


def _gather_by_mask(work: np.ndarray, starts: np.ndarray, ends: np.ndarray,
                    lines: np.ndarray) -> bytes:
    """Many interleaved runs: select the bytes of the wanted lines at once."""
    wanted = np.zeros(starts.shape[0], bool)
    wanted[lines] = True
    per_byte = np.repeat(wanted, ends - starts + 1)
    return work[per_byte].tobytes()
