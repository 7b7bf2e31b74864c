"""Computed vertex normals: angle weighting, welding, crease angle, degenerate faces."""
from __future__ import annotations

import warnings

import numpy as np
import pytest

from app.mesh import read_mesh
from app.mesh.builtins import cube
from app.mesh.normals import corner_normals, unit_normals


def write_obj(tmp_path, text, name="mesh.obj"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def cube_obj_without_normals(tmp_path, shared_corners=True):
    """The built-in cube written as OBJ quads without normals."""
    mesh = cube()
    if shared_corners:
        points, index = np.unique(mesh.positions, axis=0, return_inverse=True)
        index = index.reshape(-1)
    else:
        points, index = mesh.positions, np.arange(mesh.vertex_count)
    lines = ["v %g %g %g" % tuple(p) for p in points]
    for quad in range(6):
        lines.append("f " + " ".join(str(index[4 * quad + k] + 1) for k in range(4)))
    return write_obj(tmp_path, "\n".join(lines) + "\n")


def normal_at(mesh, corner, face):
    return mesh.normals[mesh.faces[face, corner]]


def test_unit_normals_scale_without_overflow_and_zero_bad_rows():
    rows = np.array([[0, 0, 2], [3e-310, 4e-310, 0], [3e300, 4e300, 0], [0, 0, 0],
                     [np.nan, 1, 0], [np.inf, 0, 0]])
    np.testing.assert_allclose(unit_normals(rows), [[0, 0, 1], [0.6, 0.8, 0], [0.6, 0.8, 0],
                                                   [0, 0, 0], [0, 0, 0], [0, 0, 0]], atol=1e-15)


def test_cube_with_crease_30_keeps_sharp_face_normals(tmp_path):
    mesh = read_mesh(cube_obj_without_normals(tmp_path), crease_angle_deg=30)
    assert not mesh.normals_from_file
    corner = mesh.positions[mesh.faces]
    geometric = np.cross(corner[:, 1] - corner[:, 0], corner[:, 2] - corner[:, 0])
    geometric /= np.linalg.norm(geometric, axis=1, keepdims=True)
    for k in range(3):
        np.testing.assert_allclose(mesh.normals[mesh.faces[:, k]], geometric, atol=1e-15)
    assert mesh.vertex_count == 24  # each corner split in three


def test_cube_with_crease_180_gives_diagonal_normals_at_corners(tmp_path):
    mesh = read_mesh(cube_obj_without_normals(tmp_path), crease_angle_deg=180)
    expected = mesh.positions / np.sqrt(3.0)
    np.testing.assert_allclose(mesh.normals, expected, atol=1e-15)
    assert mesh.vertex_count == 8


def test_duplicate_vertices_are_smoothed_together(tmp_path):
    # Every face has its own copies of its corners, as STL-like exports do.
    split = read_mesh(cube_obj_without_normals(tmp_path, shared_corners=False))
    np.testing.assert_allclose(split.normals, split.positions / np.sqrt(3.0), atol=1e-15)


def test_crease_between_the_two_limits(tmp_path):
    # A roof: two faces meeting at 60 degrees (normals 60 degrees apart).
    h = np.tan(np.radians(30.0))
    text = (f"v -1 0 0\nv 0 {h} 0\nv 1 0 0\nv -1 0 1\nv 0 {h} 1\nv 1 0 1\n"
            "f 1 4 5 2\nf 2 5 6 3\n")
    path = write_obj(tmp_path, text)
    sharp = read_mesh(path, crease_angle_deg=59)
    smooth = read_mesh(path, crease_angle_deg=61)
    ridge_sharp = sharp.normals[np.all(np.isclose(sharp.positions[:, :2], [0, h]), axis=1)]
    assert ridge_sharp.shape[0] == 4 and not np.allclose(ridge_sharp, [0, 1, 0])
    ridge_smooth = smooth.normals[np.all(np.isclose(smooth.positions[:, :2], [0, h]), axis=1)]
    np.testing.assert_allclose(ridge_smooth, [[0, 1, 0]] * ridge_smooth.shape[0], atol=1e-15)


def _oriented(positions, faces, outward):
    """Faces flipped where needed so each one's normal points along ``outward``."""
    corner = positions[faces]
    normal = np.cross(corner[:, 1] - corner[:, 0], corner[:, 2] - corner[:, 0])
    flip = np.einsum("ij,j->i", normal, outward) < 0
    faces = faces.copy()
    faces[flip] = faces[flip][:, ::-1]
    return faces


def test_angle_weighting_ignores_how_a_face_is_split():
    # Three sides of a cube meet at (1, 1, 1), each with a right angle there.
    # The +x side is a whole square cut into 16 thin triangles fanning out
    # from that corner; the +y and +z sides are one tiny triangle each.
    # Counting faces or weighting by area would lean towards +x; angle
    # weighting gives the exact diagonal.
    corner = np.array([[1.0, 1.0, 1.0]])
    rim_x = np.concatenate([np.c_[np.ones(9), np.linspace(1, -1, 9), -np.ones(9)],
                            np.c_[np.ones(8), -np.ones(8), np.linspace(-1, 1, 9)[1:]]])
    small = np.array([[0.99, 1, 1], [1, 1, 0.99], [1, 0.99, 1]])
    positions = np.concatenate([corner, rim_x, small])
    base = 1 + rim_x.shape[0]
    fan = np.c_[np.zeros(rim_x.shape[0] - 1, int), np.arange(1, base - 1), np.arange(2, base)]
    side_y = np.array([[0, base + 0, base + 1]])
    side_z = np.array([[0, base + 0, base + 2]])
    faces = np.concatenate([_oriented(positions, fan, [1, 0, 0]),
                            _oriented(positions, side_y, [0, 1, 0]),
                            _oriented(positions, side_z, [0, 0, 1])])
    result = corner_normals(positions, faces)
    at_corner = result.normals[result.group[faces == 0]]
    np.testing.assert_allclose(at_corner, np.full(at_corner.shape, 3 ** -0.5), atol=1e-15)


def test_zero_area_faces_contribute_nothing_and_make_no_nan(tmp_path):
    text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 5 5 5\n"
            "f 1 2 3\nf 1 2 4\nf 5 5 5\n")
    for crease in (180, 30):
        mesh = read_mesh(write_obj(tmp_path, text), crease_angle_deg=crease)
        assert np.all(np.isfinite(mesh.normals))
        # The real triangle is untouched by the collinear one beside it.
        np.testing.assert_allclose(mesh.normals[mesh.faces[0]], [[0, 0, 1]] * 3, atol=1e-15)
        # The isolated point-face has nothing to borrow from: exactly zero.
        np.testing.assert_array_equal(mesh.normals[mesh.faces[2]], np.zeros((3, 3)))


def test_corner_normals_at_huge_and_tiny_scales_match_unit_scale():
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    unit = corner_normals(positions, faces)
    for scale in (1e-200, 1e-20, 1e20, 1e200):
        scaled = corner_normals(positions * scale, faces)
        np.testing.assert_allclose(scaled.normals[scaled.group], unit.normals[unit.group],
                                   atol=1e-15)


def test_denormal_coordinates_give_face_normal(tmp_path):
    """1e-320 is denormal: rescaling it by 2**1062 in one multiply overflowed
    (RuntimeWarnings, NaN normals: the triangle rendered ambient only)."""
    text = "v -1e-320 -1e-320 0\nv 1e-320 -1e-320 0\nv 0 1e-320 0\nf 1 2 3\n"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        mesh = read_mesh(write_obj(tmp_path, text))
    np.testing.assert_array_equal(mesh.normals, [[0, 0, 1]] * 3)


def test_a_face_tiny_beside_its_mesh_keeps_its_normal():
    """Edges of 1e-170 beside a unit face: their cross product (1e-340) is zero
    in float64 unless the face is scaled on its own."""
    positions = np.array([[2, 0, 0], [3, 0, 0], [2, 1, 0], [0, 0, 0], [0, 1e-170, 0], [0, 0, 1e-170]])
    faces = np.array([[0, 1, 2], [3, 4, 5]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        normals = corner_normals(positions, faces)
    np.testing.assert_array_equal(normals.normals[normals.group], [[[0, 0, 1]] * 3, [[1, 0, 0]] * 3])


def test_inconsistently_oriented_neighbour_is_a_crease(tmp_path):
    # Two coplanar triangles, the second written clockwise: its normal is -z.
    text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 3 4\n"
    mesh = read_mesh(write_obj(tmp_path, text), crease_angle_deg=90)
    np.testing.assert_allclose(mesh.normals[mesh.faces[0]], [[0, 0, 1]] * 3, atol=1e-15)
    np.testing.assert_allclose(mesh.normals[mesh.faces[1]], [[0, 0, -1]] * 3, atol=1e-15)


@pytest.mark.parametrize("crease", [180.0, 45.0])
def test_large_mesh_normals_are_vectorised(crease):
    import time
    from app.mesh.builtins import icosphere
    sphere = icosphere(6)  # 81,920 faces
    start = time.process_time()
    result = corner_normals(sphere.positions, sphere.faces, crease)
    elapsed = time.process_time() - start
    normals = result.normals[result.group]
    radial = sphere.positions[sphere.faces]
    assert np.max(np.linalg.norm(normals - radial, axis=2)) < 1e-3
    assert elapsed < 2.0
