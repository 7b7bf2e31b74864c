"""PNG files that carry their scene: the full scene JSON in a text chunk, so a
picture can be loaded back as the scene that made it."""
from __future__ import annotations

import io
import json
import os
from pathlib import Path

import numpy as np

from app.scene.errors import SceneError
from app.scene.io import scene_to_dict
from app.scene.jsonfile import parse_json, write_atomic
from app.scene.model import Scene
from app.scene.png_text import SCENE_CHUNK_KEY, read_png_text


def png_bytes(image: np.ndarray, scene: Scene | None = None) -> bytes:
    """Encode an H×W×3 uint8 image (row 0 at the top) as PNG, the scene embedded."""
    from PIL import Image, PngImagePlugin

    info = PngImagePlugin.PngInfo()
    if scene is not None:
        # iTXt, compressed: scene JSON is UTF-8 (paths may not be Latin-1).
        info.add_itxt(SCENE_CHUNK_KEY, json.dumps(scene_to_dict(scene)), zip=True)
    out = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(image, dtype=np.uint8), "RGB").save(out, "PNG", pnginfo=info)
    return out.getvalue()


def write_png(path: str | os.PathLike, image: np.ndarray, scene: Scene | None = None) -> None:
    """Write atomically: the file is whole or absent, never half written."""
    write_atomic(path, png_bytes(image, scene))


def read_png_scene(path: str | os.PathLike) -> dict:
    """The scene dict embedded in one of our PNGs; SceneError if there is none.

    Only the chunk list is read (app.scene.png_text), never the picture.
    """
    source = str(path)
    text = read_png_text(path, SCENE_CHUNK_KEY, source)
    if text is None:
        raise SceneError(source, "", "this PNG carries no Lighting Explorer scene")
    return parse_json(text, source)


def is_png(path: str | os.PathLike) -> bool:
    return Path(path).suffix.lower() == ".png"
