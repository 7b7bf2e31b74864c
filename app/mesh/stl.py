"""Binary STL, read with numpy straight from the file's bytes.

A binary STL is an 80-byte header, a little-endian uint32 triangle count
and then 50 bytes per triangle: a facet normal, three corners (float32
each) and a uint16 attribute. It is binary when its size is exactly that
(trimesh's rule too: anything else is taken for ASCII STL, read by trimesh).

STL repeats every corner in every triangle that uses it; the corners are
welded by exact position into shared vertices, so the mesh holds each point
once (as a float64 (V, 3) and (F, 3) faces), not three float64 copies per
triangle. The facet normals are not read: STL writers fill them unreliably
(often with zeros), so normals are computed from the faces, as before.
"""
from __future__ import annotations

import numpy as np

from .limits import MAX_FACES, check_count
from .weld import weld_exact

HEADER_BYTES = 84
_RECORD = np.dtype([("normal", "<f4", (3,)), ("corners", "<f4", (3, 3)), ("attribute", "<u2")])
# Triangles converted to float64 at a time: the corners' float64 copy, and
# welding's temporaries, stay a few MB beside the file's bytes.
CHUNK = 1 << 16


def binary_triangle_count(data: bytes) -> int | None:
    """The triangle count of a binary STL, or None when `data` is not one."""
    if len(data) < HEADER_BYTES:
        return None
    count = int.from_bytes(data[80:84], "little")
    return count if len(data) - HEADER_BYTES == count * _RECORD.itemsize else None


def read_binary_stl_taking(box: list, count: int, name: str) -> tuple[np.ndarray, np.ndarray]:
    """(positions (V, 3) float64, faces (F, 3) int64) of the binary STL whose
    bytes are the one item of `box`, which it empties: the bytes are let go
    once the corners are copied out (as float32, welded before float64)."""
    check_count(count, MAX_FACES, "triangles", name)
    data = box.pop()
    # (F, 3, 3) from the records' bytes, one contiguous float32 copy.
    corners = (np.frombuffer(data, _RECORD, count, HEADER_BYTES)["corners"] + np.float32(0.0)).reshape(-1, 3)
    del data
    return weld_corners(corners)


def weld_corners(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Shared vertices of (3F, 3) triangle corners (any float type): equal
    positions (exactly, -0.0 as 0.0) become one vertex; faces in the corners' order."""
    ids, count = weld_exact(corners)
    positions = np.empty((count, 3))
    for start in range(0, corners.shape[0], 3 * CHUNK):
        part = slice(start, start + 3 * CHUNK)
        positions[ids[part]] = corners[part]
    return positions, ids.reshape(-1, 3)
