"""Small functions of app/model that the GPU path and the float64 reference
share (so a pixel comparison cannot see a fault in them), against values
worked out by hand from the spec's formulas."""
from __future__ import annotations

import numpy as np
import pytest

from app.model.lighting import cos_cutoff, final_colour, lights_in_eye_space, shade, to_8bit, valid_normals
from app.model.output import written_levels_at
from app.scene.model import Light, Material


@pytest.mark.parametrize("degrees, cosine", [(60.0, 0.5), (90.0, 0.0), (45.0, 0.5 ** 0.5), (180.0, -1.0)])
def test_cos_cutoff_takes_degrees(degrees, cosine):
    assert cos_cutoff(degrees) == pytest.approx(cosine, abs=1e-15)
    assert cos_cutoff(90.0) == 0.0  # exactly: the back half of a 90° cone must not leak


def test_final_colour_clamps_both_ends():
    """clamp(I, 0, 1), no gamma (spec: "The final colour")."""
    assert np.array_equal(final_colour(np.array([-0.25, 0.4, 1.75])), [0.0, 0.4, 1.0])


def test_to_8bit_rounds_to_the_nearest_level():
    """round(255·clamp(I)): 100.7/255 is written as level 101, 100.3/255 as 100."""
    levels = to_8bit(np.array([100.7, 100.3, 300.0, -5.0]) / 255.0)
    assert levels.tolist() == [101, 100, 255, 0]
    assert levels.dtype == np.uint8


def test_written_level_with_dither_is_the_bayer_formula():
    """min(255, floor(255·x + (B[row mod 8][column mod 8] + 0.5)/64)): at pixel
    (0, 0) B = 0, so 100.995/255 goes over the level (100.995 + 1/128 > 101)."""
    value = np.array([100.995, 100.99, 254.999]) / 255.0
    assert written_levels_at(value, 0, 0, dither=True).tolist() == [101, 100, 255]
    # At column 1 of row 0, B = 32: the offset is 32.5/64, so 100.5/255 goes over, 100.49/255 not.
    assert written_levels_at(np.array([100.5, 100.49]) / 255.0, 1, 0, dither=True).tolist() == [101, 100]
    assert written_levels_at(value, 0, 0, dither=False).tolist() == [101, 101, 255]


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_normal_that_is_not_finite_gets_the_ambient_only(bad):
    """A NaN or infinite normal has no direction: the point gets ka·La (spec:
    degenerate inputs), never NaN."""
    normals, ok = valid_normals(np.array([[0.0, bad, 1.0], [0.0, 0.0, 2.0]]))
    assert ok.tolist() == [False, True]
    assert np.array_equal(normals, [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    material = Material(ambient=(0.2, 0.4, 0.6), diffuse=(1.0, 1.0, 1.0), specular=(1.0, 1.0, 1.0),
                        shininess=10.0)
    light = Light(type="point", space="camera", position=(0.0, 0.0, 1.0), ambient=(0.5, 0.5, 0.5))
    colour = shade(np.array([[0.0, 0.0, -1.0]]), np.array([[0.0, bad, 1.0]]), material,
                   lights_in_eye_space([light], np.identity(4)))
    assert np.array_equal(colour, [[0.1, 0.2, 0.3]])
