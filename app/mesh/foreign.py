"""PLY, STL, OFF and glTF files, read through trimesh and converted at once.

trimesh is imported here only, on first use: starting the program on the
default scene (a built-in) must not pay for it.

``trimesh.load(..., force="mesh")`` flattens scenes through a concatenation
that drops the file's vertex normals (a PLY with nx/ny/nz comes back with
normals recomputed), so scenes are flattened here instead, keeping normals
only where the file had them.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .assemble import assemble_mesh
from .errors import MeshError
from .model import MeshData
from .normals import unit_normals

FOREIGN_SUFFIXES = {".ply": "ply", ".stl": "stl", ".off": "off", ".glb": "glb", ".gltf": "gltf"}


def read_foreign(path: Path, name: str, crease_angle_deg: float) -> MeshData:
    """MeshData from a non-OBJ mesh file, normals kept only if it had them."""
    parts = [_part_arrays(mesh, transform, name) for mesh, transform in _load_parts(path, name)]
    if not parts:
        raise MeshError(name, "no faces")
    positions, faces, corner_normal, table = _concatenate(parts)
    if not np.all(np.isfinite(positions)):
        raise MeshError(name, "a vertex has a non-finite coordinate")
    return assemble_mesh(positions, faces, corner_normal, table, crease_angle_deg, name)


def _load_parts(path: Path, name: str):
    """(trimesh.Trimesh, 4x4 transform) for every triangle mesh in the file."""
    try:
        import trimesh
        loaded = trimesh.load(str(path), file_type=FOREIGN_SUFFIXES[path.suffix.lower()],
                              process=False)
    except Exception as exc:  # trimesh raises anything from KeyError to struct.error
        raise MeshError(name, _load_failure(path, exc)) from None
    if isinstance(loaded, trimesh.Trimesh):
        return [(loaded, np.eye(4))]
    if not isinstance(loaded, trimesh.Scene):
        return []
    parts = []
    for node in loaded.graph.nodes_geometry:
        transform, geometry_name = loaded.graph[node]
        mesh = loaded.geometry.get(geometry_name)
        if isinstance(mesh, trimesh.Trimesh) and len(mesh.faces):
            parts.append((mesh, np.asarray(transform, np.float64)))
    return parts


def _load_failure(path: Path, exc: Exception) -> str:
    kind = path.suffix.lstrip(".").upper()
    if isinstance(exc, ImportError):
        # trimesh reaches for an optional module (charset_normalizer) when a
        # file is neither valid binary nor valid UTF-8 text: i.e. garbage.
        return f"not a readable {kind} file (neither valid binary nor text)"
    return f"cannot read {kind} file: {type(exc).__name__}: {exc}"


def _part_arrays(mesh, transform: np.ndarray, name: str):
    """float64 positions, int64 faces and file normals (or None) in scene space."""
    positions = np.asarray(mesh.vertices, np.float64)
    faces = np.asarray(mesh.faces, np.int64).reshape(-1, 3)
    if faces.size and (faces.min() < 0 or faces.max() >= positions.shape[0]):
        raise MeshError(name, "a face refers to a vertex that does not exist")
    # Normals the loader found in the file sit in the cache before anything
    # asks for them; trimesh would otherwise compute them on first access.
    normals = mesh._cache.cache.get("vertex_normals") if "vertex_normals" in mesh._cache else None
    if normals is not None and np.shape(normals) != positions.shape:
        normals = None  # not one per vertex: not usable as vertex normals
    linear = transform[:3, :3]
    positions = positions @ linear.T + transform[:3, 3]
    if normals is not None:
        normals = unit_normals(np.asarray(normals, np.float64) @ np.linalg.inv(linear))
    if np.linalg.det(linear) < 0:
        faces = faces[:, ::-1]  # a mirroring node swaps which side is the front
    return positions, faces, normals


def _concatenate(parts):
    """One mesh of all parts; corners of parts without file normals get -1."""
    positions = np.concatenate([p for p, _, _ in parts])
    offsets = np.cumsum([0] + [p.shape[0] for p, _, _ in parts[:-1]])
    faces = np.concatenate([f + o for (_, f, _), o in zip(parts, offsets)])
    tables, corner_normal, table_size = [], [], 0
    for (_, part_faces, normals), offset in zip(parts, offsets):
        if normals is None:
            corner_normal.append(np.full(part_faces.shape, -1, np.int64))
        else:
            corner_normal.append(part_faces + table_size)
            tables.append(normals)
            table_size += normals.shape[0]
    if not tables:
        return positions, faces, None, np.zeros((0, 3))
    return positions, faces, np.concatenate(corner_normal), np.concatenate(tables)
