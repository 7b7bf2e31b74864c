"""World-space lights under a translated, rolled camera looking in from the
side, against pixels computed here by hand in float64, sharing no code with
app/model: the pixel's ray comes from the camera's own axes, it meets the plane
z = 0, and the lecture's equation is evaluated in world space (lengths and
angles do not change with the camera, so no view matrix is needed at all)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.scene.model import Camera, Light, Material, MeshSpec, Scene

W, H = 64, 48
CAMERA = Camera(eye=(0.9, -1.3, 1.7), target=(0.15, 0.1, 0.0), up=(0.35, 1.0, 0.2), fov_y_deg=50.0)
MATERIAL = Material(ambient=(0.1, 0.05, 0.02), diffuse=(0.6, 0.45, 0.3), specular=(0.5, 0.5, 0.5),
                    shininess=12.0, name=None)
POINT = Light(type="point", position=(-0.6, 0.7, 0.9), attenuation=(0.6, 0.2, 0.3),
              ambient=(0.2, 0.2, 0.2), diffuse=(1.0, 0.9, 0.8), specular=(0.9, 0.9, 0.9))
SPOT = Light(type="spot", position=(0.5, 0.9, 1.2), direction=(-0.3, -0.7, -1.0), cutoff_deg=22.0,
             exponent=4.0, attenuation=(0.7, 0.1, 0.05), ambient=(0.1, 0.1, 0.1))
DIRECTIONAL = Light(type="directional", direction=(0.4, -0.6, -0.7), diffuse=(0.8, 0.8, 0.9),
                    ambient=(0.15, 0.15, 0.15))
PLANE = Scene(mesh=MeshSpec("builtin:plane", normalize=False), shading="phong", two_sided=False,
              camera=CAMERA, material=MATERIAL, lights=(POINT,))
# Pixels spread over the picture; those off the square or near a cone's edge are left out.
PIXELS = [(col, row) for col in range(4, W, 9) for row in range(3, H, 7)]


def unit(v):
    return np.asarray(v, dtype=np.float64) / np.linalg.norm(v)


def hit_on_plane(col: int, row: int) -> np.ndarray | None:
    """World point where the ray through the pixel's centre meets z = 0 (None off the square)."""
    eye = np.array(CAMERA.eye)
    forward = unit(np.subtract(CAMERA.target, CAMERA.eye))
    right = unit(np.cross(forward, CAMERA.up))
    up = np.cross(right, forward)
    half = np.tan(np.radians(CAMERA.fov_y_deg) / 2.0)
    x = (2.0 * (col + 0.5) / W - 1.0) * half * W / H
    y = (1.0 - 2.0 * (row + 0.5) / H) * half
    ray = forward + x * right + y * up
    point = eye + (-eye[2] / ray[2]) * ray
    return point if np.all(np.abs(point[:2]) < 0.97) else None


def lecture_colour(light: Light, point: np.ndarray) -> np.ndarray | None:
    """ka·La + att·spot·(kd·Ld·N·L + ks·Ls·(R·V)^α) at a point of the plane (N = +z),
    in world space; None within a few degrees of a spot's cone edge."""
    n = np.array([0.0, 0.0, 1.0])
    v = unit(np.subtract(CAMERA.eye, point))
    if light.type == "directional":
        to_light, att = -unit(light.direction), 1.0
    else:
        d = np.linalg.norm(np.subtract(light.position, point))
        to_light = unit(np.subtract(light.position, point))
        a, b, c = light.attenuation
        att = 1.0 / (a + b * d + c * d * d)
    spot = 1.0
    if light.type == "spot":
        cos_theta = -to_light @ unit(light.direction)
        if abs(cos_theta - np.cos(np.radians(light.cutoff_deg))) < 0.02:
            return None
        spot = cos_theta ** light.exponent if cos_theta >= np.cos(np.radians(light.cutoff_deg)) else 0.0
    n_dot_l = n @ to_light
    r = 2.0 * n_dot_l * n - to_light
    lobe = max(r @ v, 0.0) ** MATERIAL.shininess if n_dot_l > 0.0 else 0.0
    diffuse = np.multiply(MATERIAL.diffuse, light.diffuse) * max(n_dot_l, 0.0)
    specular = np.multiply(MATERIAL.specular, light.specular) * lobe
    return np.clip(np.multiply(MATERIAL.ambient, light.ambient) + att * spot * (diffuse + specular), 0.0, 1.0)


def expected_pixels(light: Light) -> dict[tuple[int, int], np.ndarray]:
    out = {}
    for col, row in PIXELS:
        point = hit_on_plane(col, row)
        colour = None if point is None else lecture_colour(light, point)
        if colour is not None:
            out[col, row] = colour
    return out


@pytest.mark.parametrize("light", (POINT, SPOT, DIRECTIONAL), ids=("point", "spot", "directional"))
def test_world_light_under_turned_camera_is_hand_computed(pool, light):
    expected = expected_pixels(light)
    assert len(expected) >= 15
    image = pool.render(PLANE.with_(lights=(light,)), W, H)
    worst = max(np.abs(image[row, col] - colour).max() for (col, row), colour in expected.items())
    assert worst <= 0.25 / 255.0, f"{worst * 255:.2f}/255 from the hand-computed pixels"
    assert max(colour.max() for colour in expected.values()) > 0.3  # lit, not just ambient
    if light.type == "spot":  # the cone's edge runs between the pixels: some lie outside it
        ambient = np.multiply(MATERIAL.ambient, light.ambient)
        outside = sum(np.allclose(colour, ambient) for colour in expected.values())
        assert 3 <= outside <= len(expected) - 3


def test_hand_computed_pixels_tell_a_light_left_in_camera_space(pool):
    """The check can fail: the same light taken as a camera light (no view
    matrix at all) lands elsewhere and is many levels off at these pixels."""
    expected = expected_pixels(POINT)
    image = pool.render(PLANE.with_(lights=(replace(POINT, space="camera"),)), W, H)
    worst = max(np.abs(image[row, col] - colour).max() for (col, row), colour in expected.items())
    assert worst > 10.0 / 255.0
