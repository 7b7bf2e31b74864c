"""PLY and OFF polygons are read as faithfully as OBJ's: the same polygons
give the same triangles, whatever the encoding (issue 20: a one-quad PLY
gave a traceback, a six-quad cube rendered wrong, a vertex line split in
two gave a traceback)."""
from __future__ import annotations

import json

import numpy as np
import pytest

from app.cli import main
from app.mesh import MeshError, read_mesh

# An L-shaped (concave) hexagon, a square and a triangle: corner 0 of the
# hexagon, (1, 2), does not see the whole L, so a fan from corner 0 would
# cover area outside it.
POINTS = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0],
                   [3, 0, 0], [4, 0, 0], [4, 1, 0], [3, 1, 0], [5, 0, 0], [6, 0, 0], [5, 1, 0]], float)
POLYGONS = [[4, 5, 0, 1, 2, 3], [6, 7, 8, 9], [10, 11, 12]]
# Areas by hand: the L is 2x2 less a 1x1 corner, the square 1, the triangle 1/2.
AREAS = [3.0, 1.0, 0.5]


def obj_text(points=POINTS, polygons=POLYGONS) -> str:
    rows = [f"v {x:g} {y:g} {z:g}" for x, y, z in points]
    rows += ["f " + " ".join(str(i + 1) for i in p) for p in polygons]
    return "\n".join(rows) + "\n"


def ply_header(kind, points, polygons, count="uchar", index="int", extra_face=""):
    return "\n".join(["ply", f"format {kind} 1.0", "comment made by hand", f"element vertex {len(points)}",
                      "property float x", "property float y", "property float z",
                      f"element face {len(polygons)}", f"property list {count} {index} vertex_indices",
                      *([extra_face] if extra_face else []), "end_header"]) + "\n"


def ply_ascii(points=POINTS, polygons=POLYGONS, split=False) -> bytes:
    rows = [f"{x:g} {y:g}\n{z:g}" if split else f"{x:g} {y:g} {z:g}" for x, y, z in points]
    rows += [" ".join(map(str, [len(p), *p])) for p in polygons]
    return (ply_header("ascii", points, polygons) + "\n".join(rows) + "\n").encode()


def ply_binary(order, points=POINTS, polygons=POLYGONS, count="u1", index="i4", face_flag=False) -> bytes:
    kind = {"<": "binary_little_endian", ">": "binary_big_endian"}[order]
    names = {"u1": "uchar", "i4": "int", "u4": "uint", "i2": "short", "u2": "ushort", "i1": "char"}
    extra = "property uchar flag" if face_flag else ""
    out = ply_header(kind, points, polygons, names[count], names[index], extra).encode()
    out += np.asarray(points, order + "f4").tobytes()
    for p in polygons:
        out += np.array([len(p)], order + count).tobytes() + np.array(p, order + index).tobytes()
        if face_flag:
            out += b"\x07"
    return out


def off_text(points=POINTS, polygons=POLYGONS, keyword="OFF") -> bytes:
    rows = [keyword, "# a comment", f"{len(points)} {len(polygons)} 0"]
    rows += [f"{x:g} {y:g} {z:g} 0.5 0.5 0.5" for x, y, z in points]  # a colour after each vertex
    rows += ["" if i == 1 else None for i in range(0)]
    rows += [" ".join(map(str, [len(p), *p])) + " 255 0 0" for p in polygons]
    return ("\n".join(rows) + "\n").encode()


def triangles(tmp_path, name, data):
    path = tmp_path / name
    path.write_bytes(data)
    mesh = read_mesh(str(path))
    return mesh.positions[mesh.faces]


def _areas(corners):
    return 0.5 * np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1)


@pytest.mark.parametrize("name, data", [
    ("ascii.ply", ply_ascii()),
    ("split.ply", ply_ascii(split=True)),
    ("little.ply", ply_binary("<")),
    ("big.ply", ply_binary(">")),
    ("ushort.ply", ply_binary("<", count="u2", index="u4")),
    ("flagged.ply", ply_binary(">", face_flag=True)),
    ("shape.off", off_text()),
    ("colours.off", off_text(keyword="COFF")),
])
def test_polygons_come_out_as_the_obj_reader_gives_them(tmp_path, name, data):
    expected = triangles(tmp_path, "same.obj", obj_text().encode())
    got = triangles(tmp_path, name, data)
    np.testing.assert_array_equal(got, expected)
    # Independent of either reader: the triangles cover each polygon's area exactly
    # (a fan of the L from its corner 0 would cover 4, not 3) and face +z.
    per_polygon = np.add.reduceat(_areas(got), [0, 4, 6])
    np.testing.assert_allclose(per_polygon, AREAS, rtol=1e-12)
    normals = np.cross(got[:, 1] - got[:, 0], got[:, 2] - got[:, 0])
    assert np.all(normals[:, 2] > 0)


def test_one_quad_ply_is_two_triangles(tmp_path):
    quad = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    got = triangles(tmp_path, "quad.ply", ply_ascii(quad, [[0, 1, 2, 3]]))
    assert got.shape == (2, 3, 3) and _areas(got).sum() == pytest.approx(1.0)


CUBE = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]
CUBE_FACES = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3]]


@pytest.mark.parametrize("name, data", [("cube.ply", ply_ascii(CUBE, CUBE_FACES)),
                                        ("cube_bin.ply", ply_binary("<", CUBE, CUBE_FACES)),
                                        ("cube.off", off_text(CUBE, CUBE_FACES))])
def test_a_six_quad_cube_renders_as_the_obj_cube(tmp_path, monkeypatch, capsys, name, data):
    monkeypatch.chdir(tmp_path)
    (tmp_path / name).write_bytes(data)
    (tmp_path / "cube.obj").write_text(obj_text(CUBE, CUBE_FACES))
    scene = {"format": 1, "image": {"width": 64, "height": 48},
             "transform": {"rotate_deg": [30, 40, 0]}, "mesh": {"source": "cube.obj"}}
    (tmp_path / "s.json").write_text(json.dumps(scene))
    assert main(["render", "s.json", "--out", "obj.png"]) == 0
    assert main(["render", "s.json", "--mesh", name, "--out", "other.png"]) == 0, capsys.readouterr().err
    from PIL import Image
    obj = np.asarray(Image.open(tmp_path / "obj.png"))
    other = np.asarray(Image.open(tmp_path / "other.png"))
    np.testing.assert_array_equal(other, obj)
    # The cube is closed: 12 triangles, every one facing out of its centre.
    got = triangles(tmp_path, name, data)
    outward = np.einsum("ij,ij->i", np.cross(got[:, 1] - got[:, 0], got[:, 2] - got[:, 0]),
                        got.mean(axis=1) - 0.5)
    assert got.shape[0] == 12 and np.all(outward > 0)


@pytest.mark.parametrize("name, data, problem", [
    ("cut.ply", ply_ascii()[:-20], "ends before its 3 'face' elements do"),
    ("cut_bin.ply", ply_binary("<")[:-5], "ends before its 3 'face' elements do"),
    ("header.ply", b"ply\nformat ascii 1.0\nelement vertex 1\nnonsense here\nend_header\n", "not a PLY header line"),
    ("format.ply", b"ply\nelement vertex 0\nend_header\n", "no 'format"),
    ("type.ply", b"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n0\n", "unknown type"),
    ("index.ply", ply_ascii(polygons=[[0, 1, 99]]), "refers to vertex 99, which does not exist"),
    ("negative.ply", ply_ascii(polygons=[[0, 1, -1]]), "refers to vertex -1"),
    ("two.ply", ply_ascii(polygons=[[0, 1]]), "face 1 has 2 corners (at least 3)"),
    ("words.ply", ply_ascii().replace(b"\n2 0 0\n", b"\nnan? 0 0\n"), "not a number"),
    ("huge_list.ply", ply_ascii(polygons=[[0, 1, 2]]).replace(b"\n3 0 1 2", b"\n2000000000 0 1 2"),
     "ends before its 1 'face' elements do"),
    ("huge_count.ply", ply_ascii().replace(b"element vertex 13", b"element vertex 99999999999"),
     "more than the 20000000 a mesh may have"),
    ("nan.ply", ply_ascii().replace(b"\n2 0 0\n", b"\nnan 0 0\n"), "vertex 2 has a non-finite coordinate"),
    ("cut.off", off_text()[:-40], "ends before its 13 vertices and 3 faces do"),
    ("short.off", off_text().replace(b"4 6 7 8 9 255 0 0", b"4 6 7"), "face 1 names 4 corners but its line has 2"),
    ("binary.off", b"OFF BINARY\n\x00\x00", "binary OFF files are not supported"),
    ("text.off", b"OFF\nthree two one\n", "not a number"),
    ("deep.gltf", b'{"a":' + b"[" * 100000 + b"]" * 100000 + b"}", "nested too deep"),
    ("bad.gltf", b'{"asset": ', "its JSON is not valid"),
])
def test_an_unreadable_file_is_one_line_naming_it(tmp_path, name, data, problem):
    path = tmp_path / name
    path.write_bytes(data)
    with pytest.raises(MeshError) as caught:
        read_mesh(str(path))
    message = str(caught.value)
    assert message.startswith(f"{path}: ") and "\n" not in message and problem in message, message


def test_a_polygon_over_the_corner_limit_is_refused_naming_it(tmp_path):
    from app.mesh.limits import MAX_POLYGON_CORNERS
    n = MAX_POLYGON_CORNERS + 1
    angle = np.linspace(0, 2 * np.pi, n, endpoint=False)
    ring = np.stack([np.cos(angle), np.sin(angle), np.zeros(n)], axis=1)
    polygons = [[0, 1, 2], list(range(n))]
    for name, data in [("big.obj", obj_text(ring, polygons).encode()), ("big.ply", ply_ascii(ring, polygons)),
                       ("big.off", off_text(ring, polygons))]:
        path = tmp_path / name
        path.write_bytes(data)
        with pytest.raises(MeshError) as caught:
            read_mesh(str(path))
        where = "line 4099: " if name.endswith(".obj") else ""
        assert str(caught.value).endswith(
            f"{where}face has {n} corners, more than the {MAX_POLYGON_CORNERS} one polygon may have "
            f"(split it into smaller faces)" + ("" if where else " (face 2)")), str(caught.value)
    # At the limit it is read.
    ok = tmp_path / "ok.ply"
    ok.write_bytes(ply_ascii(ring[:-1], [list(range(n - 1))]))
    assert read_mesh(str(ok)).faces.shape[0] == n - 3


def _glb(mode: int, indices) -> bytes:
    import struct
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], "<f4")
    index = np.array(indices, "<u2")
    binary = points.tobytes() + index.tobytes()
    binary += b"\0" * ((4 - len(binary) % 4) % 4)
    tree = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": mode}]}],
            "buffers": [{"byteLength": len(binary)}],
            "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": points.nbytes},
                            {"buffer": 0, "byteOffset": points.nbytes, "byteLength": index.nbytes}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                           "min": [0, 0, 0], "max": [1, 1, 0]},
                          {"bufferView": 1, "componentType": 5123, "count": len(indices), "type": "SCALAR"}]}
    text = json.dumps(tree).encode()
    text += b" " * ((4 - len(text) % 4) % 4)
    return (b"glTF" + struct.pack("<II", 2, 28 + len(text) + len(binary)) + struct.pack("<I", len(text))
            + b"JSON" + text + struct.pack("<I", len(binary)) + b"BIN\0" + binary)


def test_gltf_triangles_and_strips_read_and_fans_say_why_not(tmp_path):
    for mode, indices in [(4, [0, 1, 2, 0, 2, 3]), (5, [0, 1, 3, 2])]:
        got = triangles(tmp_path, f"mode{mode}.glb", _glb(mode, indices))
        assert got.shape == (2, 3, 3) and _areas(got).sum() == pytest.approx(1.0)
    path = tmp_path / "fan.glb"
    path.write_bytes(_glb(6, [0, 1, 2, 3]))
    with pytest.raises(MeshError) as caught:
        read_mesh(str(path))
    assert str(caught.value) == f"{path}: no faces (its primitives are triangle fans, which are not read)"
