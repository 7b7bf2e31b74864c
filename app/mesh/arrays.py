"""A mesh held in memory (a notebook's arrays, a trimesh.Trimesh) as MeshData,
made exactly as the same mesh written to an OBJ file is read: the same
normals (the arrays' own, as `vn` lines used by the corners of their vertex,
or computed from the faces at the crease angle when none are given), the
same split vertices, the same checks. Bad arrays raise MeshError, one line.
"""
from __future__ import annotations

import hashlib

import numpy as np

from .assemble import assemble_mesh
from .errors import MeshError
from .limits import MAX_FACES, MAX_VERTICES, check_count
from .model import MeshData
from .normals import unit_normals

NAME = "mesh"  # what errors name: the `mesh=` argument


def mesh_arrays(mesh) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """(positions, faces, normals or None) of a trimesh.Trimesh or of a
    (positions, faces[, normals]) tuple, checked and as float64 / int64.
    A Trimesh's own vertex normals are not used (trimesh computes them its
    own way): pass a tuple with them to light by those."""
    if hasattr(mesh, "vertices") and hasattr(mesh, "faces"):  # trimesh.Trimesh, without importing trimesh
        parts = (mesh.vertices, mesh.faces)
    elif isinstance(mesh, (tuple, list)) and len(mesh) in (2, 3):
        parts = tuple(mesh)
    else:
        raise MeshError(NAME, "expected a trimesh.Trimesh or a (positions, faces) or (positions, faces, "
                              f"normals) tuple of arrays, got {type(mesh).__name__}")
    positions = _rows(parts[0], "positions", np.float64)
    faces = _rows(parts[1], "faces", None)
    normals = _rows(parts[2], "normals", np.float64) if len(parts) == 3 and parts[2] is not None else None
    check_count(positions.shape[0], MAX_VERTICES, "vertices", NAME)
    check_count(faces.shape[0], MAX_FACES, "faces", NAME)
    if not np.all(np.isfinite(positions)):
        row = int(np.flatnonzero(~np.all(np.isfinite(positions), axis=1))[0])
        raise MeshError(NAME, f"positions[{row}] is not finite: {positions[row].tolist()}")
    faces = _indices(faces, positions.shape[0])
    if normals is not None and normals.shape[0] != positions.shape[0]:
        raise MeshError(NAME, f"expected one normal per position ({positions.shape[0]}), got {normals.shape[0]}")
    return positions, faces, normals


def _rows(value, what: str, dtype) -> np.ndarray:
    """An (N, 3) numeric array, N >= 1."""
    try:
        # A copy: the mesh may keep these rows as they are (assemble_mesh), and
        # must not change when the caller later changes its own array.
        array = np.array(value) if dtype is None else np.array(value, dtype=dtype)
    except (TypeError, ValueError) as exc:
        raise MeshError(NAME, f"{what}: expected an (N, 3) array of numbers ({exc})") from None
    if array.ndim != 2 or array.shape[1] != 3 or array.shape[0] == 0:
        raise MeshError(NAME, f"{what}: expected an (N, 3) array with N >= 1, got shape {array.shape}")
    if dtype is None and not np.issubdtype(array.dtype, np.integer):
        raise MeshError(NAME, f"{what}: expected whole-number indices, got {array.dtype}")
    return array


def _indices(faces: np.ndarray, count: int) -> np.ndarray:
    """faces as int64, each index in [0, count)."""
    bad = (faces < 0) | (faces >= count)
    if np.any(bad):
        row = int(np.flatnonzero(np.any(bad, axis=1))[0])
        raise MeshError(NAME, f"faces[{row}] = {faces[row].tolist()}: an index out of range "
                              f"(there are {count} positions, indices 0 to {count - 1})")
    return faces.astype(np.int64)


def mesh_data(arrays: tuple, crease_angle_deg: float = 180.0) -> MeshData:
    """MeshData of `mesh_arrays`' result, as the same mesh's OBJ would read."""
    positions, faces, normals = arrays
    if normals is None:
        return assemble_mesh(positions, faces, None, np.zeros((0, 3)), crease_angle_deg, NAME)
    # As `f a//a b//b c//c`: each corner uses its vertex's normal.
    return assemble_mesh(positions, faces, faces, unit_normals(normals), crease_angle_deg, NAME)


def fingerprint(arrays: tuple) -> str:
    """Of `mesh_arrays`' result; equal for equal arrays (one upload per content)."""
    digest = hashlib.blake2b(digest_size=16)
    for array in arrays:
        if array is not None:
            digest.update(str(array.shape).encode())
            digest.update(np.ascontiguousarray(array).tobytes())
    return digest.hexdigest()
