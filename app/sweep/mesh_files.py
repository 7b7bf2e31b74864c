"""Each distinct mesh file of a sweep, checked before anything renders.

Only what one stat shows is checked: that the file exists and is a regular,
non-empty file within the mesh size limit. Reading and parsing it stay where
the cells render, so a big mesh is read once (by each worker that draws it),
not twice; a file whose contents are bad (no faces, a bad number) is still
found there, naming the cell. Built-in meshes are named, not read: their
names are checked when a cell loads them.
"""
from __future__ import annotations

import os
import stat
from collections.abc import Mapping

from app.mesh.builtins import PREFIX as BUILTIN_PREFIX
from app.mesh.errors import MeshError
from app.mesh.limits import check_file_size
from app.scene.errors import SceneError


def check_mesh_files(first_cells: Mapping[str, str]) -> None:
    """SceneError for the first mesh file that cannot be a mesh. `first_cells`:
    each distinct mesh source, and how errors name the first cell showing it
    (`--vary mesh.source=x.obj`)."""
    for source, origin in first_cells.items():
        if source.startswith(BUILTIN_PREFIX):
            continue
        try:
            check_mesh_file(source)
        except MeshError as exc:
            raise SceneError(origin, "mesh.source", str(exc)) from None


def check_mesh_file(source: str) -> None:
    """MeshError, in the mesh reader's words, for a path that is no file to read a mesh from."""
    try:
        info = os.stat(source)
    except FileNotFoundError:
        raise MeshError(source, "no such file") from None
    except OSError as exc:  # a folder without permission, a name too long
        raise MeshError(source, f"cannot read file: {exc.strerror or exc}") from None
    except ValueError:  # os.stat refuses a NUL byte before asking the system
        raise MeshError(source, "cannot read file: the name holds a NUL character") from None
    if stat.S_ISDIR(info.st_mode):
        raise MeshError(source, "is a directory, not a mesh file")
    if not stat.S_ISREG(info.st_mode):  # a FIFO or device: reading it would never end
        raise MeshError(source, "is not a regular file")
    if info.st_size == 0:
        raise MeshError(source, "file is empty")
    check_file_size(info.st_size, source)
