"""Small parts of app/render checked alone, against values worked out by hand:
the screen box's margin, where the light overlay puts a world spot's cone and
its soft rim, the wipe's divider column, and the lab's line numbering."""
from __future__ import annotations

import math

import numpy as np

from app.model.transforms import view_matrix
from app.render.lab import with_lighting
from app.render.overlay import light_shapes
from app.render.screen_box import MARGIN_PX, projected_box
from app.render.wipe import split_column
from app.scene.model import Camera, Light, Scene


def test_projected_box_is_the_corners_pixels_plus_margin():
    """Clip = NDC here (identity, w = 1): x from −0.5 to 0.5 of a 100-pixel
    width is pixels 25 to 75, y from −0.25 to 0.5 of 80 is 30 to 60 (GL's y up)."""
    corners = np.array([[-0.5, -0.25, 0.0], [0.5, 0.5, 0.0]])
    assert MARGIN_PX == 2
    assert projected_box(np.identity(4), corners, (100, 80)) == (25 - 2, 30 - 2, 50 + 4, 30 + 4)


SPOT = Light(type="spot", position=(0.5, 0.0, 1.0), direction=(0.0, 0.0, -1.0), cutoff_deg=30.0, edge_deg=10.0)
# Moved, not turned: eye space is world space shifted by (−2, −1, −3).
SHIFTED = Scene(lights=(SPOT,), camera=Camera(eye=(2.0, 1.0, 3.0), target=(2.0, 1.0, 0.0)))


def shapes_of(scene):
    return {shape: (place, cone) for _, shape, place, cone in light_shapes(scene, view_matrix(scene.camera))}


def test_world_spot_cone_at_its_eye_position_and_direction():
    place, cone = shapes_of(SHIFTED)["cone"]
    assert np.allclose(place[:3, 3], [0.5 - 2.0, 0.0 - 1.0, 1.0 - 3.0])
    axis = -place[:3, 2] / np.linalg.norm(place[:3, 2])  # the template's −z
    assert np.allclose(axis, [0.0, 0.0, -1.0])             # a direction is not shifted
    assert np.allclose(cone, (math.sin(math.radians(30.0)), math.cos(math.radians(30.0))))


def test_the_soft_rim_is_drawn_at_the_inner_angle():
    """γ = δ − edge = 30° − 10° = 20°."""
    _, rim = shapes_of(SHIFTED)["rim"]
    assert np.allclose(rim, (math.sin(math.radians(20.0)), math.cos(math.radians(20.0))))


def test_the_divider_column_is_the_nearest_pixel_boundary():
    assert [split_column(s, 100) for s in (0.678, 0.672, 0.0, 1.0, -0.5, 1.5)] == [68, 67, 0, 100, 0, 100]


def test_program_line_numbers_resume_after_lab_function():
    """GLSL's `#line N S` numbers the next line N: the line after the include
    keeps the number it has in the program's file (3 here)."""
    text = with_lighting('first\n#include "phong"\nthird', "vec3 phong(vec3 P, vec3 n) { return n; }")
    lines = text.split("\n")
    assert lines[-1] == "third" and lines[-2] == "#line 3 0"
    assert lines[0] == "first"
