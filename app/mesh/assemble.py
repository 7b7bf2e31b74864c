"""Triangles with per-corner normal choices to shared-vertex MeshData.

A GPU vertex carries one position and one normal, so a file vertex used with
two different normals (a hard edge, per-face normals) becomes two vertices.
"""
from __future__ import annotations

import numpy as np

from .errors import MeshError
from .grouping import bits_for, group_keys
from .model import MeshData
from .normals import any_face_has_area, corner_normals
from .weld import weld_exact


def assemble_mesh(positions: np.ndarray, faces: np.ndarray, corner_normal: np.ndarray | None,
                  normal_table: np.ndarray, crease_angle_deg: float, name: str) -> MeshData:
    """Build MeshData, computing normals for corners the source left without.

    positions: (V, 3) float64; faces: (F, 3) vertex indices.
    corner_normal: (F, 3) row of ``normal_table`` per corner, -1 for none
    (None: no corner has one). normal_table: (N, 3) unit or zero normals.
    """
    if faces.shape[0] == 0:
        raise MeshError(name, "no faces")
    if not any_face_has_area(positions, faces):  # it would draw nothing and say nothing
        count = faces.shape[0]
        which = "its one triangle" if count == 1 else f"each of its {count} triangles"
        raise MeshError(name, f"no face has any area (the corners of {which} lie on one line): nothing to draw")
    # Welding the file's vertices once serves both smoothing and, passed on
    # as position_ids, the closed test after vertices are split.
    welded = weld_exact(positions)
    from_file = corner_normal is not None and not np.any(corner_normal < 0)
    if from_file:
        table, source = normal_table, corner_normal
    else:
        computed = corner_normals(positions, faces, crease_angle_deg, welded)
        source = computed.group
        if corner_normal is not None:  # some corners have the file's normal: kept
            source = np.where(corner_normal < 0, source + normal_table.shape[0], corner_normal)
        elif normal_table.shape[0]:
            source = source + normal_table.shape[0]  # not in place: the group may be `faces`
        table = np.concatenate((normal_table, computed.normals)) if normal_table.shape[0] else computed.normals
        del computed
    del corner_normal
    vertex_of_corner, vertex_position, vertex_source = split_vertices(faces, source)
    del faces, source
    return MeshData(
        positions=_taken(positions, vertex_position),
        normals=_taken(table, vertex_source),
        faces=vertex_of_corner,
        normals_from_file=from_file,
        name=name,
        position_ids=_taken(welded[0], vertex_position),
    )


def _taken(rows: np.ndarray, index: np.ndarray) -> np.ndarray:
    """rows[index], or rows itself when index is 0..n-1 (every vertex kept as it is)."""
    if index.shape[0] == rows.shape[0] and np.array_equal(index, np.arange(rows.shape[0])):
        return rows
    return rows[index]


def split_vertices(faces: np.ndarray, source: np.ndarray):
    """One vertex per distinct (position, normal) pair used by a corner.

    Returns the new faces and, per new vertex, its position and normal rows.
    Where every position is always used with the same normal (smooth files,
    computed smooth normals) the file's vertices are kept as they are.
    """
    count = int(faces.max()) + 1
    normal_of_vertex = np.zeros(count, np.int64)
    normal_of_vertex[faces] = source
    if np.array_equal(normal_of_vertex[faces], source):
        return faces.astype(np.int64, copy=False), np.arange(count), normal_of_vertex
    width = int(source.max()) + 1
    key = faces.reshape(-1).astype(np.int64) * width + source.reshape(-1)
    new_faces, _, unique_key = group_keys(key, bits_for(count * width - 1))
    unique_key = unique_key.astype(np.int64)
    return new_faces.reshape(faces.shape), unique_key // width, unique_key % width
