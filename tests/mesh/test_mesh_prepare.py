"""prepare(): unused vertices, re-centring, normalising, the closed flag."""
from __future__ import annotations

import numpy as np
import pytest

from app.mesh import MeshData, MeshError, load_mesh, prepare, read_mesh
from app.mesh.builtins import cube, icosphere


def write_obj(tmp_path, positions, faces, name="mesh.obj", extra=""):
    lines = ["v %.17g %.17g %.17g" % tuple(p) for p in positions]
    lines += ["f %d %d %d" % tuple(f + 1) for f in faces]
    path = tmp_path / name
    path.write_text(extra + "\n".join(lines) + "\n")
    return str(path)


# A closed, lopsided tetrahedron off the origin, as a file would give it.
TETRA = np.array([[0.0, 0, 0], [2, 0, 0], [0, 1, 0], [0, 0, 3]]) + [0.25, -0.5, 0.125]
TETRA_FACES = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def test_normalize_centres_the_box_and_scales_to_unit_radius(tmp_path):
    mesh = load_mesh(write_obj(tmp_path, TETRA, TETRA_FACES))
    np.testing.assert_allclose(mesh.bounds_min + mesh.bounds_max, 0, atol=1e-15)
    assert np.max(np.linalg.norm(mesh.positions, axis=1)) == pytest.approx(1.0, abs=1e-15)
    np.testing.assert_array_equal(mesh.to_object, np.eye(4))
    np.testing.assert_array_equal(mesh.bounds_min, mesh.positions.min(axis=0))
    assert mesh.closed


@pytest.mark.parametrize("scale,offset", [(1e-20, 0.0), (1e20, 0.0), (1.0, 1e5),
                                          (1e-6, 1e5), (1e150, -1e152)])
def test_normalize_is_the_same_at_any_scale_and_offset(tmp_path, scale, offset):
    unit = load_mesh(write_obj(tmp_path, TETRA, TETRA_FACES, "unit.obj"))
    moved = load_mesh(write_obj(tmp_path, TETRA * scale + offset, TETRA_FACES, "moved.obj"))
    # Rounding the file's coordinates at that magnitude is the only loss.
    tolerance = 4 * np.finfo(float).eps * (abs(offset) / scale + 4)
    np.testing.assert_allclose(moved.positions, unit.positions, rtol=0, atol=tolerance)
    np.testing.assert_allclose(moved.normals, unit.normals, rtol=0, atol=1e3 * tolerance)
    assert moved.closed


def test_without_normalize_far_meshes_are_re_centred_in_float64(tmp_path):
    far = TETRA + [1e5, -2e5, 3e5]
    mesh = load_mesh(write_obj(tmp_path, far, TETRA_FACES), normalize=False)
    centre = (far.min(axis=0) + far.max(axis=0)) / 2
    np.testing.assert_array_equal(mesh.to_object[:3, 3], centre)
    np.testing.assert_array_equal(mesh.to_object[:3, :3], np.eye(3))
    np.testing.assert_array_equal(mesh.to_object[3], [0, 0, 0, 1])
    # Local coordinates are small and give back the file's exactly.
    np.testing.assert_allclose(mesh.bounds_max, [1.0, 0.5, 1.5])
    np.testing.assert_array_equal(mesh.positions + mesh.to_object[:3, 3], far)
    assert mesh.positions.dtype == np.float64 and mesh.to_object.dtype == np.float64


def test_unused_vertices_are_dropped_before_bounds(tmp_path):
    extra = "v 1000 1000 1000\n"  # unused, would dominate the box and scale
    mesh = load_mesh(write_obj(tmp_path, TETRA, TETRA_FACES + 1, extra=extra), normalize=False)
    assert mesh.data.vertex_count == 4
    assert mesh.positions.shape == (4, 3) and mesh.normals.shape == (4, 3)
    np.testing.assert_allclose(mesh.bounds_max - mesh.bounds_min, [2, 1, 3])
    np.testing.assert_array_equal(mesh.faces, TETRA_FACES)


def test_a_mesh_all_at_one_point_cannot_be_normalised():
    data = MeshData(np.ones((3, 3)), np.zeros((3, 3)), np.array([[0, 1, 2]]), False, "dot.obj")
    with pytest.raises(MeshError, match="^dot.obj: all vertices are at one point"):
        prepare(data, normalize=True)
    assert prepare(data, normalize=False).positions.tolist() == [[0, 0, 0]] * 3


def test_closed_flags_of_the_builtins():
    assert load_mesh("builtin:cube").closed  # 24 vertices, welded to 8
    assert load_mesh("builtin:icosphere:2").closed
    assert not load_mesh("builtin:plane").closed
    assert not load_mesh("builtin:teapot").closed


def test_closed_files_stay_closed_when_split():
    """Closed files stay closed when vertices are split per normal."""
    from repo_paths import MESHES as meshes
    blub = load_mesh(str(meshes / "blub_lowres.obj"))  # one normal per face
    assert blub.data.vertex_count == 3 * 1886 and blub.closed
    assert load_mesh(str(meshes / "box.obj")).closed
    assert not load_mesh(str(meshes / "polygonfaces.obj")).closed


def test_position_ids_survive_unused_vertices(tmp_path):
    # Unused vertex first, and every tetrahedron corner written twice.
    """Position ids from the loader survive dropping unused vertices."""
    points = np.concatenate([[[9.0, 9, 9]], TETRA, TETRA])
    faces = np.concatenate([TETRA_FACES[:2] + 1, TETRA_FACES[2:] + 5])
    data = read_mesh(write_obj(tmp_path, points, faces))
    assert data.position_ids is not None
    prepared = prepare(data, normalize=True)
    ids = prepared.data.position_ids
    assert ids.shape == (prepared.data.vertex_count,)
    same_id = ids[:, None] == ids[None, :]
    same_place = np.all(prepared.data.positions[:, None] == prepared.data.positions[None], axis=2)
    np.testing.assert_array_equal(same_id, same_place)
    assert prepared.closed  # only through welding the doubled corners


def test_a_flipped_face_makes_a_mesh_not_closed():
    sphere = icosphere(1)
    faces = sphere.faces.copy()
    faces[7] = faces[7, ::-1]
    flipped = MeshData(sphere.positions, sphere.normals, faces, True)
    assert prepare(sphere, True).closed
    assert not prepare(flipped, True).closed


def test_a_missing_or_doubled_face_makes_a_mesh_not_closed():
    box = cube()
    assert not prepare(MeshData(box.positions, box.normals, box.faces[1:], True), True).closed
    doubled = np.concatenate([box.faces, box.faces[:2]])
    assert not prepare(MeshData(box.positions, box.normals, doubled, True), True).closed


def test_collapsed_faces_do_not_break_closedness():
    sphere = icosphere(0)
    collapsed = np.concatenate([sphere.faces, [[0, 0, 5], [3, 3, 3]]])
    assert prepare(MeshData(sphere.positions, sphere.normals, collapsed, True), True).closed


def test_prepared_mesh_exposes_its_data(tmp_path):
    data = read_mesh("builtin:cube")
    prepared = prepare(data, normalize=True)
    assert prepared.data is data  # nothing to drop
    assert prepared.normals is data.normals and prepared.faces is data.faces
    np.testing.assert_allclose(prepared.positions * np.sqrt(3), data.positions)
