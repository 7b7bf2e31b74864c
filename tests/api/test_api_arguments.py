"""The scripting API's arguments: a wrong type or size is the reader's own
one-line SceneError naming the argument, never a TypeError or ValueError
from deep inside."""
from __future__ import annotations

import numpy as np
import pytest

from app.api import load_scene, render_image
from app.scene.errors import SceneError

SMALL = {"image": {"width": 8, "height": 6}, "mesh": {"source": "builtin:icosphere:1"}}


@pytest.mark.parametrize("kwargs, named", [
    (dict(width="x"), "width"), (dict(height=2.5), "height"), (dict(width=True), "width"),
    (dict(width=0), "image.width"), (dict(height=10 ** 9), "image.height"),
])
def test_a_bad_size_argument_is_one_line_naming_it(kwargs, named):
    with pytest.raises(SceneError) as caught:
        render_image(SMALL, **kwargs)
    assert named in str(caught.value) and "\n" not in str(caught.value)


@pytest.mark.parametrize("scene", [42, None, [1, 2], b"scene.json"])
def test_a_scene_of_the_wrong_type_is_one_line(scene):
    with pytest.raises(SceneError) as caught:
        load_scene(scene)
    assert "expected a scene file's path or a dict" in str(caught.value)


def test_sizes_as_numpy_integers_render():
    image = render_image(SMALL, np.int64(10), np.int32(4))
    assert image.shape == (4, 10, 3) and image.dtype == np.uint8
