"""OBJ reading: the test meshes and every quirk the scene format promises."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from app.mesh import MeshError, load_mesh, read_mesh
from repo_paths import MESHES, ROOT


def triangle_areas(positions, faces):
    corner = positions[faces]
    return 0.5 * np.linalg.norm(np.cross(corner[:, 1] - corner[:, 0],
                                         corner[:, 2] - corner[:, 0]), axis=1)


def signed_normals(positions, faces):
    corner = positions[faces]
    return np.cross(corner[:, 1] - corner[:, 0], corner[:, 2] - corner[:, 0])


def write_obj(tmp_path, text, name="mesh.obj", encoding="utf-8", bom=b""):
    path = tmp_path / name
    path.write_bytes(bom + text.encode(encoding))
    return str(path)


def obj_file_lines(path, keyword):
    rows = [line.split()[1:] for line in Path(path).read_text().splitlines()
            if line.startswith(keyword + " ")]
    return rows


# --- test meshes -------------------------------------------------------------

def test_blub_keeps_the_files_normals():
    path = MESHES / "blub_lowres.obj"
    mesh = read_mesh(str(path))
    assert mesh.triangle_count == 1886
    assert mesh.normals_from_file
    file_v = np.array(obj_file_lines(path, "v"), float)
    file_vn = np.array(obj_file_lines(path, "vn"), float)
    file_vn /= np.linalg.norm(file_vn, axis=1, keepdims=True)
    corners = [c.split("/") for row in obj_file_lines(path, "f") for c in row]
    v_index = np.array([int(c[0]) - 1 for c in corners])
    vn_index = np.array([int(c[2]) - 1 for c in corners])
    # Corner by corner, the loaded position and normal are the file's.
    np.testing.assert_array_equal(mesh.positions[mesh.faces.reshape(-1)], file_v[v_index])
    np.testing.assert_allclose(mesh.normals[mesh.faces.reshape(-1)], file_vn[vn_index],
                               rtol=0, atol=1e-15)


def test_box_quads_become_twelve_triangles():
    """Box quads become twelve triangles with missing materials ignored."""
    mesh = read_mesh(str(MESHES / "box.obj"))
    assert mesh.triangle_count == 12
    assert triangle_areas(mesh.positions, mesh.faces).sum() == pytest.approx(24.0)
    # The file's per-face normals point out of the cube it describes.
    centroids = mesh.positions[mesh.faces].mean(axis=1)
    face_normal = mesh.normals[mesh.faces].mean(axis=1)
    assert np.all(np.einsum("ij,ij->i", centroids, face_normal) > 0.9)


def test_negative_indices_give_the_same_geometry_as_box():
    negative = read_mesh(str(MESHES / "negative_indices.obj"))
    assert negative.triangle_count == 12
    corner = negative.positions[negative.faces]
    # Same unit cube [-1,1]^3: 12 triangles of area 2, all corners at +-1,
    # every triangle facing outward (normals from the file agree).
    np.testing.assert_array_equal(np.abs(corner), np.ones_like(corner))
    np.testing.assert_allclose(triangle_areas(negative.positions, negative.faces), 2.0)
    centroid = corner.mean(axis=1)
    geometric = signed_normals(negative.positions, negative.faces)
    assert np.all(np.einsum("ij,ij->i", geometric, centroid) > 0)
    assert load_mesh(str(MESHES / "negative_indices.obj")).closed


def test_polygonfaces_pentagon_is_a_fan_of_three_triangles():
    # The file's pentagon is not planar: corners 1-4 are a 1000-wide square
    # at y = 0 and corner 5 is 500 above its back edge. No triangulation
    # covers it exactly, so it is read as every reader does, a fan from
    # corner 1: the square plus the triangle (1, 4, 5).
    path = MESHES / "polygonfaces.obj"
    mesh = read_mesh(str(path))
    assert mesh.triangle_count == 3
    pentagon = np.array(obj_file_lines(path, "v"), float)
    np.testing.assert_array_equal(mesh.positions[mesh.faces],
                                  pentagon[[[0, 1, 2], [0, 2, 3], [0, 3, 4]]])
    assert triangle_areas(mesh.positions, mesh.faces).sum() == pytest.approx(
        1e6 + 0.5 * 1000 * 500 * 2 ** 0.5, rel=1e-14)


def test_planar_pentagon_area_equals_the_polygon_area(tmp_path):
    points = np.array([[0, 0, 0], [4, 0, 0], [5, 3, 0], [2, 5, 0], [-1, 3, 0]], float)
    text = "".join("v %.17g %.17g %.17g\n" % tuple(p) for p in points) + "f 1// 2// 3// 4// 5//\n"
    mesh = read_mesh(write_obj(tmp_path, text))
    assert mesh.triangle_count == 3
    shoelace = 0.5 * abs(np.dot(points[:, 0], np.roll(points[:, 1], -1)) -
                         np.dot(points[:, 1], np.roll(points[:, 0], -1)))
    assert triangle_areas(mesh.positions, mesh.faces).sum() == pytest.approx(shoelace, rel=1e-14)


# --- polygons ----------------------------------------------------------------

# An L-shape written from a convex corner: a fan from corner 1 would cross
# the notch (total area 4 instead of 3, one triangle flipped).
L_SHAPE = [(2, 0), (2, 1), (1, 1), (1, 2), (0, 2), (0, 0)]


def test_concave_polygon_is_covered_exactly(tmp_path):
    text = "".join(f"v {x} {y} 0\n" for x, y in L_SHAPE) + "f 1 2 3 4 5 6\n"
    mesh = read_mesh(write_obj(tmp_path, text))
    assert mesh.triangle_count == 4
    areas = triangle_areas(mesh.positions, mesh.faces)
    assert areas.sum() == pytest.approx(3.0)
    # Every triangle faces +z like the polygon and lies inside the L.
    assert np.all(signed_normals(mesh.positions, mesh.faces)[:, 2] > 0)
    centroid = mesh.positions[mesh.faces].mean(axis=1)
    assert not np.any((centroid[:, 0] > 1) & (centroid[:, 1] > 1))


@pytest.mark.parametrize("start", range(4))
def test_concave_quad_is_split_along_its_inner_diagonal(tmp_path, start):
    # An arrowhead: corner (1, 1) is reflex. Written from each corner in turn.
    dart = np.roll(np.array([[0, 0], [1, 1], [2, 0], [1, 3]]), -start, axis=0)
    text = "".join(f"v {x} {y} 0\n" for x, y in dart) + "f 1 2 3 4\n"
    mesh = read_mesh(write_obj(tmp_path, text))
    areas = triangle_areas(mesh.positions, mesh.faces)
    assert areas.sum() == pytest.approx(2.0)
    assert np.all(signed_normals(mesh.positions, mesh.faces)[:, 2] > 0)


def test_polygon_seen_whole_from_its_first_corner_stays_a_fan(tmp_path):
    # The L written from its reflex corner: that corner sees everything.
    start = L_SHAPE.index((1, 1))
    points = L_SHAPE[start:] + L_SHAPE[:start]
    text = "".join(f"v {x} {y} 0\n" for x, y in points) + "f 1 2 3 4 5 6\n"
    mesh = read_mesh(write_obj(tmp_path, text))
    np.testing.assert_array_equal(mesh.positions[mesh.faces[:, 0]], [[1, 1, 0]] * 4)
    assert triangle_areas(mesh.positions, mesh.faces).sum() == pytest.approx(3.0)


def test_concave_polygon_clipped_in_its_plane(tmp_path):
    # The same L, tilted and moved: ear clipping uses the best-fit plane.
    """Concave polygon out of plane is clipped in its own plane."""
    rotation = np.linalg.qr(np.array([[1.0, 2, 3], [0, 1, 4], [5, 6, 0]]))[0]
    points = np.array([(x, y, 0.0) for x, y in L_SHAPE]) @ rotation.T + 7.0
    text = "".join("v %.17g %.17g %.17g\n" % tuple(p) for p in points) + "f 1 2 3 4 5 6\n"
    mesh = read_mesh(write_obj(tmp_path, text))
    assert triangle_areas(mesh.positions, mesh.faces).sum() == pytest.approx(3.0)
    normal = rotation @ np.array([0.0, 0.0, 1.0])
    assert np.all(signed_normals(mesh.positions, mesh.faces) @ normal > 0)


def test_convex_polygon_is_a_fan_from_its_first_corner(tmp_path):
    text = "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n"
    mesh = read_mesh(write_obj(tmp_path, text))
    first = mesh.positions[mesh.faces[:, 0]]
    np.testing.assert_array_equal(first, np.zeros((3, 3)))


def test_mixed_triangles_quads_and_ngons_keep_file_order(tmp_path):
    text = ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\n"
            "f 1 2 3\nf 1 2 3 4\nf 1 2 3 5 4\nf 2 3 4\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    assert mesh.triangle_count == 1 + 2 + 3 + 1
    areas = triangle_areas(mesh.positions, mesh.faces)
    np.testing.assert_allclose([areas[0], areas[1:3].sum(), areas[3:6].sum(), areas[6]],
                               [0.5, 1.0, 1.25, 0.5])


# --- indices and corner forms -------------------------------------------------

def test_negative_indices_count_back_from_elements_read_so_far(tmp_path):
    text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
            "v 5 5 5\nv 6 5 5\nv 5 6 5\nf -3 -2 -1\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    corner = mesh.positions[mesh.faces]
    np.testing.assert_array_equal(corner[0], [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    np.testing.assert_array_equal(corner[1], [[5, 5, 5], [6, 5, 5], [5, 6, 5]])


def test_negative_normal_indices_are_relative_too(tmp_path):
    text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf -3//-1 -2//-1 -1//-1\n"
            "vn 0 0 -1\nf -3//-1 -1//-1 -2//-1\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    normals = mesh.normals[mesh.faces]
    np.testing.assert_array_equal(normals[0], [[0, 0, 1]] * 3)
    np.testing.assert_array_equal(normals[1], [[0, 0, -1]] * 3)


@pytest.mark.parametrize("corner", ["{v}", "{v}/{v}", "{v}//{v}", "{v}/{v}/{v}", "{v}//"])
def test_every_corner_form_gives_the_same_triangle(tmp_path, corner):
    text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
            "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf " +
            " ".join(corner.format(v=i) for i in (1, 2, 3)) + "\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    np.testing.assert_array_equal(mesh.positions[mesh.faces[0]],
                                  [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    np.testing.assert_allclose(mesh.normals[mesh.faces[0]], [[0, 0, 1]] * 3, atol=1e-15)
    gives_normal = corner.count("/") == 2 and not corner.endswith("/")
    assert mesh.normals_from_file == gives_normal


def test_corner_forms_may_differ_between_faces(tmp_path):
    text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\n"
            "f 1/1/1 2/1/1 3/1/1\nf 2 4 3\nf 2//1 4// 3/1\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    assert mesh.triangle_count == 3
    np.testing.assert_array_equal(mesh.positions[mesh.faces[1]], [[1, 0, 0], [1, 1, 0], [0, 1, 0]])
    np.testing.assert_array_equal(mesh.positions[mesh.faces[2]], [[1, 0, 0], [1, 1, 0], [0, 1, 0]])


def test_objects_and_groups_merge_into_one_mesh(tmp_path):
    text = ("mtllib missing.mtl\no first\ng a\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
            "o second\ng b c\nusemtl blue\ns 1\nv 5 5 5\nv 6 5 5\nv 5 6 5\nf 4 5 6\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    assert mesh.triangle_count == 2
    np.testing.assert_array_equal(mesh.positions[mesh.faces[1]], [[5, 5, 5], [6, 5, 5], [5, 6, 5]])


def test_unused_records_and_vertex_extras_are_ignored(tmp_path):
    text = ("v 0 0 0 1\nv 1 0 0 1 0.5 0.5 0.5\nv 0 1 0\nvp 0.5\nvt 0 0 0\n"
            "l 1 2\np 3\ncstype bezier\nf 1 2 3\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    np.testing.assert_array_equal(mesh.positions[mesh.faces[0]],
                                  [[0, 0, 0], [1, 0, 0], [0, 1, 0]])


# --- text encodings and layout -----------------------------------------------

TRIANGLE = "# a triangle\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"


@pytest.mark.parametrize("encoding,bom", [
    ("utf-8", b""), ("utf-8", b"\xef\xbb\xbf"), ("utf-16-le", b"\xff\xfe"),
    ("utf-16-be", b"\xfe\xff"),
])
def test_encodings_and_byte_order_marks(tmp_path, encoding, bom):
    mesh = read_mesh(write_obj(tmp_path, TRIANGLE.replace("a triangle", "ein Dreieck, çà"),
                               encoding=encoding, bom=bom))
    np.testing.assert_array_equal(mesh.positions[mesh.faces[0]],
                                  [[0, 0, 0], [1, 0, 0], [0, 1, 0]])


def test_utf16_with_bom_written_by_python(tmp_path):
    path = tmp_path / "utf16.obj"
    path.write_text(TRIANGLE, encoding="utf-16")  # BOM + native order
    assert read_mesh(str(path)).triangle_count == 1


def test_crlf_tabs_indentation_comments_and_continuations(tmp_path):
    text = ("# header\r\n  v\t0 0 0 # origin\r\nv 1 \\\r\n 0 0\r\n\tv 0 1 0\r\n"
            "f 1 \\\n2 \\\n3\r\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    np.testing.assert_array_equal(mesh.positions[mesh.faces[0]],
                                  [[0, 0, 0], [1, 0, 0], [0, 1, 0]])


def test_last_line_without_newline(tmp_path):
    mesh = read_mesh(write_obj(tmp_path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3"))
    assert mesh.triangle_count == 1


# --- normals from the file ---------------------------------------------------

def test_zero_and_non_finite_vn_give_zero_and_others_are_unit(tmp_path):
    text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 0 0 5\nvn nan 0 1\nvn 3e-300 4e-300 0\n"
            "vn 3e300 0 4e300\nf 1//1 2//2 3//3\nf 1//4 2//5 3//2\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    normals = mesh.normals[mesh.faces]
    np.testing.assert_array_equal(normals[0], [[0, 0, 0], [0, 0, 1], [0, 0, 0]])
    np.testing.assert_allclose(normals[1], [[0.6, 0.8, 0], [0.6, 0, 0.8], [0, 0, 1]], atol=1e-15)
    assert mesh.normals_from_file


def test_vertices_are_split_per_distinct_normal(tmp_path):
    # One vertex shared by two faces with different file normals.
    text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvn 0 1 0\n"
            "f 1//1 2//1 3//1\nf 1//2 4//2 2//2\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    assert mesh.vertex_count == 6
    np.testing.assert_array_equal(mesh.normals[mesh.faces[0]], [[0, 0, 1]] * 3)
    np.testing.assert_array_equal(mesh.normals[mesh.faces[1]], [[0, 1, 0]] * 3)


def test_normals_missing_on_some_faces_are_computed(tmp_path):
    text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 1 0 0\n"
            "f 1//1 2//1 3//1\nf 2 4 3\n")
    mesh = read_mesh(write_obj(tmp_path, text))
    np.testing.assert_array_equal(mesh.normals[mesh.faces[0]], [[1, 0, 0]] * 3)
    np.testing.assert_allclose(mesh.normals[mesh.faces[1]], [[0, 0, 1]] * 3, atol=1e-15)
    assert not mesh.normals_from_file


# --- refused files ------------------------------------------------------------

@pytest.mark.parametrize("bad", ["nan", "inf", "-inf", "1e400"])
def test_non_finite_vertex_refuses_the_file_naming_the_line(tmp_path, bad):
    text = f"# comment\nv 0 0 0\nv 1 {bad} 0\nv 0 1 0\nf 1 2 3\n"
    with pytest.raises(MeshError) as caught:
        read_mesh(write_obj(tmp_path, text))
    message = str(caught.value)
    assert message == f"{tmp_path / 'mesh.obj'}: line 3: vertex has non-finite coordinate '{bad}'"


@pytest.mark.parametrize("text,expected", [
    ("", "file is empty"),
    ("\n\n  \n", "no faces"),
    ("# only a comment\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4: face vertex index 4 out of range (3 defined)"),
    ("v 0 0 0\nv 1 0 0\nf -3 -2 -1\nv 0 1 0\n", "line 3: face vertex index -3 out of range (2 defined so far)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4: face vertex index 0 out of range"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "line 4: face needs at least 3 corners, has 2"),
    ("v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "line 1: vertex needs 3 numbers, has 2"),
    ("v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n", "line 2: vertex 'zero' is not a number"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3.5\n", "line 4: face '3.5' is not an index"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", "line 4: face normal index 1 out of range (0 defined)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf /1 2 3\n", "line 4: face corner has no vertex index"),
])
def test_bad_files_raise_one_line_mesh_errors(tmp_path, text, expected):
    with pytest.raises(MeshError) as caught:
        read_mesh(write_obj(tmp_path, text))
    message = str(caught.value)
    assert expected in message and "\n" not in message
    assert message.startswith(str(tmp_path / "mesh.obj") + ": ")


@pytest.mark.parametrize("face, expected", [
    # Parsed as int64 these saturate to 2**63 - 1, the number the message once quoted.
    ("f 1 2 18446744073709551616", "face vertex index 18446744073709551616 out of range (3 defined)"),
    ("f 1 -18446744073709551616 3", "face vertex index -18446744073709551616 out of range (3 defined so far)"),
    ("f 1//1 2//1 3//99999999999999999999999", "face normal index 99999999999999999999999 out of range (1 defined)"),
    ("f 1 2 3\nf 3 2 0004", "line 6: face vertex index 0004 out of range (3 defined)"),
])
def test_an_index_out_of_range_is_quoted_as_written(tmp_path, face, expected):
    with pytest.raises(MeshError) as caught:
        read_mesh(write_obj(tmp_path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n" + face + "\n"))
    assert str(caught.value).endswith(expected)


def test_error_line_numbers_count_continued_lines(tmp_path):
    text = "v 0 \\\n0 0\nv 1 0 0\nv 0 \\\n1 nan\nf 1 2 3\n"
    with pytest.raises(MeshError, match=r": line 4: vertex has non-finite coordinate 'nan'"):
        read_mesh(write_obj(tmp_path, text))


def test_binary_garbage_named_obj_is_refused(tmp_path):
    path = tmp_path / "garbage.obj"
    path.write_bytes(bytes(np.random.default_rng(1).integers(0, 256, 4096, dtype=np.uint8)))
    with pytest.raises(MeshError, match="binary data"):
        read_mesh(str(path))


def test_text_garbage_named_obj_is_refused(tmp_path):
    with pytest.raises(MeshError, match="no faces"):
        read_mesh(write_obj(tmp_path, "Lorem ipsum dolor sit amet\n" * 20))


def test_missing_file_and_directory_name_the_path(tmp_path):
    missing = tmp_path / "nowhere.obj"
    with pytest.raises(MeshError, match=f"^{missing}: no such file$"):
        load_mesh(str(missing))
    folder = tmp_path / "folder.obj"
    folder.mkdir()
    with pytest.raises(MeshError, match="folder.obj: is a directory"):
        load_mesh(str(folder))


def test_unknown_file_type_is_refused(tmp_path):
    path = tmp_path / "mesh.xyz"
    path.write_text("1 2 3\n")
    with pytest.raises(MeshError, match="unsupported mesh file type '.xyz'"):
        load_mesh(str(path))


def test_importing_the_mesh_package_does_not_import_trimesh():
    import subprocess
    import sys
    code = ("import sys, app.mesh; app.mesh.load_mesh('builtin:teapot');"
            "print('trimesh' in sys.modules)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            cwd=ROOT, check=True)
    assert result.stdout.strip() == "False"


def test_a_file_whose_every_face_has_no_area_is_refused(tmp_path):
    """It drew an empty picture with exit 0: every corner of each face on one line."""
    path = tmp_path / "lines.obj"
    path.write_text("v 0 0 0\nv 1 1 1\nv 2 2 2\nv 1e-300 1e-300 1e-300\nf 1 2 3\nf 1 2 4\nf 3 3 1\n")
    with pytest.raises(MeshError) as caught:
        read_mesh(str(path))
    assert str(caught.value) == (f"{path}: no face has any area (the corners of each of its 3 triangles "
                                 "lie on one line): nothing to draw")


def test_one_face_with_area_among_degenerate_ones_is_enough(tmp_path):
    path = tmp_path / "mixed.obj"
    # The second face is 1e-200 across: tiny, but not on one line (no underflow to zero).
    path.write_text("v 0 0 0\nv 1 1 1\nv 2 2 2\nv 1e-200 0 0\nv 0 1e-200 0\nf 1 2 3\nf 1 4 5\n")
    assert read_mesh(str(path)).faces.shape[0] == 2
