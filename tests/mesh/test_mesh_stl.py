"""Binary STL read with numpy (app/mesh/stl.py), corners welded into shared
vertices; the triangles, normals and pixels are those of the reading before
it (trimesh's load_stl, each triangle's corners its own vertices)."""
from __future__ import annotations

import numpy as np
import pytest

import app.mesh.foreign as foreign
from app.api import render_image
from app.mesh import MeshError, load_mesh, read_mesh

# A cube's corners with a spike on top: sharp edges, and corners shared by
# faces of very different directions; one coordinate written as -0.0.
POINTS = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [-0.0, 0, 1], [1, 0, 1], [1, 1, 1],
                   [0, 1, 1], [0.5, 0.5, 1.6]], np.float32)
TRIANGLES = np.array([[0, 2, 1], [0, 3, 2], [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7],
                      [2, 7, 6], [3, 0, 4], [3, 4, 7], [4, 5, 8], [5, 6, 8], [6, 7, 8], [7, 4, 8]])


def binary_stl(path, points=POINTS, triangles=TRIANGLES, zero_as=0.0):
    """The 50-byte records written by hand (the format's spec), facet normals zero."""
    records = np.zeros(len(triangles), [("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attr", "<u2")])
    records["corners"] = points[triangles]
    path.write_bytes(b"x" * 80 + len(triangles).to_bytes(4, "little") + records.tobytes())
    return path


def old_reading(monkeypatch):
    """The reading before: trimesh's load_stl, no welding of the corners."""
    monkeypatch.setattr(foreign, "binary_triangle_count", lambda data: None)
    monkeypatch.setattr(foreign, "weld_corners", lambda corners: (corners, np.arange(len(corners)).reshape(-1, 3)))


def test_binary_stl_welds_corners_into_shared_vertices(tmp_path):
    mesh = read_mesh(str(binary_stl(tmp_path / "spike.stl")))
    assert mesh.vertex_count == len(POINTS)  # -0.0 and 0.0 are one point
    np.testing.assert_array_equal(mesh.positions[mesh.faces], POINTS[TRIANGLES].astype(np.float64))
    assert not mesh.normals_from_file


@pytest.mark.parametrize("crease", [180.0, 30.0])
def test_binary_stl_same_triangles_and_normals_as_before(tmp_path, monkeypatch, crease):
    path = binary_stl(tmp_path / "spike.stl")
    new = load_mesh(str(path), crease_angle_deg=crease)
    with monkeypatch.context() as patch:
        old_reading(patch)
        old = load_mesh(str(path), crease_angle_deg=crease)
    assert old.data.vertex_count == 3 * len(TRIANGLES)  # the patch did give the old reading
    np.testing.assert_array_equal(new.positions[new.faces], old.positions[old.faces])
    np.testing.assert_allclose(new.normals[new.faces], old.normals[old.faces], atol=1e-15)
    assert new.closed == old.closed is True


def test_binary_stl_renders_the_same_pixels_as_before(tmp_path, monkeypatch):
    path = binary_stl(tmp_path / "spike.stl")
    scene = {"image": {"width": 96, "height": 72}, "mesh": {"source": str(path)}, "shading": "gouraud"}
    new = render_image(scene)
    with monkeypatch.context() as patch:
        old_reading(patch)
        old = render_image(scene)
    assert new.std() > 5  # the mesh is drawn, not a blank image
    np.testing.assert_array_equal(new, old)


def test_binary_stl_with_nan_corner_is_one_line(tmp_path):
    points = POINTS.copy()
    points[8, 2] = np.nan
    with pytest.raises(MeshError, match=r"spike.stl: a vertex has a non-finite coordinate$"):
        read_mesh(str(binary_stl(tmp_path / "spike.stl", points)))


def test_binary_stl_of_no_triangles_has_no_faces(tmp_path):
    path = tmp_path / "none.stl"
    path.write_bytes(b"x" * 80 + bytes(4))
    with pytest.raises(MeshError, match="none.stl: no faces"):
        read_mesh(str(path))


def test_a_mesh_given_as_arrays_keeps_its_own_copy():
    """assemble_mesh keeps positions as they are when every vertex is kept:
    the caller's array changed afterwards must not change the mesh."""
    from app.mesh.arrays import mesh_arrays, mesh_data
    positions = POINTS.astype(np.float64)
    data = mesh_data(mesh_arrays((positions, TRIANGLES)))
    positions[:] = 7.0
    np.testing.assert_array_equal(data.positions[data.faces], POINTS[TRIANGLES].astype(np.float64))
