"""The PLY and OFF readers, fuzzed through the public load path (`load_mesh`
of a file): any bytes give a PreparedMesh whose arrays are sound, or a
MeshError of one bounded line. Near-valid files (ASCII and binary PLY,
OFF) with their numbers, counts and bytes mutated, and raw bytes."""
from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from app.mesh.errors import MeshError
from app.mesh.load import load_mesh
from fuzz_support import outcome
from test_mesh_polygon_formats import CUBE, CUBE_FACES, off_text, ply_ascii, ply_binary

SEEDS = [ply_ascii(), ply_ascii(split=True), ply_binary("<"), ply_binary(">", face_flag=True),
         ply_binary("<", count="u2", index="u4"), ply_ascii(CUBE, CUBE_FACES), off_text(),
         off_text(CUBE, CUBE_FACES, keyword="COFF")]
NUMBERS = st.sampled_from([b"0", b"-1", b"3", b"4", b"255", b"65536", b"2147483648", b"1e400", b"nan",
                           b"-inf", b"1.5", b"x", b"", b"99999999999999999999", b"\n", b"#"])


def _check(tmp_path, data: bytes, suffix: str) -> None:
    path = tmp_path / f"fuzz{suffix}"
    path.write_bytes(data)
    result = outcome(lambda: load_mesh(str(path)), MeshError)
    if isinstance(result, str):
        return
    assert np.all(np.isfinite(result.positions)) and np.all(np.isfinite(result.normals))
    assert result.faces.min() >= 0 and result.faces.max() < result.positions.shape[0]


def _suffix(seed: bytes) -> str:
    return ".ply" if seed.startswith(b"ply") else ".off"


@given(st.sampled_from(SEEDS), st.lists(st.tuples(st.integers(0, 10**6), st.integers(0, 255)), max_size=8))
def test_byte_mutations(tmp_path_factory, seed, changes):
    data = bytearray(seed)
    for at, value in changes:
        data[at % len(data)] = value
    _check(tmp_path_factory.mktemp("poly"), bytes(data), _suffix(seed))


@given(st.sampled_from(SEEDS), st.lists(st.tuples(st.integers(0, 10**6), NUMBERS), max_size=6),
       st.integers(0, 10**6))
def test_token_replacements_and_cuts(tmp_path_factory, seed, changes, cut):
    tokens = seed.split(b" ")
    for at, value in changes:
        tokens[at % len(tokens)] = value
    data = b" ".join(tokens)
    if cut % 3 == 0:
        data = data[:cut % (len(data) + 1)]
    _check(tmp_path_factory.mktemp("poly"), data, _suffix(seed))


@given(st.sampled_from([b"ply\nformat ascii 1.0\n", b"ply\nformat binary_little_endian 1.0\n", b"OFF\n", b""]),
       st.binary(max_size=400), st.sampled_from([".ply", ".off"]))
def test_random_bytes(tmp_path_factory, head, body, suffix):
    _check(tmp_path_factory.mktemp("poly"), head + body, suffix)

