"""The public scripting API: load a scene, render it to a numpy image."""
from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from app.render.headless import HeadlessRenderer
from app.scene import io as scene_io
from app.scene.model import Scene
from app.scene.png import is_png, read_png_scene


def load_scene(path_or_dict: str | os.PathLike | Mapping, *,
               max_size: int = scene_io.DEFAULT_MAX_SIZE) -> Scene:
    """A validated Scene from a scene .json, one of our PNG screenshots, or a dict."""
    if not isinstance(path_or_dict, Mapping) and is_png(path_or_dict):
        path = Path(path_or_dict)
        return scene_io.scene_from_dict(read_png_scene(path), source=str(path_or_dict),
                                        base_dir=path.absolute().parent, max_size=max_size)
    return scene_io.load_scene(path_or_dict, max_size=max_size)


def render_image(scene: Scene | str | os.PathLike | Mapping, width: int | None = None,
                 height: int | None = None, *, max_error: float = 0.0) -> np.ndarray:
    """Render once without a window: H×W×3 uint8, row 0 at the top. The size
    defaults to the scene's `image`. max_error > 0: the coarsest level of
    detail within that many 8-bit levels of the full mesh's picture outside at
    most 0.1 % of the mesh's pixels (HeadlessRenderer.render); 0: the full mesh."""
    if not isinstance(scene, Scene):
        scene = load_scene(scene)
    width = scene.image.width if width is None else width
    height = scene.image.height if height is None else height
    with HeadlessRenderer(width, height) as renderer:
        return renderer.render(scene, max_error=max_error)
