"""Wavefront OBJ files, read faithfully by our own vectorised parser.

trimesh 5.2.4 mishandles several things the scene format promises (see the
commit that added this module): concave polygons, negative indices
interleaved with faces, UTF-16 and the UTF-8 BOM, partial and degenerate
normals, non-finite vertices. Reading the file ourselves is both faithful and
fast: numpy parses each kind of record in one C call.
"""
from __future__ import annotations

import numpy as np

from app.messages import quoted, shown

from .assemble import assemble_mesh
from .errors import MeshError
from .model import MeshData
from .normals import unit_normals
from .obj_faces import parse_face_corners
from .limits import MAX_CORNERS, MAX_FACES, MAX_VERTICES, check_count, polygon_problem, polygon_too_big
from .obj_numbers import PayloadError, parse_float_rows, token_starts
from .obj_records import ObjRecords, Records, split_records
from .obj_text import ObjText, clean_obj_text
from .polygons import triangulate


def parse_obj(raw: bytes, name: str, crease_angle_deg: float = 180.0) -> MeshData:
    """MeshData from the bytes of an OBJ file (``name`` is used in errors)."""
    return parse_obj_taking([raw], name, crease_angle_deg)


def parse_obj_taking(box: list, name: str, crease_angle_deg: float = 180.0) -> MeshData:
    """parse_obj of the bytes in the one-item list `box`, which it empties once
    the text is no longer needed: the file's bytes (and the text, records and
    corners made from them) are let go before the mesh is assembled, which
    is where the most memory is in use (docs/limits.md)."""
    positions, normals, vertex, normal, sizes = _read_polygons(box, name)
    triangles = triangulate(positions, vertex, sizes)
    faces = vertex[triangles]
    corner_normal = None if normal is None else normal[triangles]
    del triangles, vertex, normal, sizes
    return assemble_mesh(positions, faces, corner_normal, normals, crease_angle_deg, name)


def _read_polygons(box: list, name: str):
    """(positions, unit file normals, each corner's vertex, its normal (None
    when the file has no normals), corners per face), checked."""
    raw = box.pop()
    _check_counts_quickly(raw, name)
    text = clean_obj_text(raw, name)
    records = split_records(text.data)
    _check_counts(records, name)
    where = _Locator(text, raw, name)
    del raw, text
    positions = where.rows(records.vertices, "vertex")
    _refuse_non_finite(positions, records.vertices, where)
    normals = unit_normals(where.rows(records.normals, "normal"))
    if records.faces.count == 0:
        raise MeshError(name, "no faces")
    try:
        corners = parse_face_corners(records.faces.payload, records.faces.line_ends)
    except PayloadError as exc:
        problem = where.explain(records.faces, exc, "an index")
        raise where.error(records.faces, exc.row, f"face {problem}") from None
    big = polygon_too_big(corners.sizes)
    if big is not None:
        raise where.error(records.faces, big, polygon_problem(int(corners.sizes[big])))
    vertex, normal = _resolve_corners(corners, records, where)
    return positions, normals, vertex, normal if records.normals.count else None, corners.sizes


def _check_counts_quickly(raw: bytes, name: str) -> None:
    """The count limits from the bytes alone (bytes.count makes no copy), so
    that a file far over one is refused at the cost of its bytes, before the
    text is cleaned and split (several times the file's size). Lines that
    start a record with a space or tab after the keyword, as exporters write
    them; anything else is counted exactly by _check_counts."""
    for what, keyword, limit in (("vertices", b"v", MAX_VERTICES), ("normals", b"vn", MAX_VERTICES),
                                 ("faces", b"f", MAX_FACES)):
        count = sum(raw.count(b"\n" + keyword + gap) + raw.startswith(keyword + gap) for gap in (b" ", b"\t"))
        check_count(count, limit, what, name)


def _check_counts(records: ObjRecords, name: str) -> None:
    """The limits of app.mesh.limits, before any number is parsed."""
    check_count(records.vertices.count, MAX_VERTICES, "vertices", name)
    check_count(records.normals.count, MAX_VERTICES, "normals", name)
    check_count(records.faces.count, MAX_FACES, "faces", name)
    payload = records.faces.payload
    # Each corner takes at least two bytes, so most files need no exact count.
    if len(payload) // 2 > MAX_CORNERS:
        corners = token_starts(np.frombuffer(payload, np.uint8)).shape[0]
        check_count(corners, MAX_CORNERS, "face corners", name)


class _Locator:
    """Turns a record's row into the file's line number for error messages."""

    def __init__(self, text: ObjText, raw: bytes, name: str):
        self.text, self.raw, self.name = text, raw, name

    def error(self, records: Records, row: int, problem: str) -> MeshError:
        line = self.text.line_number(int(records.lines[row]))
        return MeshError(self.name, problem, line)

    def rows(self, records: Records, what: str) -> np.ndarray:
        try:
            return parse_float_rows(records.payload, records.line_ends)
        except PayloadError as exc:
            raise self.error(records, exc.row, f"{what} {self.explain(records, exc)}") from None

    def explain(self, records: Records, exc: PayloadError, kind: str = "a number") -> str:
        """The problem, naming the token a '#' cut short if that is why the
        line came up short: MSVC writes NaN as ``1.#IND``."""
        if not exc.short:
            return exc.problem
        logical = int(records.lines[exc.row])
        as_written = clean_obj_text(self.raw, self.name, keep_comments=True).data
        line = as_written.split(b"\n", logical + 1)[logical]
        cut = next((t for t in line.split()[1:] if b"#" in t[1:]), None)
        if cut is None:
            return exc.problem
        token = quoted(cut.decode("utf-8", "replace"))
        return f"{exc.problem}: {token} is not {kind} (a '#' starts a comment)"


def _refuse_non_finite(positions: np.ndarray, records: Records, where: _Locator) -> None:
    bad = np.flatnonzero(~np.all(np.isfinite(positions), axis=1))
    if bad.size == 0:
        return
    row = int(bad[0])
    line = records.payload.split(b"\n")[row].split()
    token = next((t for t in line if not np.all(np.isfinite(np.fromstring(t, sep=" ")))),
                 b"?").decode()
    raise where.error(records, row, f"vertex has non-finite coordinate {quoted(token)}")


def _resolve_corners(corners, records: ObjRecords, where: _Locator):
    """0-based vertex and normal (-1: none) indices of every corner."""
    faces = _FaceIndex(records.faces, corners.sizes)
    vertex = _resolve(corners.vertex, np.arange(corners.vertex.shape[0]), records.vertices,
                      faces, where, "vertex")
    normal = np.full(corners.normal.shape, -1, np.int64)
    given = np.flatnonzero(corners.normal != 0)
    if given.size == corners.normal.shape[0]:
        normal = _resolve(corners.normal, np.arange(given.size), records.normals,
                          faces, where, "normal")
    elif given.size:
        normal[given] = _resolve(corners.normal[given], given, records.normals,
                                 faces, where, "normal")
    return vertex, normal


class _FaceIndex:
    """Which face each corner belongs to, worked out only when needed."""

    def __init__(self, faces: Records, sizes: np.ndarray):
        self.records, self.sizes = faces, sizes
        self._of_corner = None

    def of_corner(self, corner: np.ndarray) -> np.ndarray:
        if self._of_corner is None:
            self._of_corner = np.repeat(np.arange(self.sizes.shape[0]), self.sizes)
        return self._of_corner[corner]

    def written(self, corner: int, slot: int) -> str:
        """One index of a corner as the file writes it (slot 0: v, 2: vn).

        The parsed int64 saturates: 18446744073709551616 reads as 2**63 - 1,
        which the file never said. Only called for a message, so the line is
        looked up again here rather than kept for every corner.
        """
        face = int(self.of_corner(np.array([corner]))[0])
        first_corner = int(self.sizes[:face].sum())
        line = self.records.payload.split(b"\n", face + 1)[face]
        token = line.split()[corner - first_corner].split(b"/")
        return shown(token[slot].decode("ascii", "replace"))


def _resolve(raw, corner, elements: Records, faces: _FaceIndex, where, what):
    """OBJ indices (1-based, or negative counting back from the elements read
    so far) to 0-based ones, refusing 0 and anything out of range.

    raw: the indices as written; corner: which corner each belongs to.
    """
    if raw.shape[0] and raw.min() > 0:  # no relative indices: the usual case
        if raw.max() <= elements.count:  # all in range: no masks to build
            return raw - 1
        index = raw - 1
    else:
        face = faces.of_corner(corner)
        read_so_far = np.searchsorted(elements.lines, faces.records.lines)[face]
        index = np.where(raw > 0, raw - 1, read_so_far + raw)
    bad = np.flatnonzero((raw == 0) | (index < 0) | (index >= elements.count))
    if bad.size:
        raise _out_of_range(int(corner[bad[0]]), elements, faces, where, what)
    return index


def _out_of_range(corner: int, elements: Records, faces: _FaceIndex, where, what) -> MeshError:
    """The error for one corner's index, quoted as written: a huge one was
    saturated when parsed (negative ones to +2**63 - 1 too)."""
    written = faces.written(corner, 0 if what == "vertex" else 2)
    row = int(faces.of_corner(np.array([corner]))[0])
    if written.startswith("-"):
        read_so_far = int(np.searchsorted(elements.lines, faces.records.lines[row]))
        defined = f"{read_so_far} defined so far"
    else:
        defined = f"{elements.count} defined"
    return where.error(faces.records, row, f"face {what} index {written} out of range ({defined})")
