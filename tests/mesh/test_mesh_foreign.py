"""PLY, STL, OFF and GLB files (ours and through trimesh), normals kept only when the file has them."""
from __future__ import annotations

import numpy as np
import pytest

from app.mesh import MeshError, load_mesh, read_mesh

# A tetrahedron, outward counter-clockwise faces.
POINTS = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
FACES = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
# Deliberately not what any computation would give, and not unit length.
FILE_NORMALS = np.array([[0, 0, -2.0], [0, 3, 0], [4, 0, 0], [1, 1, 1]])


def ply_text(normals=None):
    header = ["ply", "format ascii 1.0", f"element vertex {len(POINTS)}",
              "property float x", "property float y", "property float z"]
    if normals is not None:
        header += ["property float nx", "property float ny", "property float nz"]
    header += [f"element face {len(FACES)}", "property list uchar int vertex_indices",
               "end_header"]
    rows = [" ".join(f"{c:g}" for c in (list(p) + ([] if normals is None else list(n))))
            for p, n in zip(POINTS, normals if normals is not None else POINTS)]
    rows += ["3 " + " ".join(map(str, f)) for f in FACES]
    return "\n".join(header + rows) + "\n"


def assert_tetrahedron(mesh):
    assert mesh.triangle_count == 4
    corner = mesh.positions[mesh.faces]
    expected = POINTS[FACES]
    np.testing.assert_allclose(corner, expected, atol=1e-7)  # float32 in the files


def test_ply_with_normals_keeps_them(tmp_path):
    path = tmp_path / "tetra.ply"
    path.write_text(ply_text(FILE_NORMALS))
    mesh = read_mesh(str(path))
    assert_tetrahedron(mesh)
    assert mesh.normals_from_file
    unit = FILE_NORMALS / np.linalg.norm(FILE_NORMALS, axis=1, keepdims=True)
    np.testing.assert_allclose(mesh.normals[mesh.faces], unit[FACES], atol=1e-7)


def test_ply_without_normals_gets_computed_ones(tmp_path):
    path = tmp_path / "tetra.ply"
    path.write_text(ply_text())
    mesh = read_mesh(str(path))
    assert_tetrahedron(mesh)
    assert not mesh.normals_from_file
    # The corner at the origin sees three right angles: the anti-diagonal.
    origin = np.flatnonzero(np.all(mesh.positions == 0, axis=1))
    np.testing.assert_allclose(mesh.normals[origin], np.full((origin.size, 3), -3 ** -0.5),
                               atol=1e-7)


def test_ascii_stl_gets_welded_computed_normals(tmp_path):
    lines = ["solid tetra"]
    for face in FACES:
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += ["vertex %g %g %g" % tuple(POINTS[i]) for i in face]
        lines += ["endloop", "endfacet"]
    path = tmp_path / "tetra.stl"
    path.write_text("\n".join(lines + ["endsolid tetra"]) + "\n")
    mesh = read_mesh(str(path), crease_angle_deg=180)
    assert_tetrahedron(mesh)
    assert not mesh.normals_from_file
    # STL repeats every corner; smoothing still joins them (one normal per point).
    for point in POINTS:
        at = np.all(mesh.positions == point, axis=1)
        assert np.allclose(mesh.normals[at], mesh.normals[at][0])
    assert load_mesh(str(path)).closed


def test_off_file(tmp_path):
    path = tmp_path / "tetra.off"
    rows = ["OFF", "4 4 0"] + ["%g %g %g" % tuple(p) for p in POINTS]
    rows += ["3 %d %d %d" % tuple(f) for f in FACES]
    path.write_text("\n".join(rows) + "\n")
    assert_tetrahedron(read_mesh(str(path)))


def test_glb_node_transform_is_applied_with_its_normals(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    part = trimesh.Trimesh(POINTS, FACES, vertex_normals=FILE_NORMALS, process=False)
    # A mirroring node (x -> -x) and a move: winding must swap to stay outward.
    transform = np.diag([-1.0, 1.0, 1.0, 1.0])
    transform[:3, 3] = [10, 0, 0]
    scene = trimesh.Scene()
    scene.add_geometry(part, transform=transform)
    path = tmp_path / "tetra.glb"
    scene.export(str(path))
    mesh = read_mesh(str(path))
    assert mesh.normals_from_file
    moved = POINTS * [-1, 1, 1] + [10, 0, 0]
    corner = mesh.positions[mesh.faces]
    normal = np.cross(corner[:, 1] - corner[:, 0], corner[:, 2] - corner[:, 0])
    assert np.all(np.einsum("ij,ij->i", normal, corner.mean(axis=1) - moved.mean(axis=0)) > 0)
    unit = FILE_NORMALS * [-1, 1, 1]
    unit /= np.linalg.norm(unit, axis=1, keepdims=True)
    for point, expected in zip(moved, unit):
        at = np.all(np.isclose(mesh.positions, point, atol=1e-6), axis=1)
        np.testing.assert_allclose(mesh.normals[at], [expected] * at.sum(), atol=1e-6)


def test_glb_nested_nodes_compose_their_transforms(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    part = trimesh.Trimesh(POINTS, FACES, process=False)
    scene = trimesh.Scene()
    parent = np.eye(4)
    parent[:3, 3] = [0, 5, 0]
    scene.graph.update(frame_from=scene.graph.base_frame, frame_to="parent", matrix=parent)
    child = np.diag([2.0, 2.0, 2.0, 1.0])
    scene.add_geometry(part, node_name="child", parent_node_name="parent", transform=child)
    path = tmp_path / "nested.glb"
    scene.export(str(path))
    mesh = read_mesh(str(path))
    assert not mesh.normals_from_file
    np.testing.assert_allclose(mesh.positions[mesh.faces], (POINTS * 2 + [0, 5, 0])[FACES], atol=1e-6)


def test_stl_with_two_solids_reads_both(tmp_path):
    lines = []
    for solid, offset in (("a", 0.0), ("b", 10.0)):
        lines.append(f"solid {solid}")
        for face in FACES:
            lines += ["facet normal 0 0 0", "outer loop"]
            lines += ["vertex %g %g %g" % tuple(POINTS[i] + [offset, 0, 0]) for i in face]
            lines += ["endloop", "endfacet"]
        lines.append(f"endsolid {solid}")
    path = tmp_path / "two.stl"
    path.write_text("\n".join(lines) + "\n")
    mesh = read_mesh(str(path))
    assert mesh.triangle_count == 8
    assert mesh.positions[:, 0].min() == 0 and mesh.positions[:, 0].max() == 11


@pytest.mark.parametrize("name,content", [
    ("garbage.ply", b"ply\nthis is not a header\n\x00\x01\x02"),
    ("garbage.stl", bytes(range(256)) * 3),
    ("empty.ply", b""),
    ("garbage.glb", b"glTF\x02\x00\x00\x00garbage"),
    ("points.ply", b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                   b"property float y\nproperty float z\nend_header\n0 0 0\n"),
])
def test_bad_foreign_files_raise_mesh_error(tmp_path, name, content):
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(MeshError) as caught:
        load_mesh(str(path))
    assert str(caught.value).startswith(str(path) + ": ")
    assert "\n" not in str(caught.value)


def test_missing_foreign_file_names_the_path(tmp_path):
    with pytest.raises(MeshError, match="nothing.stl: no such file"):
        load_mesh(str(tmp_path / "nothing.stl"))
