"""Small functions of app/model that the GPU path and the float64 reference
share (so a pixel comparison cannot see a fault in them), against values
worked out by hand from the spec's formulas."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.mesh.load import load_mesh
from app.model.lighting import cos_cutoff, final_colour, lights_in_eye_space, shade, to_8bit, valid_normals
from app.model.output import written_levels_at
from app.model.raycast import render_reference
from app.model.sphere import render_sphere_truth
from app.scene.model import Camera, Light, Material, MeshSpec, Scene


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


def test_sphere_seen_from_inside_lit_two_sided_only():
    """Eye and a point light at the centre of the unit sphere: the far side is
    seen from inside. Two-sided, its normal is flipped towards the eye, so N = L
    = V = R and every pixel is ka·La + kd·Ld + ks·Ls; one-sided, N·L = −1 and
    only the ambient is left."""
    material = Material(ambient=(0.1, 0.2, 0.0), diffuse=(0.3, 0.2, 0.1), specular=(0.25, 0.25, 0.5),
                        shininess=30.0, name=None)
    light = Light(type="point", space="camera", position=(0.0, 0.0, 0.0), ambient=(0.5, 0.5, 0.5))
    scene = Scene(mesh=MeshSpec("builtin:icosphere:1"), camera=Camera(eye=(0.0, 0.0, 0.0), target=(0.0, 0.0, -1.0)),
                  material=material, lights=(light,))
    colour, hit = render_sphere_truth(scene, 16, 12)
    assert hit.all()
    assert np.allclose(colour, [0.05 + 0.3 + 0.25, 0.1 + 0.2 + 0.25, 0.0 + 0.1 + 0.5])
    colour, _ = render_sphere_truth(scene.with_(two_sided=False), 16, 12)
    assert np.allclose(colour, [0.05, 0.1, 0.0])


def test_the_reference_sees_nothing_beyond_the_far_plane():
    """The unit sphere 3.2 from the eye has its nearest point at depth 2.2: a
    far plane at 2.0 leaves every pixel empty, one at 2.5 keeps only the cap
    nearer than 2.5, whose rim is at radius sqrt(1 - 0.7²) ≈ 0.714."""
    scene = Scene(mesh=MeshSpec("builtin:icosphere:3"), camera=Camera(eye=(0.0, 0.0, 3.2), far=2.0))
    mesh = load_mesh(scene.mesh.source, scene.mesh.normalize, scene.mesh.crease_angle_deg)
    assert (render_reference(scene, mesh, 32, 24).triangle == -1).all()
    cap = render_reference(scene.with_(camera=replace(scene.camera, far=2.5)), mesh, 32, 24)
    seen = cap.position[cap.triangle >= 0]
    assert len(seen) > 10 and seen[:, 2].min() >= -2.5
    assert np.hypot(seen[:, 0], seen[:, 1]).max() < 0.72
