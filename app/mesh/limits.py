"""The limits of the mesh readers, checked before the work is done.

The largest meshes this program is meant for are a few million triangles
(docs/benchmarks.md loads 1M in under 3 s, ~100 MB of OBJ). Past these limits
a file is refused with one line naming the limit, before reading or parsing
it could take minutes or all the memory. docs/limits.md lists them for users.
"""
from __future__ import annotations

from .errors import MeshError

# Any mesh file (OBJ or foreign): 1 GiB is ~10M triangles of OBJ text.
MAX_MESH_FILE_BYTES = 1 << 30
# `v` lines, and `vn` lines, each.
MAX_VERTICES = 20_000_000
# `f` lines, and face corners in all (a polygon of n corners is n - 2 triangles).
MAX_FACES = 20_000_000
MAX_CORNERS = 3 * MAX_FACES
# Corners of one polygon. A concave polygon is ear-clipped, which takes time
# growing with the square of its corners (10,000 corners took 7.5 s, 40,000
# over a minute): past this a polygon is refused, naming it. Real meshes'
# polygons have a handful of corners; a 4096-gon is a very fine disc.
MAX_POLYGON_CORNERS = 4096


# Peak memory of loading a mesh, above that of loading a tiny mesh of the
# same format, at most this many times the file's size (measured on a child
# process by tests/mesh/test_mesh_memory.py; docs/limits.md). Every format
# meets the 8x target: the file's bytes are let go once read, binary STL's
# corners are welded from float32, and normals are summed a chunk of faces
# at a time. Each bound is 1.2x-1.3x what that test measures.
PEAK_MEMORY_FACTOR = {"obj": 8.0, "obj-quads": 7.0, "ply-ascii": 5.5, "off": 7.0, "stl": 7.0, "stl-ascii": 8.0,
                      "glb": 8.0, "ply-binary": 8.0}


def check_count(count: int, limit: int, what: str, source: str) -> None:
    """Refuse `count` things over `limit`, e.g. "25000000 vertices (at most ...)"."""
    if count > limit:
        raise MeshError(source, f"{count} {what}, more than the {limit} a mesh may have")


def polygon_too_big(sizes) -> int | None:
    """The index of the first face with more than MAX_POLYGON_CORNERS corners, or None."""
    import numpy as np
    over = np.flatnonzero(sizes > MAX_POLYGON_CORNERS)
    return int(over[0]) if over.size else None


def polygon_problem(corners: int) -> str:
    return (f"face has {corners} corners, more than the {MAX_POLYGON_CORNERS} one polygon may have "
            "(split it into smaller faces)")


def check_polygon_size(sizes, source: str) -> None:
    """MeshError naming the first face (1-based) with too many corners."""
    face = polygon_too_big(sizes)
    if face is not None:
        raise MeshError(source, f"{polygon_problem(int(sizes[face]))} (face {face + 1})")


def check_file_size(size: int, source: str) -> None:
    if size > MAX_MESH_FILE_BYTES:
        raise MeshError(source, f"file is {size} bytes, more than the {MAX_MESH_FILE_BYTES} "
                                "a mesh file may have")
