"""Command-line overrides (--size, --shading, --mesh, --material) applied to a
loaded scene, each validated like the file's own fields."""
from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

from app.messages import quoted
from app.scene.errors import SceneError
from app.scene.io import load_preset
from app.scene.model import SHADING_MODES, ImageSize, Scene
from app.scene.validate import DEFAULT_MAX_SIZE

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
    """A built-in name as it is; a path made absolute against the working folder."""
    return text if text.startswith("builtin:") else str(Path(text).absolute())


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
        try:
            scene = replace(scene, material=load_preset(material))
        except SceneError as exc:  # name the flag the user typed, not "<preset>"
            if exc.source != "<preset>":
                raise
            raise SceneError("--material", exc.path, exc.message) from None
    return scene
