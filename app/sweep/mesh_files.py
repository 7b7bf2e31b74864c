"""Each distinct mesh of a sweep, checked before anything renders.

Only what the name and one stat show is checked (app.mesh.load.check_source):
a known built-in name, or a file that exists and is a regular, non-empty file
of a mesh type within the size limit. Reading and parsing stay where the
cells render, so a big mesh is read once (by each worker that draws it), not
twice; a file whose contents are bad (no faces, a bad number) is still found
there, naming the cell.
"""
from __future__ import annotations

from collections.abc import Mapping

from app.mesh.errors import MeshError
from app.mesh.load import check_source
from app.scene.errors import SceneError


def check_mesh_files(first_cells: Mapping[str, str]) -> None:
    """SceneError for the first mesh that cannot be one. `first_cells`: each
    distinct mesh source, and how errors name the first cell showing it
    (`--vary mesh.source=x.obj`)."""
    for source, origin in first_cells.items():
        try:
            check_source(source)
        except MeshError as exc:
            raise SceneError(origin, "mesh.source", str(exc)) from None
