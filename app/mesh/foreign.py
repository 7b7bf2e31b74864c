"""PLY, STL, OFF and glTF files: PLY, OFF and binary STL by our own readers
(app/mesh/ply.py, off.py, stl.py), ASCII STL and glTF through trimesh's
public loaders, converted at once.

trimesh is imported here only, on first use: starting the program on the
default scene (a built-in) must not pay for it.

The format loaders (`trimesh.exchange.stl.load_stl`, `gltf.load_glb`, ...)
return plain arrays, with `vertex_normals` only when the file has normals, so
nothing here builds a trimesh.Trimesh (which would compute normals of its
own) or looks into trimesh's private state. A glTF scene's node transforms
are applied here, walking the loader's graph edges from the root.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .assemble import assemble_mesh
from .errors import MeshError
from .model import MeshData
from .normals import unit_normals
from .off import read_off_taking
from .ply import read_ply
from .polygon_mesh import polygon_mesh_taking
from .stl import binary_triangle_count, read_binary_stl_taking, weld_corners

FOREIGN_SUFFIXES = {".ply": "ply", ".stl": "stl", ".off": "off", ".glb": "glb", ".gltf": "gltf"}


def read_foreign(path: Path, name: str, crease_angle_deg: float, box: list | None = None) -> MeshData:
    """MeshData from a non-OBJ mesh file, normals kept only if it had them.

    `box`: a one-item list holding the file's bytes, emptied here once they
    are no longer needed (as parse_obj_taking does), so that they are let go
    before the mesh is assembled. PLY and OFF (polygons) and binary STL are
    read by our own readers from those bytes; ASCII STL and glTF through
    trimesh (which reads the file again).
    """
    kind = FOREIGN_SUFFIXES[path.suffix.lower()]
    data = box.pop() if box else None
    if kind == "ply" and data is not None:
        ply = read_ply(data, name)
        del data
        polygons = [ply.positions, ply.corner_vertex, ply.sizes, ply.normals]
        del ply
        return polygon_mesh_taking(polygons, crease_angle_deg, name)
    if kind == "off" and data is not None:
        box = [data]
        del data
        polygons = [*read_off_taking(box, name), None]
        return polygon_mesh_taking(polygons, crease_angle_deg, name)
    count = binary_triangle_count(data) if kind == "stl" and data is not None else None
    if count is not None:
        box = [data]
        del data
        positions, faces = read_binary_stl_taking(box, count, name)
        return _triangles(positions, faces, None, np.zeros((0, 3)), crease_angle_deg, name)
    tree = _check_gltf_json(data, name) if kind == "gltf" and data is not None else None
    if kind == "glb" and data is not None:
        tree = _glb_json(data)
    del data
    parts = [_part_arrays(mesh, transform, name) for mesh, transform in _load_parts(path, name)]
    if not parts:
        raise MeshError(name, "no faces" + _unread_primitives(tree))
    positions, faces, corner_normal, table = _concatenate(parts)
    del parts
    if kind == "stl":  # ASCII STL: every triangle's own corners, welded as binary STL's are
        positions, faces = weld_corners(positions[faces].reshape(-1, 3))
    return _triangles(positions, faces, corner_normal, table, crease_angle_deg, name)


def _triangles(positions, faces, corner_normal, table, crease_angle_deg: float, name: str) -> MeshData:
    if not np.all(np.isfinite(positions)):
        raise MeshError(name, "a vertex has a non-finite coordinate")
    return assemble_mesh(positions, faces, corner_normal, table, crease_angle_deg, name)


# glTF primitive modes trimesh 5.2.5 reads as faces: triangles and strips.
_GLTF_FACE_MODES = {4, 5}
_GLTF_MODE_NAMES = {0: "points", 1: "lines", 2: "line loops", 3: "line strips", 6: "triangle fans"}


def _unread_primitives(tree) -> str:
    """Why a glTF gave no faces, when its primitives say so."""
    try:
        modes = {p.get("mode", 4) for m in tree["meshes"] for p in m["primitives"]}
    except (TypeError, KeyError, AttributeError):
        return ""
    unread = sorted(_GLTF_MODE_NAMES.get(m, f"mode {m}") for m in modes - _GLTF_FACE_MODES
                    if isinstance(m, int))
    return f" (its primitives are {', '.join(unread)}, which are not read)" if unread else ""


def _glb_json(data: bytes):
    """The JSON chunk of a GLB, or None: only for messages."""
    try:
        length = int.from_bytes(data[12:16], "little")
        if data[16:20] != b"JSON":
            return None
        return json.loads(data[20:20 + length])
    except (ValueError, RecursionError, UnicodeDecodeError):
        return None


def _check_gltf_json(data: bytes, name: str):
    """A glTF's JSON read once here, so that its problem is told as such:
    trimesh takes any JSON it cannot parse for a missing 'model.gltf'."""
    try:
        return json.loads(data)
    except RecursionError:
        raise MeshError(name, "not a readable glTF file: its JSON is nested too deep to read") from None
    except (ValueError, UnicodeDecodeError) as exc:
        raise MeshError(name, f"not a readable glTF file: its JSON is not valid ({exc})") from None


def _load_parts(path: Path, name: str):
    """(arrays of one mesh, 4x4 transform) for every triangle mesh in the file."""
    try:
        placed = _placed_meshes(_read_with_trimesh(path))
    except Exception as exc:  # trimesh raises anything from KeyError to struct.error
        raise MeshError(name, _load_failure(path, exc)) from None
    return [(mesh, transform) for mesh, transform in placed
            if mesh.get("faces") is not None and np.size(mesh["faces"]) and "vertices" in mesh]


def _read_with_trimesh(path: Path) -> dict:
    """The loader's keyword arguments: one mesh, or {"geometry": ..., "graph": ...}."""
    from trimesh.exchange import gltf, off, ply, stl
    from trimesh.resolvers import FilePathResolver

    kind = FOREIGN_SUFFIXES[path.suffix.lower()]
    with open(path, "rb") as file:
        if kind in ("glb", "gltf"):  # external buffers are looked up beside the file
            load = gltf.load_glb if kind == "glb" else gltf.load_gltf
            return load(file, resolver=FilePathResolver(str(path)))
        return {"ply": ply.load_ply, "stl": stl.load_stl, "off": off.load_off}[kind](file)


def _placed_meshes(loaded: dict):
    """(mesh arrays, transform) pairs; a scene's meshes placed by its node graph."""
    if "geometry" not in loaded:
        return [(loaded, np.eye(4))]
    geometry = loaded["geometry"]
    if "graph" not in loaded:  # several solids in one STL: no transforms
        return [(mesh, np.eye(4)) for mesh in geometry.values()]
    world = {loaded.get("base_frame", "world"): np.eye(4)}
    placed = []
    # The loader lists every parent's edge before its children's edges.
    for edge in loaded["graph"]:
        parent = world.get(edge.get("frame_from"))
        if parent is None:
            continue  # not reachable from the root: not part of the scene
        transform = parent @ np.asarray(edge.get("matrix", np.eye(4)), np.float64)
        world[edge["frame_to"]] = transform
        if edge.get("geometry") in geometry:
            placed.append((geometry[edge["geometry"]], transform))
    return placed


def _load_failure(path: Path, exc: Exception) -> str:
    kind = path.suffix.lstrip(".").upper()
    if isinstance(exc, RecursionError):
        return f"not a readable {kind} file: its JSON is nested too deep to read"
    if isinstance(exc, MemoryError):
        return "not enough memory to read the file"
    if isinstance(exc, ImportError):
        # trimesh reaches for an optional module (charset_normalizer) when a
        # file is neither valid binary nor valid UTF-8 text: i.e. garbage.
        return f"not a readable {kind} file (neither valid binary nor text)"
    return f"cannot read {kind} file: {type(exc).__name__}: {exc}"


def _part_arrays(mesh: dict, transform: np.ndarray, name: str):
    """float64 positions, int64 faces and file normals (or None) in scene space."""
    positions = np.asarray(mesh["vertices"], np.float64).reshape(-1, 3)
    faces = np.asarray(mesh["faces"], np.int64).reshape(-1, 3)
    if faces.size and (faces.min() < 0 or faces.max() >= positions.shape[0]):
        raise MeshError(name, "a face refers to a vertex that does not exist")
    normals = mesh.get("vertex_normals")  # present only when the file has normals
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
