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


def check_count(count: int, limit: int, what: str, source: str) -> None:
    """Refuse `count` things over `limit`, e.g. "25000000 vertices (at most ...)"."""
    if count > limit:
        raise MeshError(source, f"{count} {what}, more than the {limit} a mesh may have")


def check_file_size(size: int, source: str) -> None:
    if size > MAX_MESH_FILE_BYTES:
        raise MeshError(source, f"file is {size} bytes, more than the {MAX_MESH_FILE_BYTES} "
                                "a mesh file may have")
