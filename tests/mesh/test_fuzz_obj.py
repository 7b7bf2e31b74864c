"""The OBJ reader, fuzzed through the public load path (`load_mesh` of a file).

Any bytes give a PreparedMesh whose arrays are sound, or a MeshError of one
bounded line. The strategies write near-valid OBJ (the records a real file has,
with the numbers and corners a broken exporter writes) as well as raw bytes.
"""
from __future__ import annotations

import numpy as np
from hypothesis import example, given
from hypothesis import strategies as st

from app.mesh.errors import MeshError
from app.mesh.load import load_mesh
from fuzz_support import outcome

FLOATS = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False, width=64).map(repr),
    st.integers(-10**6, 10**6).map(str),
    st.sampled_from(["nan", "-nan", "inf", "-inf", "1e400", "-1e-400", "1.#IND", "-1.#IND",
                     "1.#QNAN", "1.#INF", "0x1p3", "1e", "e1", "--1", "+.5", ".", "-", "1,5",
                     "1_000", "١", "NaN", "Infinity", "1e+", "0.", "1d3"]),
    st.integers(1, 6000).map(lambda n: "9" * n),   # past int()'s 4300 digits
    st.text(min_size=1, max_size=8).filter(lambda t: not t.isspace()),
)
INDICES = st.one_of(st.integers(-6, 12), st.sampled_from([0, 2**31, -2**31, 2**63 - 1, 2**64]))
CORNER = st.one_of(
    INDICES.map(str),
    st.tuples(INDICES, INDICES).map(lambda t: f"{t[0]}/{t[1]}"),
    st.tuples(INDICES, INDICES).map(lambda t: f"{t[0]}//{t[1]}"),
    st.tuples(INDICES, INDICES, INDICES).map(lambda t: "/".join(map(str, t))),
    st.sampled_from(["/", "//", "1//", "//1", "1///", "1/2/3/4", "1/", "x", "1.5", "-0", "+1"]),
)
KEYWORDS = st.sampled_from(["v", "vn", "vt", "f", "o", "g", "s", "l", "p", "usemtl", "mtllib",
                            "#", "", "v1", "fv", "vnx", "V", "F", "vp", "curv"])


@st.composite
def obj_line(draw) -> str:
    keyword = draw(KEYWORDS)
    if keyword == "f" or draw(st.booleans()) and keyword in ("l", "p"):
        tokens = draw(st.lists(CORNER, max_size=8))
    else:
        tokens = draw(st.lists(FLOATS, max_size=5))
    line = " ".join([keyword, *tokens])
    if draw(st.integers(0, 9)) == 0:
        line += " # " + draw(st.text(max_size=10))
    return draw(st.sampled_from(["", " ", "\t"])) + line


@st.composite
def near_valid_obj(draw) -> bytes:
    """A mostly sound triangle mesh with broken lines mixed in, in some encoding."""
    count = draw(st.integers(3, 8))
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in
             draw(st.lists(st.tuples(*[st.floats(-10, 10)] * 3), min_size=count, max_size=count))]
    lines += [f"f {a} {b} {c}" for a, b, c in
              draw(st.lists(st.tuples(*[st.integers(1, count)] * 3), min_size=1, max_size=6))]
    for _ in range(draw(st.integers(0, 6))):
        lines.insert(draw(st.integers(0, len(lines))), draw(obj_line()))
    newline = draw(st.sampled_from(["\n", "\r\n", "\r", " \\\n"]))
    text = newline.join(lines) + draw(st.sampled_from(["", "\n"]))
    encoding, bom = draw(st.sampled_from([("utf-8", b""), ("utf-8", b"\xef\xbb\xbf"),
                                          ("utf-16-le", b"\xff\xfe"), ("utf-16-be", b"\xfe\xff"),
                                          ("utf-32-le", b"\xff\xfe\x00\x00")]))
    return bom + text.encode(encoding, "surrogatepass")


OBJ_BYTES = list(b" 0123456789./-+eE#\\\nvfnt\r")


@st.composite
def mutated(draw, base) -> bytes:
    """Bytes of `base` with a few flipped, cut, repeated or inserted."""
    data = bytearray(draw(base))
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, len(data)))
        action = draw(st.sampled_from(["flip", "cut", "insert", "repeat"]))
        if action == "flip" and at < len(data):
            data[at] = draw(st.one_of(st.sampled_from(OBJ_BYTES), st.integers(0, 255)))
        elif action == "cut":
            del data[at:at + draw(st.integers(1, 40))]
        elif action == "insert":  # mostly bytes an OBJ is made of, to get past the text checks
            data[at:at] = draw(st.one_of(st.lists(st.sampled_from(OBJ_BYTES), max_size=8).map(bytes),
                                         st.binary(max_size=8)))
        else:
            data[at:at] = data[at:at + draw(st.integers(1, 30))] * draw(st.integers(1, 20))
    return bytes(data)


def load(tmp_path, data: bytes, name: str = "fuzz.obj"):
    path = tmp_path / name
    path.write_bytes(data)
    return outcome(lambda: load_mesh(str(path)), MeshError)


def check_mesh(mesh) -> None:
    """A loaded mesh is sound: finite positions, faces in range, unit or zero normals."""
    positions, faces, normals = mesh.positions, mesh.faces, mesh.normals
    assert positions.dtype == np.float64 and np.all(np.isfinite(positions))
    assert faces.ndim == 2 and faces.shape[1] == 3 and faces.shape[0] >= 1
    assert faces.min() >= 0 and faces.max() < positions.shape[0]
    length = np.linalg.norm(normals, axis=1)
    assert np.all(np.isfinite(normals))
    assert np.all((np.abs(length - 1) < 1e-6) | (length == 0))


def check(tmp_path, data: bytes) -> None:
    result = load(tmp_path, data)
    if not isinstance(result, str):
        check_mesh(result)


@given(st.lists(obj_line(), max_size=30).map(lambda lines: "\n".join(lines).encode("utf-8", "surrogatepass")))
@example(b"v 1.#IND -1.#IND 1.#IND\nv 0 0 0\nv 1 0 0\nf 1 2 3\n")
def test_lines_of_any_record(tmp_path_factory, data):
    check(tmp_path_factory.mktemp("obj"), data)


@given(near_valid_obj())
def test_near_valid_meshes(tmp_path_factory, data):
    check(tmp_path_factory.mktemp("obj"), data)


@given(mutated(near_valid_obj()))
def test_mutated_meshes(tmp_path_factory, data):
    check(tmp_path_factory.mktemp("obj"), data)


@given(st.binary(max_size=2000))
def test_random_bytes(tmp_path_factory, data):
    check(tmp_path_factory.mktemp("obj"), data)


@given(st.lists(st.tuples(*[st.floats(-1e6, 1e6)] * 3), min_size=3, max_size=20, unique=True),
       st.data())
def test_valid_triangles_always_load(tmp_path_factory, points, data):
    """Distinct finite vertices and in-range faces: a mesh with one triangle per face."""
    count = len(points)
    faces = data.draw(st.lists(st.permutations(range(1, count + 1)).map(lambda p: p[:3]),
                               min_size=1, max_size=10))
    text = "".join(f"v {x!r} {y!r} {z!r}\n" for x, y, z in points)
    text += "".join(f"f {a} {b} {c}\n" for a, b, c in faces)
    mesh = load(tmp_path_factory.mktemp("obj"), text.encode())
    if isinstance(mesh, str):  # refused only when no face has area: nothing would be drawn
        assert mesh.endswith("lie on one line): nothing to draw"), mesh
        assert all(_on_one_line(*(points[i - 1] for i in face)) for face in faces), (mesh, faces)
        return
    check_mesh(mesh)
    assert mesh.data.triangle_count == len(faces)


def _on_one_line(a, b, c) -> bool:
    """The corners' exact cross product is next to nothing beside the edges'
    lengths (float64 may round a line's cross product a little off zero)."""
    from fractions import Fraction
    a, b, c = ([Fraction(x) for x in p] for p in (a, b, c))
    u, v = [q - p for p, q in zip(a, b)], [q - p for p, q in zip(a, c)]
    cross = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    return sum(x * x for x in cross) <= Fraction(1, 10 ** 24) * sum(x * x for x in u) * sum(x * x for x in v)
