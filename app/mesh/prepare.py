"""MeshData to PreparedMesh: unused vertices dropped, re-centred in float64."""
from __future__ import annotations

import dataclasses

import numpy as np

from .errors import MeshError
from .model import MeshData, PreparedMesh
from .weld import weld_exact


def prepare(data: MeshData, normalize: bool) -> PreparedMesh:
    """Re-centre (and with ``normalize`` scale to unit radius) a mesh.

    The bounding box of the vertices used by faces is centred at the origin.
    normalize=True also scales so the farthest used vertex is at distance 1,
    and the result is the object itself (``to_object`` = identity).
    normalize=False keeps the file's units: ``to_object`` translates back by
    the centre, so float32 positions stay precise far from the origin.
    """
    data = drop_unused_vertices(data)
    centre = bounding_box_centre(data.positions)
    local = data.positions - centre
    to_object = np.eye(4)
    if normalize:
        local = local / _radius(local, data.name)
    else:
        to_object[:3, 3] = centre
    return PreparedMesh(
        data=data,
        positions=local,
        to_object=to_object,
        closed=is_closed(data.positions, data.faces),
        bounds_min=local.min(axis=0),
        bounds_max=local.max(axis=0),
    )


def drop_unused_vertices(data: MeshData) -> MeshData:
    """The same mesh without vertices that no face uses."""
    used = np.zeros(data.vertex_count, bool)
    used[data.faces] = True
    if used.all():
        return data
    new_index = np.cumsum(used) - 1
    return dataclasses.replace(
        data, positions=data.positions[used], normals=data.normals[used],
        faces=new_index[data.faces])


def bounding_box_centre(positions: np.ndarray) -> np.ndarray:
    # Halving before adding cannot overflow, even near the float64 maximum.
    return positions.min(axis=0) / 2 + positions.max(axis=0) / 2


def _radius(local: np.ndarray, name: str) -> float:
    """Largest distance from the origin, without overflow at 1e200 and beyond."""
    largest = float(np.max(np.abs(local)))
    if largest == 0.0:
        raise MeshError(name or "mesh", "all vertices are at one point: cannot normalise")
    return largest * float(np.max(np.linalg.norm(local / largest, axis=1)))


def is_closed(positions: np.ndarray, faces: np.ndarray) -> bool:
    """Every edge shared by exactly two faces that run it in opposite directions.

    Vertices are merged by exact position first, since files split them at
    normal seams. Faces that collapse to an edge (a repeated vertex) are left
    out: they cover nothing and would otherwise pair with themselves.
    """
    welded, count = weld_exact(positions)
    corners = welded[faces]
    proper = (corners[:, 0] != corners[:, 1]) & (corners[:, 1] != corners[:, 2]) & \
             (corners[:, 2] != corners[:, 0])
    corners = corners[proper]
    if corners.shape[0] == 0:
        return False
    start = corners.reshape(-1)
    end = np.roll(corners, -1, axis=1).reshape(-1)
    undirected = np.minimum(start, end) * count + np.maximum(start, end)
    # Sorted, a well-used edge shows as 2k (run high to low) then 2k+1 (low to high).
    key = np.sort(undirected * 2 + (start < end))
    return bool(np.all(key[0::2] % 2 == 0) and np.array_equal(key[1::2], key[0::2] + 1))
