"""Polygons read from any format (PLY, OFF) to MeshData, through the same
triangulation as OBJ's (app.mesh.polygons) and the same checks."""
from __future__ import annotations

import numpy as np

from .assemble import assemble_mesh
from .errors import MeshError
from .limits import MAX_CORNERS, MAX_FACES, MAX_POLYGON_CORNERS, check_count, check_polygon_size
from .model import MeshData
from .normals import unit_normals
from .polygons import triangulate


def polygon_mesh_taking(box: list, crease_angle_deg: float, name: str) -> MeshData:
    """MeshData of polygons given corner by corner, from the list `box` =
    [positions, corner_vertex, sizes, vertex_normals], which it empties so
    that the corners are let go once triangulated, before the mesh is
    assembled (where the most memory is in use: docs/limits.md).

    positions: (V, 3); corner_vertex: (C,) 0-based vertex of each corner,
    faces concatenated; sizes: (F,) corners per face; vertex_normals: (V, 3)
    or None (the file has none).
    """
    positions, corner_vertex, sizes, vertex_normals = box
    box.clear()
    check_count(sizes.shape[0], MAX_FACES, "faces", name)
    check_count(corner_vertex.shape[0], MAX_CORNERS, "face corners", name)
    if sizes.shape[0] == 0:
        raise MeshError(name, "no faces")
    short = np.flatnonzero(sizes < 3)
    if short.size:
        raise MeshError(name, f"face {int(short[0]) + 1} has {int(sizes[short[0]])} corners (at least 3)")
    check_polygon_size(sizes, name)
    if not np.all(np.isfinite(positions)):
        row = int(np.flatnonzero(~np.all(np.isfinite(positions), axis=1))[0])
        raise MeshError(name, f"vertex {row + 1} has a non-finite coordinate")
    bad = np.flatnonzero((corner_vertex < 0) | (corner_vertex >= positions.shape[0]))
    if bad.size:
        face = int(np.searchsorted(np.cumsum(sizes), bad[0], side="right"))
        raise MeshError(name, f"face {face + 1} refers to vertex {int(corner_vertex[bad[0]])}, which does "
                              f"not exist (the file has {positions.shape[0]}, numbered from 0)")
    triangles = triangulate(positions, corner_vertex, sizes)
    faces = corner_vertex[triangles]
    del triangles, corner_vertex, sizes
    if vertex_normals is None:
        return assemble_mesh(positions, faces, None, np.zeros((0, 3)), crease_angle_deg, name)
    table = unit_normals(np.where(np.isfinite(vertex_normals), vertex_normals, 0.0))
    return assemble_mesh(positions, faces, faces, table, crease_angle_deg, name)


__all__ = ["MAX_POLYGON_CORNERS", "polygon_mesh_taking"]
