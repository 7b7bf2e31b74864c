"""Built-in meshes: shapes, counts, analytic normals, orientation."""
from __future__ import annotations

import numpy as np
import pytest

from app.mesh import MeshError, load_mesh, read_mesh
from app.mesh.teapot import control_points


def geometric_normals(positions, faces):
    corner = positions[faces]
    normal = np.cross(corner[:, 1] - corner[:, 0], corner[:, 2] - corner[:, 0])
    return normal, corner.mean(axis=1)


def test_plane_is_the_unit_square_facing_plus_z():
    mesh = read_mesh("builtin:plane")
    np.testing.assert_array_equal(mesh.positions.min(axis=0), [-1, -1, 0])
    np.testing.assert_array_equal(mesh.positions.max(axis=0), [1, 1, 0])
    np.testing.assert_array_equal(mesh.normals, np.tile([0.0, 0.0, 1.0], (mesh.vertex_count, 1)))
    normal, _ = geometric_normals(mesh.positions, mesh.faces)
    assert np.all(normal[:, 2] > 0) and np.allclose(normal[:, :2], 0)
    assert 0.5 * normal[:, 2].sum() == pytest.approx(4.0)
    assert mesh.normals_from_file


def test_cube_has_twelve_outward_triangles_and_face_normals():
    mesh = read_mesh("builtin:cube")
    assert mesh.triangle_count == 12
    np.testing.assert_array_equal(np.abs(mesh.positions), np.ones((mesh.vertex_count, 3)))
    normal, centroid = geometric_normals(mesh.positions, mesh.faces)
    unit = normal / np.linalg.norm(normal, axis=1, keepdims=True)
    for k in range(3):
        np.testing.assert_array_equal(mesh.normals[mesh.faces[:, k]], unit)
    assert np.all(np.einsum("ij,ij->i", unit, centroid) > 0)


def test_torus_radii_and_analytic_normals():
    mesh = read_mesh("builtin:torus")
    ring = mesh.positions.copy()
    ring[:, 2] = 0
    ring /= np.linalg.norm(ring, axis=1, keepdims=True)
    tube_centre = 1.0 * ring
    offset = mesh.positions - tube_centre
    np.testing.assert_allclose(np.linalg.norm(offset, axis=1), 0.4, rtol=1e-14)
    np.testing.assert_allclose(mesh.normals, offset / 0.4, atol=1e-14)
    normal, centroid = geometric_normals(mesh.positions, mesh.faces)
    vertex_normal_at_face = mesh.normals[mesh.faces].sum(axis=1)
    assert np.all(np.einsum("ij,ij->i", normal, vertex_normal_at_face) > 0)
    assert load_mesh("builtin:torus").closed


@pytest.mark.parametrize("level", range(9))
def test_icosphere_counts_radius_and_radial_normals(level):
    mesh = read_mesh(f"builtin:icosphere:{level}")
    assert mesh.triangle_count == 20 * 4 ** level
    assert mesh.vertex_count == 10 * 4 ** level + 2
    np.testing.assert_allclose(np.linalg.norm(mesh.positions, axis=1), 1.0, rtol=0, atol=4e-16)
    np.testing.assert_array_equal(mesh.normals, mesh.positions)
    if level <= 5:
        normal, centroid = geometric_normals(mesh.positions, mesh.faces)
        assert np.all(np.einsum("ij,ij->i", normal, centroid) > 0)
        assert load_mesh(f"builtin:icosphere:{level}").closed


@pytest.mark.parametrize("name", ["builtin:icosphere:9", "builtin:icosphere:-1",
                                  "builtin:icosphere:", "builtin:icosphere:2.0",
                                  "builtin:sphere", "builtin:", "builtin:Teapot",
                                  "builtin:icosphere:٣"])
def test_unknown_builtins_are_refused(name):
    with pytest.raises(MeshError) as caught:
        load_mesh(name)
    assert str(caught.value).startswith(name + ": ")


# --- teapot ----------------------------------------------------------------

@pytest.fixture(scope="module")
def teapot():
    return read_mesh("builtin:teapot")


def test_teapot_is_the_newell_patches_turned_y_up(teapot):
    # Control points: x [-3, 3.525], y [-2, 2], z [0, 3.15]; ours are (x, z, -y).
    control = control_points().reshape(-1, 3)
    assert control.shape == (512, 3)
    turned = np.c_[control[:, 0], control[:, 2], -control[:, 1]]
    assert np.all(teapot.positions >= turned.min(axis=0) - 1e-12)
    assert np.all(teapot.positions <= turned.max(axis=0) + 1e-12)
    # Interpolated corners: the bottom at 0, the knob's top at 3.15, the
    # widest body ring at radius 2 towards -z (file +y).
    assert teapot.positions[:, 1].min() == 0.0
    assert teapot.positions[:, 1].max() == pytest.approx(3.15, abs=1e-12)
    assert teapot.positions[:, 2].min() == pytest.approx(-2.0, abs=1e-12)
    spout_tip = teapot.positions[np.argmax(teapot.positions[:, 0])]
    assert spout_tip[0] > 3.4 and spout_tip[1] > 2.3  # spout up along +x
    assert teapot.positions[:, 0].min() == pytest.approx(-3.0, abs=1e-3)  # handle at -x
    assert teapot.normals_from_file


def test_teapot_normals_are_unit_and_never_zero_or_nan(teapot):
    assert np.all(np.isfinite(teapot.normals))
    np.testing.assert_allclose(np.linalg.norm(teapot.normals, axis=1), 1.0, rtol=1e-14)


def test_teapot_body_normals_point_away_from_the_axis(teapot):
    p, n = teapot.positions, teapot.normals
    radius = np.hypot(p[:, 0], p[:, 2])
    # The body proper: between the bottom's rim and the rim, clear of the
    # spout (x > 1.4) and handle (x < -1.4) roots.
    body = (p[:, 1] > 0.3) & (p[:, 1] < 2.3) & (np.abs(p[:, 0]) < 1.4) & (radius > 1.0)
    assert body.sum() > 500
    radial = np.c_[p[:, 0], np.zeros(len(p)), p[:, 2]][body] / radius[body, None]
    assert np.all(np.einsum("ij,ij->i", n[body], radial) > 0.3)


def test_teapot_lid_top_and_bottom_centre_have_axis_normals(teapot):
    p, n = teapot.positions, teapot.normals
    on_axis = np.hypot(p[:, 0], p[:, 2]) < 1e-12
    top = on_axis & (p[:, 1] > 3.0)
    bottom = on_axis & (p[:, 1] < 0.1)
    assert top.sum() > 0 and bottom.sum() > 0
    np.testing.assert_allclose(n[top], np.tile([0.0, 1.0, 0.0], (top.sum(), 1)), atol=1e-5)
    np.testing.assert_allclose(n[bottom], np.tile([0.0, -1.0, 0.0], (bottom.sum(), 1)), atol=1e-5)


def test_teapot_faces_agree_with_their_outward_normals(teapot):
    normal, _ = geometric_normals(teapot.positions, teapot.faces)
    area = np.linalg.norm(normal, axis=1)
    assert np.all(area > 0)  # the collapsed-edge slivers are left out
    # Winding and vertex normals tell the same outside everywhere.
    vertex_normal = teapot.normals[teapot.faces].mean(axis=1)
    assert np.all(np.einsum("ij,ij->i", normal, vertex_normal) > 0)


def test_teapot_patches_are_consistently_oriented(teapot):
    # Welded across patch seams, every edge two faces share runs in opposite
    # directions in them: no patch is turned the other way.
    welded = np.unique(np.round(teapot.positions, 9), axis=0, return_inverse=True)[1].ravel()
    faces = welded[teapot.faces]
    start, end = faces.reshape(-1), np.roll(faces, -1, axis=1).reshape(-1)
    directed = start * faces.max() + end
    reverse = end * faces.max() + start
    assert np.unique(directed).size == directed.size  # no edge twice the same way
    shared = np.isin(directed, reverse)
    assert shared.mean() > 0.98  # all but the rim, lid edge, spout and handle ends


def test_teapot_tube_normals_point_out(teapot):
    # Beyond the body's radius of 2 there are only the spout (+x) and the
    # handle (-x), tubes symmetric about z = 0: on either side of that plane
    # the outward normal leans the same way as the point. (Not at the spout's
    # tip, whose lip curls into the opening; the orientation test covers it.)
    """Teapot spout and handle normals point out of their tubes."""
    p, n = teapot.positions, teapot.normals
    handle_or_spout = (p[:, 0] < -2.05) | ((p[:, 0] > 2.05) & (p[:, 1] < 2.3))
    tube = handle_or_spout & (np.abs(p[:, 2]) > 0.05)
    assert tube.sum() > 200
    assert np.all(n[tube, 2] * p[tube, 2] > 0)


def test_teapot_is_open_and_shares_vertices_within_patches(teapot):
    prepared = load_mesh("builtin:teapot")
    assert not prepared.closed
    assert teapot.vertex_count == 32 * 17 * 17
    assert teapot.triangle_count >= 32 * 2 * 16 * 16 - 8 * 16
