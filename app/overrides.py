"""Command-line overrides (--size, --shading, --mesh, --material) applied to a
loaded scene, each validated like the file's own fields; a mesh they name
(or the scene names) is checked to be there before any work is done."""
from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

from app.mesh.errors import MeshError
from app.mesh.load import check_source
from app.messages import quoted
from app.scene.checks import Where
from app.scene.errors import SceneError
from app.scene.io import load_preset
from app.scene.model import SHADING_MODES, ImageSize, Scene
from app.scene.validate import DEFAULT_MAX_SIZE, read_mesh_source

# ASCII digits, at most 9: int() of thousands of digits fails (and any size
# that long is out of range anyway).
_SIZE = re.compile(r"^\s*([0-9]{1,9})\s*[xX×]\s*([0-9]{1,9})\s*$")


def parse_size(text: str, limit: int) -> ImageSize:
    """'WxH' with whole numbers from 1 to `limit`."""
    match = _SIZE.match(text)
    width, height = (int(g) for g in match.groups()) if match else (0, 0)
    if not (match and 1 <= width <= limit and 1 <= height <= limit):
        raise SceneError("--size", "", f"expected WIDTHxHEIGHT with whole numbers from 1 to {limit}, "
                                       f"got {quoted(text)}")
    return ImageSize(width, height)


def mesh_source(text: str) -> str:
    """--mesh: read as a scene's mesh.source is (relative to the working
    folder), and checked to name a mesh that is there."""
    where = Where("--mesh")
    source = read_mesh_source(text, where, Path.cwd())
    _check_mesh(source, where)
    return source


def check_scene_mesh(scene: Scene, source: str) -> None:
    """The mesh the scene names is there (one stat, or a known built-in), or
    SceneError naming the scene file and mesh.source: a typo in a scene is
    told as the scene's, and before any work."""
    _check_mesh(scene.mesh.source, Where(source, "mesh.source"))


def _check_mesh(source: str, where: Where) -> None:
    try:
        check_source(source)
    except MeshError as exc:  # "/abs/m.obj: no such file", said where it was named
        where.fail(str(exc))


def material_preset(text: str):
    """--material: a preset name or file, as a scene's material string is."""
    if not text:  # "" would be looked up as the preset named ""
        raise SceneError("--material", "", "expected a preset name or a preset .json file, "
                                           "got an empty string")
    try:
        return load_preset(text)
    except SceneError as exc:  # name the flag the user typed, not "<preset>"
        if exc.source != "<preset>":
            raise
        raise SceneError("--material", exc.path, exc.message) from None


def apply_overrides(scene: Scene, *, size: str | None = None, shading: str | None = None,
                    mesh: str | None = None, material: str | None = None,
                    max_size: int = DEFAULT_MAX_SIZE) -> Scene:
    """The scene with each given flag replacing the file's value."""
    if size is not None:
        scene = replace(scene, image=parse_size(size, max_size))
    if shading is not None:
        if shading not in SHADING_MODES:
            raise SceneError("--shading", "", f"expected one of {', '.join(SHADING_MODES)}, got {quoted(shading)}")
        scene = replace(scene, shading=shading)
    if mesh is not None:
        scene = replace(scene, mesh=replace(scene.mesh, source=mesh_source(mesh)))
    if material is not None:
        scene = replace(scene, material=material_preset(material))
    return scene
