"""PLY files (ASCII, binary little- and big-endian), read by our own reader.

trimesh 5.2.5 splits mixed triangles and quads with its own fan (a concave
quad comes out covering area outside itself), cannot read a binary file
whose faces differ in size at all, takes an all-quad file for (n, 4) faces
that the rest of the program cannot use, and reads an ASCII file line by
line, so a vertex written over two lines shifts every number after it.
Here faces are polygons handed to app.mesh.polygons like OBJ's, an ASCII body
is a stream of numbers (as the PLY format describes it: lines carry no
meaning), and every problem is one line.

What is read: the `vertex` element's x, y, z (and nx, ny, nz when all
three are there), and the `face` element's `vertex_indices` (or
`vertex_index`) list. Any other element or property is skipped over.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import MeshError
from .limits import MAX_FACES, MAX_VERTICES, check_count

_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
          "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
          "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}
_FORMATS = {"ascii": None, "binary_little_endian": "<", "binary_big_endian": ">"}
MAX_HEADER_BYTES = 1 << 16   # a header is a few hundred bytes; past this it is no PLY header
_INDEX_NAMES = ("vertex_indices", "vertex_index")


class _Bad(Exception):
    """What is wrong with the file, said once by read_ply."""


@dataclass
class _Property:
    name: str
    kind: str                   # numpy type code, e.g. "f4"
    count_kind: str | None = None   # a list's count type; None for a scalar


@dataclass
class _Element:
    name: str
    count: int
    properties: list


@dataclass(frozen=True)
class PlyPolygons:
    positions: np.ndarray            # (V, 3) float64
    normals: np.ndarray | None       # (V, 3) float64, or None
    corner_vertex: np.ndarray        # (C,) int64
    sizes: np.ndarray                # (F,) int64


def read_ply(data: bytes, name: str) -> PlyPolygons:
    # Casts of NaN or huge values warn; such values are refused after.
    with np.errstate(all="ignore"):
        return _read_ply(data, name)


def _read_ply(data: bytes, name: str) -> PlyPolygons:
    try:
        header_end, order, elements = _header(data)
        _check_counts(elements, name)
        body = _Ascii(data, header_end) if order is None else _Binary(data, header_end, order)
        columns, lists = {}, {}
        for element in elements:
            wanted = element.name in ("vertex", "face")
            values, lists_of = body.element(element, keep=wanted)
            if wanted:
                columns[element.name] = values
                lists[element.name] = lists_of
    except _Bad as exc:
        raise MeshError(name, f"not a readable PLY file: {exc}") from None
    return _polygons(columns, lists, name)


def _header(data: bytes):
    end = data.find(b"end_header", 0, MAX_HEADER_BYTES)
    if not data.startswith(b"ply") or end < 0:
        raise _Bad("no 'ply' ... 'end_header' header at its start")
    newline = data.find(b"\n", end)
    body_start = len(data) if newline < 0 else newline + 1
    try:
        lines = data[:end].decode("ascii").splitlines()
    except UnicodeDecodeError:
        raise _Bad("its header is not ASCII text") from None
    order, elements = "missing", []
    for number, line in enumerate(lines[1:], start=2):
        words = line.split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "format" and len(words) >= 2 and words[1] in _FORMATS:
            order = _FORMATS[words[1]]
        elif words[0] == "element" and len(words) == 3 and words[2].isdigit():
            elements.append(_Element(words[1], int(words[2]), []))
        elif words[0] == "property" and elements:
            elements[-1].properties.append(_property(words, number))
        else:
            raise _Bad(f"header line {number}: {line.strip()[:60]!r} is not a PLY header line")
    if order == "missing":
        raise _Bad("its header has no 'format ascii|binary_little_endian|binary_big_endian' line")
    return body_start, order, elements


def _property(words: list[str], number: int) -> _Property:
    if len(words) == 3 and words[1] in _TYPES:
        return _Property(words[2], _TYPES[words[1]])
    if len(words) == 5 and words[1] == "list" and words[2] in _TYPES and words[3] in _TYPES \
            and _TYPES[words[2]][0] in "iu":
        return _Property(words[4], _TYPES[words[3]], _TYPES[words[2]])
    raise _Bad(f"header line {number}: property {' '.join(words[1:])[:60]!r} has an unknown type")


def _check_counts(elements: list[_Element], name: str) -> None:
    for element in elements:
        if element.name == "vertex":
            check_count(element.count, MAX_VERTICES, "vertices", name)
        elif element.name == "face":
            check_count(element.count, MAX_FACES, "faces", name)
        elif element.count > MAX_FACES:  # anything else is skipped, but not for ever
            check_count(element.count, MAX_FACES, f"'{element.name}' elements", name)


class _Ascii:
    """The body as one stream of numbers."""

    def __init__(self, data: bytes, start: int):
        body = data[start:]
        if not body.strip():
            self.numbers = np.zeros(0)
        else:
            try:
                self.numbers = np.fromstring(body, dtype=np.float64, sep=" ")
            except ValueError:
                raise _Bad("its body holds something that is not a number") from None
        self.at = 0

    def element(self, element: _Element, keep: bool):
        width = len(element.properties)
        numbers, count = self.numbers, element.count
        if all(p.count_kind is None for p in element.properties):
            end = self.at + count * width
            self._need(end, element)
            values = numbers[self.at:end].reshape(count, width)
            self.at = end
            return ({p.name: values[:, i] for i, p in enumerate(element.properties)} if keep else {}), {}
        starts = self._record_starts(element)
        columns, lists = {}, {}
        for i, prop in enumerate(element.properties):
            where = starts[:, i]
            if prop.count_kind is None:
                columns[prop.name] = numbers[where]
            elif keep:
                sizes = numbers[where].astype(np.int64)
                lists[prop.name] = (sizes, numbers[_items(where + 1, sizes, 1)])
        return columns, lists

    def _first_width(self, props) -> int:
        """Numbers in the first record."""
        at = self.at
        for prop in props:
            at += 1 if prop.count_kind is None else 1 + self._count_at(at)
        return at - self.at

    def _record_starts(self, element: _Element) -> np.ndarray:
        """(count, properties) positions of each property's first number."""
        numbers, count, props = self.numbers, element.count, element.properties
        # Usually every list of an element has one length: check that at once.
        width = self._first_width(props) if count else 0
        uniform = self._uniform(element, width)
        if uniform is not None:
            self.at += count * width
            return uniform
        starts = np.empty((count, len(props)), np.int64)
        at, size = self.at, numbers.shape[0]
        for row in range(count):
            for i, prop in enumerate(props):
                starts[row, i] = at
                at += 1 if prop.count_kind is None else 1 + self._count_at(at)
                if at > size:
                    self._need(at, element)
        self.at = at
        return starts

    def _uniform(self, element: _Element, width: int):
        count, props = element.count, element.properties
        end = self.at + count * width
        if width == 0 or end > self.numbers.shape[0]:
            return None
        grid = self.numbers[self.at:end].reshape(count, width)
        columns, position = [], 0
        for prop in props:
            columns.append(position)
            if prop.count_kind is not None:
                length = grid[0, position]
                if not np.all(grid[:, position] == length):
                    return None
                position += int(length)
            position += 1
        return self.at + np.arange(count)[:, None] * width + np.array(columns)

    def _count_at(self, at: int) -> int:
        if at >= self.numbers.shape[0]:
            raise _Bad("the file ends before its last element")
        value = self.numbers[at]
        if not (np.isfinite(value) and value >= 0 and value == int(value) and value <= 1 << 31):
            raise _Bad(f"a list length of {value!r}")
        return int(value)

    def _need(self, end: int, element: _Element) -> None:
        if end > self.numbers.shape[0]:
            raise _Bad(f"it ends before its {element.count} '{element.name}' elements do")


def _items(first: np.ndarray, sizes: np.ndarray, step: int) -> np.ndarray:
    """Where each item of every list is: list f's item j at first[f] + j * step."""
    within = np.arange(int(sizes.sum()), dtype=np.int64)
    within -= np.repeat(np.cumsum(sizes) - sizes, sizes)
    within *= step
    within += np.repeat(first, sizes)
    return within


class _Binary:
    def __init__(self, data: bytes, start: int, order: str):
        self.data, self.at, self.order = data, start, order
        self.view = np.frombuffer(data, np.uint8)

    def element(self, element: _Element, keep: bool):
        props = element.properties
        if all(p.count_kind is None for p in props):
            dtype = np.dtype([(f"p{i}", self.order + p.kind) for i, p in enumerate(props)])
            records = self._records(element, dtype)
            return ({p.name: records[f"p{i}"].astype(np.float64) for i, p in enumerate(props)}
                    if keep else {}), {}
        records = self._uniform_records(element)
        if records is not None:  # every list one length: the values straight from the records
            return self._from_records(element, records, keep)
        starts = self._record_starts(element)
        columns, lists = {}, {}
        for i, prop in enumerate(props):
            where = starts[:, i]
            if prop.count_kind is None:
                columns[prop.name] = self._values_at(where, prop.kind).astype(np.float64)
            elif keep:
                sizes = self._values_at(where, prop.count_kind).astype(np.int64)
                first = where + np.dtype(prop.count_kind).itemsize
                items = _items(first, sizes, np.dtype(prop.kind).itemsize)
                lists[prop.name] = (sizes, self._values_at(items, prop.kind))
        return columns, lists

    @staticmethod
    def _from_records(element: _Element, records: np.ndarray, keep: bool):
        """An element's columns and lists from its records (no offsets per item)."""
        columns, lists = {}, {}
        for i, prop in enumerate(element.properties):
            if prop.count_kind is None:
                columns[prop.name] = records[f"p{i}"].astype(np.float64)
            elif keep:
                sizes = records[f"n{i}"].astype(np.int64)
                values = (records[f"p{i}"].reshape(-1) if f"p{i}" in records.dtype.names
                          else np.zeros(0, np.dtype(prop.kind)))
                lists[prop.name] = (sizes, values)
        return columns, lists

    def _records(self, element: _Element, dtype: np.dtype) -> np.ndarray:
        end = self.at + element.count * dtype.itemsize
        if end > len(self.data):
            raise _Bad(f"it ends before its {element.count} '{element.name}' elements do")
        records = np.frombuffer(self.data, dtype, element.count, self.at)
        self.at = end
        return records

    def _values_at(self, offsets: np.ndarray, kind: str) -> np.ndarray:
        """The value of type `kind` starting at each byte offset (unaligned reads)."""
        dtype = np.dtype(self.order + kind)
        every = np.ndarray((len(self.data) - dtype.itemsize + 1,), dtype, self.data, 0, (1,))
        return every[offsets]

    def _record_starts(self, element: _Element) -> np.ndarray:
        props, count = element.properties, element.count
        sizes = [(np.dtype(p.kind).itemsize, None if p.count_kind is None else np.dtype(self.order + p.count_kind))
                 for p in props]
        starts = np.empty((count, len(props)), np.int64)
        at, data = self.at, self.data
        for row in range(count):
            for i, (item, count_type) in enumerate(sizes):
                starts[row, i] = at
                if count_type is None:
                    at += item
                    continue
                end = at + count_type.itemsize
                if end > len(data):
                    raise _Bad(f"it ends before its {count} '{element.name}' elements do")
                length = int.from_bytes(data[at:end], "little" if self.order == "<" else "big",
                                        signed=count_type.kind == "i")
                if length < 0:
                    raise _Bad(f"a list length of {length}")
                at = end + length * item
        if at > len(data):
            raise _Bad(f"it ends before its {count} '{element.name}' elements do")
        self.at = at
        return starts

    def _uniform_records(self, element: _Element):
        """The element's records (a view of the bytes), read past, when every
        list has the first record's length; None (nothing read) when not."""
        props, count = element.properties, element.count
        if count == 0:
            return None
        fields = []
        for i, prop in enumerate(props):
            if prop.count_kind is None:
                fields.append((f"p{i}", self.order + prop.kind))
                continue
            count_type = np.dtype(self.order + prop.count_kind)
            offset = self.at + np.dtype(fields).itemsize if fields else self.at
            if offset + count_type.itemsize > len(self.data):
                raise _Bad(f"it ends before its {count} '{element.name}' elements do")
            length = int(np.frombuffer(self.data, count_type, 1, offset)[0])
            if length < 0:
                return None
            fields.append((f"n{i}", count_type))
            if length:
                fields.append((f"p{i}", self.order + prop.kind, (length,)))
        dtype = np.dtype(fields)
        if self.at + count * dtype.itemsize > len(self.data):
            return None
        records = np.frombuffer(self.data, dtype, count, self.at)
        for i, prop in enumerate(props):
            if prop.count_kind is not None and not np.all(records[f"n{i}"] == records[f"n{i}"][0]):
                return None
        self.at += count * dtype.itemsize
        return records


def _polygons(columns: dict, lists: dict, name: str) -> PlyPolygons:
    vertex = columns.get("vertex", {})
    if not all(axis in vertex for axis in "xyz"):
        raise MeshError(name, "the file has no 'vertex' element with x, y and z")
    positions = np.stack([vertex[axis] for axis in "xyz"], axis=1).astype(np.float64)
    normals = None
    if all(axis in vertex for axis in ("nx", "ny", "nz")):
        normals = np.stack([vertex[axis] for axis in ("nx", "ny", "nz")], axis=1).astype(np.float64)
    faces = lists.get("face", {})
    found = next((faces[key] for key in _INDEX_NAMES if key in faces), None)
    if found is None:
        raise MeshError(name, "no faces (no 'face' element with a vertex_indices list)")
    sizes, values = found
    if values.dtype.kind == "f" and not np.all((values == np.floor(values)) & (np.abs(values) < 2.0 ** 62)):
        raise MeshError(name, "a face's vertex index is not a whole number of a vertex")
    return PlyPolygons(positions, normals, values.astype(np.int64), sizes)
