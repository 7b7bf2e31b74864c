"""The public scripting API: load a scene, render it to a numpy image, save
the image as a PNG carrying its scene."""
from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from app.render.headless import HeadlessRenderer
from app.scene import io as scene_io
from app.scene.errors import SceneError
from app.scene.model import ImageSize, Scene
from app.scene.png import is_png, read_png_scene, write_png


def _whole(value, name: str) -> int:
    """A size argument: a whole number (the GL's own limit is checked after)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise SceneError("render_image", name, f"expected a whole number of pixels, got {value!r:.60}")
    return int(value)


def load_scene(path_or_dict: str | os.PathLike | Mapping, *,
               max_size: int = scene_io.DEFAULT_MAX_SIZE) -> Scene:
    """A validated Scene from a scene .json, one of our PNG screenshots, or a dict."""
    if not isinstance(path_or_dict, (str, os.PathLike, Mapping)):
        raise SceneError("load_scene", "", "expected a scene file's path or a dict, got "
                                           f"{type(path_or_dict).__name__}")
    if not isinstance(path_or_dict, Mapping) and is_png(path_or_dict):
        path = Path(path_or_dict)
        return scene_io.scene_from_dict(read_png_scene(path), source=str(path_or_dict),
                                        base_dir=path.absolute().parent, max_size=max_size)
    return scene_io.load_scene(path_or_dict, max_size=max_size)


def render_image(scene: Scene | str | os.PathLike | Mapping, width: int | None = None,
                 height: int | None = None, *, mesh=None, max_error: float = 0.0) -> np.ndarray:
    """Render once without a window: H×W×3 uint8, row 0 at the top. The size
    defaults to the scene's `image`. `mesh`: a trimesh.Trimesh or a
    (positions, faces[, normals]) tuple of arrays drawn in place of the
    scene's mesh.source (see HeadlessRenderer). max_error > 0: the coarsest
    level of detail within that many 8-bit levels of the full mesh's picture
    outside at most 0.1 % of the mesh's pixels (HeadlessRenderer.render); 0:
    the full mesh."""
    if not isinstance(scene, Scene):
        scene = load_scene(scene)
    width = scene.image.width if width is None else _whole(width, "width")
    height = scene.image.height if height is None else _whole(height, "height")
    with HeadlessRenderer(width, height) as renderer:
        return renderer.render(scene, mesh=mesh, max_error=max_error)


def save_png(path: str | os.PathLike, image: np.ndarray, scene: Scene) -> None:
    """Write `image` (H×W×3 uint8, as render_image gives) as a PNG carrying
    `scene` at the image's size, so load_scene(path) gives back the scene
    that renders it. Written whole or not at all."""
    if not isinstance(scene, Scene):
        raise SceneError("save_png", "scene", f"expected a Scene, got {type(scene).__name__}")
    image = np.asarray(image)
    if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8 or 0 in image.shape:
        raise SceneError("save_png", "image", f"expected an H×W×3 uint8 array (as render_image gives), "
                                              f"got {image.dtype} of shape {image.shape}")
    write_png(path, image, scene.with_(image=ImageSize(image.shape[1], image.shape[0])))
