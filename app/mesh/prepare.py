"""MeshData to PreparedMesh: unused vertices dropped, re-centred in float64."""
from __future__ import annotations

import dataclasses

import numpy as np

from .errors import MeshError
from .model import MeshData, PreparedMesh
from .weld import distinct, weld_exact


def prepare(data: MeshData, normalize: bool, frame_of: MeshData | None = None) -> PreparedMesh:
    """Re-centre (and with ``normalize`` scale to unit radius) a mesh.

    The bounding box of the vertices used by faces is centred at the origin.
    normalize=True also scales so the farthest used vertex is at distance 1,
    and the result is the object itself (``to_object`` = identity).
    normalize=False keeps the file's units: ``to_object`` translates back by
    the centre, so float32 positions stay precise far from the origin.
    ``frame_of``: a prepared mesh's data, to place `data` exactly as that
    one was placed (a finer version of a mesh over the coarse one).
    """
    data = drop_unused_vertices(data)
    # Before the re-centred copy is made: the closed test's temporaries are
    # the largest of preparing, so the two are not held at once.
    closed = is_closed(data.positions, data.faces, data.position_ids)
    low, high = column_bounds(data.positions)
    frame_low, frame_high = (low, high) if frame_of is None else column_bounds(frame_of.positions)
    # Halving before adding cannot overflow, even near the float64 maximum.
    centre = frame_low / 2 + frame_high / 2
    local = data.positions - centre
    # Rounding is monotonic, so the box of the moved (and scaled) points is
    # the moved (and scaled) box: no second pass over the vertices.
    low, high = low - centre, high - centre
    to_object = np.eye(4)
    if normalize:
        radius = (_radius(local, low, high, data.name) if frame_of is None else
                  _radius(frame_of.positions - centre, frame_low - centre, frame_high - centre, data.name))
        local /= radius
        low, high = low / radius, high / radius
    else:
        to_object[:3, 3] = centre
    return PreparedMesh(
        data=data,
        positions=local,
        to_object=to_object,
        closed=closed,
        bounds_min=low,
        bounds_max=high,
    )


def drop_unused_vertices(data: MeshData) -> MeshData:
    """The same mesh without vertices that no face uses."""
    used = np.zeros(data.vertex_count, bool)
    used[data.faces] = True
    if used.all():
        return data
    new_index = np.cumsum(used) - 1
    ids = data.position_ids[used] if data.position_ids is not None else None
    return dataclasses.replace(
        data, positions=data.positions[used], normals=data.normals[used],
        faces=new_index[data.faces], position_ids=ids)


def column_bounds(positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-axis minimum and maximum.

    Reducing each column is much faster than min(axis=0) over (n, 3) rows.
    """
    low = np.array([positions[:, k].min() for k in range(3)])
    high = np.array([positions[:, k].max() for k in range(3)])
    return low, high


def _radius(local: np.ndarray, low: np.ndarray, high: np.ndarray, name: str) -> float:
    """Largest distance from the origin, without overflow at 1e200 and beyond."""
    largest = float(max(-low.min(), high.max()))
    if largest == 0.0:
        raise MeshError(name or "mesh", "all vertices are at one point: cannot normalise")
    scaled = local / largest
    return largest * float(np.sqrt(np.einsum("ij,ij->i", scaled, scaled).max()))


def is_closed(positions: np.ndarray, faces: np.ndarray,
              position_ids: np.ndarray | None = None) -> bool:
    """Every edge shared by exactly two faces that run it in opposite directions.

    Vertices are merged by exact position first (or by ``position_ids``,
    which say the same), since files split them at normal seams. Faces that
    collapse to an edge (a repeated vertex) are left out: they cover nothing
    and would otherwise pair with themselves.
    """
    if position_ids is None:
        welded, count = weld_exact(positions)
    else:
        welded, count = position_ids, int(position_ids.max()) + 1 if position_ids.size else 0
    # Every point its own (the usual shared-vertex file): faces as they are, no copy.
    corners = faces if distinct((welded, count)) else welded[faces]
    proper = (corners[:, 0] != corners[:, 1]) & (corners[:, 1] != corners[:, 2]) & \
             (corners[:, 2] != corners[:, 0])
    if not proper.all():  # the usual mesh has no collapsed face: no copy
        corners = corners[proper]
    if corners.shape[0] == 0:
        return False
    # One array of edge keys, filled a column (corner k to k + 1) at a time:
    # this runs on every mesh loaded, so its temporaries stay one per face.
    key = np.empty(corners.shape, np.int64)
    for k in range(3):
        start, end, column = corners[:, k], corners[:, (k + 1) % 3], key[:, k]
        np.minimum(start, end, out=column)
        column *= count
        column += np.maximum(start, end)
        # Sorted, a well-used edge shows as 2k (run high to low) then 2k+1 (low to high).
        column *= 2
        column += start < end
    del start, end, column, corners
    key = key.reshape(-1)
    key.sort()
    if key.shape[0] % 2:
        return False
    pairs = key.reshape(-1, 2)
    for start in range(0, pairs.shape[0], _PAIR_CHUNK):  # temporaries of a chunk, not of the mesh
        low, high = pairs[start:start + _PAIR_CHUNK, 0], pairs[start:start + _PAIR_CHUNK, 1]
        if np.any(low & 1) or not np.array_equal(high, low + 1):
            return False
    return True


_PAIR_CHUNK = 1 << 16
