"""The float64 matrices against formulas written out by hand (gluLookAt,
gluPerspective, M = T·Rz·Ry·Rx·S, the inverse-transpose normal matrix):
the GPU path and the reference both use them, so they are checked alone."""
from __future__ import annotations

import math

import numpy as np
import pytest

from app.model.transforms import look_at, mirrors, model_matrix, normal_matrix, perspective, transform_points
from app.scene.model import Transform


def test_look_at_down_minus_z_is_a_translation():
    view = look_at((1.0, 2.0, 5.0), (1.0, 2.0, 0.0), (0.0, 1.0, 0.0))
    assert np.allclose(view, [[1, 0, 0, -1], [0, 1, 0, -2], [0, 0, 1, -5], [0, 0, 0, 1]])


def test_look_at_from_plus_x():
    """Eye on +x looking at the origin: world -x is eye -z, world -z is eye +x (right)."""
    view = look_at((4.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    assert np.allclose(transform_points(view, np.array([[0.0, 0.0, 0.0]])), [[0, 0, -4]])
    assert np.allclose(view[:3, :3] @ [0, 0, -1], [1, 0, 0])
    assert np.allclose(view[:3, :3] @ [0, 1, 0], [0, 1, 0])


def test_perspective_is_glu_perspective():
    f = 1.0 / math.tan(math.radians(60.0) / 2.0)
    near, far, aspect = 0.5, 50.0, 2.0
    expected = [[f / aspect, 0, 0, 0], [0, f, 0, 0],
                [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1, 0]]
    proj = perspective(60.0, aspect, near, far)
    assert np.allclose(proj, expected)
    # The near and far planes land on NDC z = -1 and +1.
    ndc = transform_points(proj, np.array([[0.0, 0.0, -near], [0.0, 0.0, -far]]))
    assert np.allclose(ndc[:, 2], [-1.0, 1.0])


def test_model_matrix_scales_then_rotates_x_y_z_then_translates():
    t = Transform(translate=(1.0, 2.0, 3.0), rotate_deg=(90.0, 90.0, 0.0), scale=(2.0, 1.0, 1.0))
    # (1,0,0) -> scale (2,0,0) -> Rx(90) (2,0,0) -> Ry(90) (0,0,-2) -> + T
    assert np.allclose(transform_points(model_matrix(t), np.array([[1.0, 0.0, 0.0]])), [[1, 2, 1]])
    # (0,1,0) -> (0,1,0) -> Rx(90) (0,0,1) -> Ry(90) (1,0,0) -> + T
    assert np.allclose(transform_points(model_matrix(t), np.array([[0.0, 1.0, 0.0]])), [[2, 2, 3]])
    rz = Transform(rotate_deg=(0.0, 0.0, 90.0))
    assert np.allclose(transform_points(model_matrix(rz), np.array([[1.0, 0.0, 0.0]])), [[0, 1, 0]])


def test_normal_matrix_under_non_uniform_scale():
    """Normal matrix keeps normals perpendicular under non uniform scale."""
    m = model_matrix(Transform(rotate_deg=(10.0, 20.0, 30.0), scale=(3.0, 0.5, 1.0)))
    nm = normal_matrix(m)
    assert np.allclose(nm / np.abs(nm).max(), np.linalg.inv(m[:3, :3]).T / np.abs(np.linalg.inv(m[:3, :3]).T).max())
    tangent, normal = np.array([1.0, -1.0, 0.0]), np.array([1.0, 1.0, 0.0])  # perpendicular in mesh space
    assert abs((m[:3, :3] @ tangent) @ (nm @ normal)) < 1e-12
    assert abs((m[:3, :3] @ tangent) @ (m[:3, :3] @ normal)) > 0.5  # the plain matrix would not be


def test_mirroring_is_an_odd_number_of_negative_scales():
    assert mirrors(model_matrix(Transform(scale=(-1.0, 1.0, 1.0))))
    assert not mirrors(model_matrix(Transform(scale=(-1.0, -1.0, 1.0))))
    assert mirrors(model_matrix(Transform(scale=(-1e300, 1e300, 1e300))))  # no overflow


def test_marker_radius_is_spectral_norm():
    """app.ui.view.draw.mesh_radius takes the largest |scale| for the spectral
    norm of (view · M)'s 3x3: the view is rigid and M is T·R·S."""
    from types import SimpleNamespace

    from app.model.transforms import model_matrix, view_matrix
    from app.scene.model import Camera, Transform
    from app.ui.view.draw import mesh_radius

    rng = np.random.default_rng(7)
    mesh = SimpleNamespace(bounds_min=(-1.0, -0.5, -2.0), bounds_max=(1.5, 0.5, 0.25))
    half_diagonal = 0.5 * float(np.linalg.norm(np.subtract(mesh.bounds_max, mesh.bounds_min)))
    for _ in range(200):
        transform = Transform(translate=tuple(rng.normal(size=3)), rotate_deg=tuple(rng.uniform(-180, 180, 3)),
                              scale=tuple(rng.choice([-1, 1], 3) * 10 ** rng.uniform(-3, 3, 3)))
        camera = Camera(eye=tuple(rng.normal(size=3) * 5), target=tuple(rng.normal(size=3)))
        model_view = view_matrix(camera) @ model_matrix(transform)
        expected = half_diagonal * float(np.linalg.norm(model_view[:3, :3], 2))
        assert mesh_radius(mesh, transform) == pytest.approx(expected, rel=1e-12)
