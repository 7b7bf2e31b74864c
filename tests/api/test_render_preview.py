"""A Scene shows itself in a notebook as a small PNG (Jupyter's _repr_png_)."""
from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image

from app.api import load_scene, render_image
from app.scene.png import SCENE_CHUNK_KEY


def decode(png: bytes) -> Image.Image:
    image = Image.open(io.BytesIO(png))
    image.load()
    return image


@pytest.mark.parametrize("size, expected", [((800, 600), (320, 240)), ((200, 400), (120, 240)),
                                            ((100, 50), (100, 50))])
def test_repr_png_is_the_scene_rendered_small(size, expected):
    scene = load_scene({"image": {"width": size[0], "height": size[1]}}).with_(background=(0.3, 0.5, 0.7))
    png = scene._repr_png_()
    assert png.startswith(b"\x89PNG\r\n\x1a\n")
    image = decode(png)
    assert image.size == expected
    np.testing.assert_array_equal(np.asarray(image.convert("RGB")), render_image(scene, *expected))


def test_repr_png_carries_the_scene_like_a_screenshot():
    scene = load_scene({})
    assert SCENE_CHUNK_KEY in decode(scene._repr_png_()).info
