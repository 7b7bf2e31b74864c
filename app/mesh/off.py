"""OFF files (Object File Format: `OFF`, `COFF`, `NOFF`... text), read by our
own reader so that polygons go through app.mesh.polygons like OBJ's (trimesh
splits them with its own fan, wrong for a concave one).

    OFF                   (optional keyword; C, N, ST, 4 prefixes allowed)
    V F E                 (vertex, face and edge counts)
    x y z [more ...]      (V lines: anything after z, a colour, is ignored)
    n i1 ... in [more]    (F lines: n corners, 0-based; a colour after them is ignored)

`#` starts a comment. Lines are found with numpy on the whole text, as OBJ's are.
"""
from __future__ import annotations

import re

import numpy as np

from .errors import MeshError
from .limits import MAX_FACES, MAX_VERTICES, check_count
from .obj_numbers import token_starts, tokens_per_line

_KEYWORD = re.compile(rb"\s*(?:ST)?C?N?4?n?OFF\b")
_BLANKS = bytes.maketrans(b"\t\r\f\v", b"    ")


def read_off_taking(box: list, name: str):
    """(positions (V, 3), corner_vertex (C,), sizes (F,)) of the OFF file whose
    bytes are the one item of `box`, which it empties: the bytes, and the
    text made from them, are let go once the numbers are read."""
    with np.errstate(all="ignore"):  # casts of NaN or huge values, refused after
        return _read_off(box, name)


def _read_off(box: list, name: str):
    data = box.pop()
    keyword = _KEYWORD.match(data)
    if keyword and data[keyword.end():keyword.end() + 64].lstrip(b" \t").startswith(b"BINARY"):
        raise MeshError(name, "binary OFF files are not supported (only text OFF)")
    text = data[keyword.end() if keyword else 0:]
    if b"\0" in text:
        raise MeshError(name, "not a text OFF file (it holds NUL bytes)")
    del data
    text = re.sub(rb"#[^\n]*", b"", text).translate(_BLANKS)
    if not text.endswith(b"\n"):
        text += b"\n"
    text = b" " + text  # a token never starts at offset 0 (token_starts' rule)
    buf = np.frombuffer(text, np.uint8)
    starts = token_starts(buf)
    if starts.shape[0] == 0:
        raise MeshError(name, "not a readable OFF file: no 'vertices faces edges' count line")
    try:
        numbers = np.fromstring(text, dtype=np.float64, sep=" ")
    except ValueError:
        raise MeshError(name, "not a readable OFF file: it holds something that is not a number") from None
    if numbers.shape[0] != starts.shape[0]:
        raise MeshError(name, "not a readable OFF file: it holds something that is not a number")
    per_line = tokens_per_line(starts, np.flatnonzero(buf == ord("\n")))
    del text, buf, starts
    lines = per_line[per_line > 0]  # blank lines carry nothing
    first = np.cumsum(lines) - lines  # each line's first number
    return _mesh(numbers, lines, first, name)


def _mesh(numbers, lines, first, name):
    if lines.shape[0] == 0 or lines[0] < 2:
        raise MeshError(name, "not a readable OFF file: no 'vertices faces edges' count line")
    vertices, faces = (_whole(numbers[first[0] + i], "count", name) for i in (0, 1))
    check_count(vertices, MAX_VERTICES, "vertices", name)
    check_count(faces, MAX_FACES, "faces", name)
    if lines.shape[0] < 1 + vertices + faces:
        raise MeshError(name, f"the file ends before its {vertices} vertices and {faces} faces do")
    vertex_lines = slice(1, 1 + vertices)
    if np.any(lines[vertex_lines] < 3):
        row = int(np.flatnonzero(lines[vertex_lines] < 3)[0])
        raise MeshError(name, f"vertex {row} needs 3 numbers")
    positions = numbers[first[vertex_lines, None] + np.arange(3)]
    face_first = first[1 + vertices:1 + vertices + faces]
    face_tokens = lines[1 + vertices:1 + vertices + faces]
    sizes = numbers[face_first]
    if not np.all((sizes >= 0) & (sizes == np.floor(sizes)) & (sizes < 2.0 ** 31)):
        raise MeshError(name, "a face's corner count is not a whole number from 0 up")
    sizes = sizes.astype(np.int64)
    short = np.flatnonzero(face_tokens < sizes + 1)
    if short.size:
        face = int(short[0])
        raise MeshError(name, f"face {face} names {sizes[face]} corners but its line has "
                              f"{face_tokens[face] - 1}")
    items = np.arange(int(sizes.sum()), dtype=np.int64)
    items -= np.repeat(np.cumsum(sizes) - sizes, sizes)
    items += np.repeat(face_first + 1, sizes)
    corners = numbers[items]
    if not np.all((corners == np.floor(corners)) & (np.abs(corners) < 2.0 ** 62)):
        raise MeshError(name, "a face's vertex index is not a whole number of a vertex")
    return positions, corners.astype(np.int64), sizes


def _whole(value: float, what: str, name: str) -> int:
    if not (np.isfinite(value) and value >= 0 and value == int(value)):
        raise MeshError(name, f"not a readable OFF file: the {what} line holds {float(value)!r}")
    return int(value)
