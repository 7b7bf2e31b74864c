"""The readers' stated limits (docs/limits.md), and the inputs fuzzing and users
found, kept as regression tests: each is refused with one short line, exit 2 on
the command line, never a traceback."""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import threading
import time
import tracemalloc
import zlib

import numpy as np
import pytest

from app.api import load_scene
from app.mesh import limits as mesh_limits
from app.mesh import obj_reader
from app.mesh.errors import MeshError
from app.mesh.load import load_mesh
from app.messages import MESSAGE_CHARS, one_line, quoted, shown
from app.scene.errors import SceneError
from app.scene.io import load_preset, scene_from_dict
from app.scene.limits import MAX_JSON_BYTES, MAX_JSON_DEPTH, MAX_NUMBER_CHARS, MAX_PNG_TEXT_BYTES
from app.scene.model import Scene
from fuzz_support import assert_one_line
from test_fuzz_png import BASE, KEY, SIGNATURE, chunk, png_bytes

SMALL = {"image": {"width": 8, "height": 6}, "mesh": {"source": "builtin:icosphere:1"}}
TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
MEGABYTE = 1_000_000  # "a 1 MB value", as the issue has it; under MAX_JSON_BYTES


def render(tmp_path, scene_path):
    """`lighting-explorer render` as a user runs it: (exit status, stderr)."""
    out = tmp_path / "out.png"
    done = subprocess.run([sys.executable, "-m", "app.cli", "render", str(scene_path), "--out", str(out)],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert not out.exists()
    return done.returncode, done.stderr


def assert_refused(code, err, *expected):
    assert code == 2, err[-2000:]
    assert err.count("\n") == 1 and "Traceback" not in err, err[-2000:]
    assert len(err) <= MESSAGE_CHARS + 40, f"{len(err)} characters"
    for text in expected:
        assert text in err, err


def embed(scene_text: str) -> bytes:
    """One of our PNGs, its scene text replaced by `scene_text`."""
    itxt = KEY + b"\0\x01\x00\0\0" + zlib.compress(scene_text.encode())
    image = [c for c in BASE if not c[0].endswith(b"Xt")]
    return SIGNATURE + b"".join(chunk(k, d) for k, d in [image[0], (b"iTXt", itxt), *image[1:]])


HUGE_NUMBER = '{"camera": {"far": 1' + "0" * 5000 + "}}"


def test_number_past_4300_digits_in_a_scene_exits_2(tmp_path):
    scene = tmp_path / "big.json"
    scene.write_text(HUGE_NUMBER)
    assert_refused(*render(tmp_path, scene), "big.json", "line 1 column 20",
                   f"a number of 5001 characters (at most {MAX_NUMBER_CHARS})")


def test_number_past_4300_digits_in_a_png_scene_exits_2(tmp_path):
    png = tmp_path / "big.png"
    png.write_bytes(embed(HUGE_NUMBER))
    assert_refused(*render(tmp_path, png), "big.png", "a number of 5001 characters")


@pytest.mark.parametrize("case, expected", [
    ("mesh source", ("aaaa.obj (", "characters): cannot read file: File name too long")),
    ("key", ("long.json: aaaa", f"({MEGABYTE} characters): unknown key")),
    ("preset name", ('no preset named "aaaa', f"({MEGABYTE} characters) in")),
])
def test_megabyte_values_are_cut_in_the_message(tmp_path, case, expected):
    long = "a" * MEGABYTE
    data = {"mesh source": {**SMALL, "mesh": {"source": long + ".obj"}},
            "key": {**SMALL, long: 1},
            "preset name": {**SMALL, "material": long}}[case]
    scene = tmp_path / "long.json"
    scene.write_text(json.dumps(data))
    assert_refused(*render(tmp_path, scene), *expected)


def test_megabyte_coordinate_is_cut_in_the_message(tmp_path):
    (tmp_path / "long.obj").write_text("v 1" + "2" * MEGABYTE + "x 0 0\n" + TRIANGLE)
    scene = tmp_path / "s.json"
    scene.write_text(json.dumps({**SMALL, "mesh": {"source": "long.obj"}}))
    assert_refused(*render(tmp_path, scene), "line 1: vertex '12222", f"({MEGABYTE + 2} characters) is not a number")


def test_msvc_nan_names_the_bad_token(tmp_path):
    path = tmp_path / "ind.obj"
    path.write_text("v 1.#IND -1.#IND 1.#IND\n" + TRIANGLE)
    with pytest.raises(MeshError) as caught:
        load_mesh(str(path))
    assert str(caught.value) == (f"{path}: line 1: vertex has non-finite coordinate '1.#IND' "
                                 "(MSVC's spelling of NaN or infinity)")


@pytest.mark.parametrize("line, token", [("v 1 2 3.#IND", "3.#IND"), ("\tv 0 -1.#QNAN 0", "-1.#QNAN"),
                                         ("v 1e3 1.#INF 2", "1.#INF")])
def test_msvc_special_in_the_last_place_is_not_read_as_a_number(tmp_path, line, token):
    """'3.#IND' once read as 3.0: the '#' started a comment and left "3." behind."""
    path = tmp_path / "ind.obj"
    path.write_text(TRIANGLE + "v 9 \\\n9 9\n" + line + "\n")  # a continued line before it
    with pytest.raises(MeshError, match=f"line 7: vertex has non-finite coordinate '{re.escape(token)}'"):
        load_mesh(str(path))


def test_msvc_special_in_a_comment_is_a_comment(tmp_path):
    path = tmp_path / "ok.obj"
    path.write_text("v 0 0 0 # was 1.#IND\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert load_mesh(str(path)).data.triangle_count == 1


def test_msvc_nan_in_a_normal_names_the_token(tmp_path):
    path = tmp_path / "n.obj"
    path.write_text("vn 1.#IND 0 0\n" + TRIANGLE)
    with pytest.raises(MeshError, match="line 1: normal needs 3 numbers, has 1: '1.#IND' is not a number"):
        load_mesh(str(path))


def test_a_comment_inside_a_face_names_the_corner(tmp_path):
    path = tmp_path / "f.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2#3 3\n")
    with pytest.raises(MeshError, match=r"line 4: face needs at least 3 corners, has 2: '2#3' is not an index"):
        load_mesh(str(path))


def test_a_short_line_without_a_comment_keeps_its_message(tmp_path):
    path = tmp_path / "short.obj"
    path.write_text("v 1 2 # three\n" + TRIANGLE)
    with pytest.raises(MeshError, match=r"line 1: vertex needs 3 numbers, has 2$"):
        load_mesh(str(path))


# --- JSON limits ---------------------------------------------------------------

def test_scene_file_over_the_size_limit_is_refused_unread(tmp_path):
    path = tmp_path / "huge.json"
    with open(path, "wb") as f:
        f.truncate(MAX_JSON_BYTES + 1)  # sparse: its size says it all
    with pytest.raises(SceneError, match=f"the file is {MAX_JSON_BYTES + 1} bytes, more than the {MAX_JSON_BYTES}"):
        load_scene(path)
    with pytest.raises(SceneError, match="more than the"):
        load_preset(path)


def test_scene_at_the_size_limit_is_parsed(tmp_path):
    text = json.dumps(SMALL)
    path = tmp_path / "padded.json"
    path.write_text(text[:-1] + " " * (MAX_JSON_BYTES - len(text)) + "}")
    assert path.stat().st_size == MAX_JSON_BYTES
    assert load_scene(path).image.width == 8


@pytest.mark.parametrize("depth, refused", [(MAX_JSON_DEPTH, False), (MAX_JSON_DEPTH + 1, True)])
def test_nesting_past_the_depth_limit_is_refused_by_line(depth, refused, tmp_path):
    # The top-level object is one level; "x" holds depth - 1 nested lists.
    text = '{\n"two_sided": "[{\\"", "x":\n' + "[" * (depth - 1) + "]" * (depth - 1) + "}"
    path = tmp_path / "deep.json"
    path.write_text(text)
    with pytest.raises(SceneError) as caught:
        load_scene(path)
    message = assert_one_line(caught.value)
    if refused:
        assert message.endswith(f"deep.json: line 3: nested more than {MAX_JSON_DEPTH} deep (a scene nests 4 deep)")
    else:  # parsed, then refused for what it says; brackets in strings never count
        assert message.endswith("deep.json: x: unknown key (expected one of: format, mesh, transform, "
                                "shading, two_sided, camera, lights, material, lighting, background, image)")


def test_escaped_quotes_keep_depth_check(tmp_path):
    """Escaped quotes do not hide brackets from the depth check."""
    path = tmp_path / "deep.json"
    path.write_text('{"a": "\\\\", "b": ' + "[" * 40 + "]" * 40 + "}")
    with pytest.raises(SceneError, match="nested more than"):
        load_scene(path)


@pytest.mark.parametrize("token, refused", [
    ("1" * MAX_NUMBER_CHARS, False), ("1" * (MAX_NUMBER_CHARS + 1), True),
    ("0." + "1" * MAX_NUMBER_CHARS, True), ("-1e" + "9" * MAX_NUMBER_CHARS, True),
])
def test_number_length_limit(token, refused):
    from app.scene.jsonfile import parse_json
    before = '{"near": "' + "9" * 500 + '", "far": '  # a long string of digits is no number
    text = before + token + "}"
    if refused:
        with pytest.raises(SceneError, match=f"line 1 column {len(before) + 1}: a number of {len(token)} characters"):
            parse_json(text, "n.json")
    else:
        assert parse_json(text, "n.json")["far"] == int(token)


def test_huge_integer_described_not_converted():
    """Integer past 4300 digits in a dict is described not converted."""
    with pytest.raises(SceneError, match=r"camera.near: expected a finite number, got an integer of 5001 digits"):
        scene_from_dict({"camera": {"near": 10 ** 5000}})


# --- PNG limits ----------------------------------------------------------------

def test_png_scene_chunk_over_the_limit_is_refused_unread(tmp_path):
    path = tmp_path / "big.png"
    text = json.dumps(SMALL) + " " * MAX_PNG_TEXT_BYTES
    ihdr = BASE[0]
    path.write_bytes(SIGNATURE + chunk(*ihdr) + chunk(b"tEXt", KEY + b"\0" + text.encode()) + chunk(b"IEND", b""))
    with pytest.raises(SceneError, match=f"embedded scene text is {len(KEY) + 1 + len(text)} bytes, more than"):
        load_scene(path)


def test_png_scene_that_inflates_past_the_limit_is_refused(tmp_path):
    path = tmp_path / "bomb.png"
    bomb = zlib.compress(b" " * (64 << 20), 9)  # 64 KB that would inflate to 64 MB
    path.write_bytes(SIGNATURE + chunk(*BASE[0]) + chunk(b"zTXt", KEY + b"\0\0" + bomb) + chunk(b"IEND", b""))
    tracemalloc.start()
    try:
        with pytest.raises(SceneError, match=f"inflates past the {MAX_PNG_TEXT_BYTES} bytes"):
            load_scene(path)
        assert tracemalloc.get_traced_memory()[1] < 8 * MEGABYTE
    finally:
        tracemalloc.stop()


def test_huge_png_scene_read_without_decoding(tmp_path):
    """Png claiming a huge picture gives its scene without decoding."""
    png = png_bytes(np.zeros((2, 2, 3), np.uint8), Scene().with_(shading="flat"))
    ihdr = bytearray(BASE[0][1])
    ihdr[0:8] = (60000).to_bytes(4, "big") * 2  # 60000 x 60000: 10 GB of pixels
    at = len(SIGNATURE)
    path = tmp_path / "huge.png"
    path.write_bytes(png[:at] + chunk(b"IHDR", bytes(ihdr)) + png[at + 25:])
    assert load_scene(path).shading == "flat"


def test_png_that_is_no_png(tmp_path):
    path = tmp_path / "fake.png"
    path.write_bytes(b"GIF89a" + b"\0" * 40)
    with pytest.raises(SceneError, match="fake.png: cannot read the PNG: not a PNG file"):
        load_scene(path)


# --- mesh limits ---------------------------------------------------------------

def test_mesh_file_over_the_size_limit_is_refused_unread(tmp_path):
    path = tmp_path / "huge.obj"
    with open(path, "wb") as f:
        f.truncate(mesh_limits.MAX_MESH_FILE_BYTES + 1)
    tracemalloc.start()
    try:
        with pytest.raises(MeshError, match=f"file is {mesh_limits.MAX_MESH_FILE_BYTES + 1} bytes, more than"):
            load_mesh(str(path))
        assert tracemalloc.get_traced_memory()[1] < MEGABYTE
    finally:
        tracemalloc.stop()


@pytest.mark.parametrize("limit, text, expected", [
    ("MAX_VERTICES", "v 0 0 0\n" * 4 + "f 1 2 3\n", "4 vertices, more than the 3"),
    ("MAX_VERTICES", "vn 0 0 1\n" * 4 + TRIANGLE, "4 normals, more than the 3"),
    ("MAX_FACES", TRIANGLE + "f 1 2 3\n" * 3, "4 faces, more than the 3"),
])
def test_record_counts_over_the_limit_are_refused(tmp_path, monkeypatch, limit, text, expected):
    monkeypatch.setattr(obj_reader, limit, 3)
    path = tmp_path / "many.obj"
    path.write_text(text)
    with pytest.raises(MeshError, match=expected):
        load_mesh(str(path))


def test_corner_count_over_the_limit_is_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(obj_reader, "MAX_CORNERS", 5)
    path = tmp_path / "poly.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 2 3\n")
    with pytest.raises(MeshError, match="7 face corners, more than the 5"):
        load_mesh(str(path))


def test_fifo_mesh_is_refused_at_once(tmp_path):
    path = tmp_path / "pipe.obj"
    os.mkfifo(path)
    with pytest.raises(MeshError, match="pipe.obj: is not a regular file"):
        load_mesh(str(path))


@pytest.mark.parametrize("source, expected", [
    ("a\0b.obj", "the name holds a NUL character"),
    ("/" + "d" * 5000 + ".obj", "File name too long"),
    ("builtin:icosphere:" + "9" * 5000, "icosphere level must be a whole number from 0 to 8"),
])
def test_sources_the_system_refuses_are_mesh_errors(source, expected):
    with pytest.raises(MeshError) as caught:
        load_mesh(source)
    assert expected in assert_one_line(caught.value)


# --- the quoting helper --------------------------------------------------------

def test_quoted_cuts_long_values_in_the_middle():
    """Quoted keeps short values and cuts long ones in the middle."""
    assert quoted("nan") == "'nan'"
    assert quoted("x" * 60) == repr("x" * 60)
    long = "a" * 50 + "b" * 1000 + "c.obj"
    assert quoted(long) == repr("a" * 40 + "…" + "b" * 15 + "c.obj") + " (1055 characters)"
    assert quoted('say "hi"', json_spelling=True) == '"say \\"hi\\""'


def test_shown_escapes_what_would_break_the_line_or_the_terminal():
    assert shown("C:\\models\\tea pot.obj") == "C:\\models\\tea pot.obj"
    assert shown("a\nb\x1b[2Jc\u2028") == "a\\nb\\x1b[2Jc\\u2028"
    assert shown("é" * 500).endswith("(500 characters)")


def test_one_line_flattens_and_bounds():
    assert one_line("a\n b\r\n\tc") == "a b c"
    assert len(one_line("x " * 5000)) == MESSAGE_CHARS


def test_json_spelling_escapes_what_json_dumps_leaves_raw():
    assert quoted('a\x9b\u2028\ud800\x1bé"', json_spelling=True) == '"a\\u009b\\u2028\\ud800\\u001bé\\""'


# --- files that are not files --------------------------------------------------

def test_a_preset_a_scene_names_must_be_a_plain_file(tmp_path):
    """A scene (from a PNG found anywhere) naming /dev/tty or a FIFO must not wait for ever."""
    os.mkfifo(tmp_path / "pipe.json")
    with pytest.raises(SceneError, match=r"material: .*pipe.json: cannot read the file: not a regular file|"
                                         r"pipe.json: cannot read the file: not a regular file"):
        scene_from_dict({"material": "pipe.json"}, base_dir=tmp_path)


def test_a_scene_may_be_a_pipe(tmp_path):
    """`lighting-explorer render <(make-scene)` reads the scene from a pipe."""
    fifo = tmp_path / "scene.json"
    os.mkfifo(fifo)
    writer = subprocess.Popen(["sh", "-c", f"printf '%s' '{json.dumps(SMALL)}' > '{fifo}'"])
    try:
        assert load_scene(fifo).image.width == 8
    finally:
        writer.wait(timeout=30)


def test_silent_fifo_refused_not_awaited(tmp_path, monkeypatch):
    """`render fifo` once blocked for ever in open(), waiting for a writer."""
    from app.scene import jsonfile
    monkeypatch.setattr(jsonfile, "PIPE_WRITER_WAIT_S", 0.2)
    fifo = tmp_path / "scene.json"
    os.mkfifo(fifo)
    outcome = []

    def load():
        try:
            load_scene(fifo)
        except SceneError as exc:
            outcome.append(str(exc))

    reader = threading.Thread(target=load, daemon=True)  # daemon: a hang fails the test, not the run
    reader.start()
    reader.join(timeout=30)
    assert not reader.is_alive(), "still waiting for a writer"
    assert outcome == [f"{fifo}: cannot read the file: a pipe that no program wrote to within 0.2 s"]


def test_a_pipe_whose_writer_is_slow_is_waited_for(tmp_path):
    """`render <(make-scene)`: the writer holds the pipe from the start, and
    may take its time; it is waited for, past PIPE_WRITER_WAIT_S too."""
    from app.scene import jsonfile
    read_end, write_end = os.pipe()

    def write_late():
        time.sleep(0.3)
        os.write(write_end, json.dumps(SMALL).encode())
        os.close(write_end)

    writer = threading.Thread(target=write_late)
    writer.start()
    try:
        with pytest.MonkeyPatch.context() as patch:
            patch.setattr(jsonfile, "PIPE_WRITER_WAIT_S", 0.05)
            assert load_scene(f"/dev/fd/{read_end}").image.width == 8
    finally:
        writer.join()
        os.close(read_end)


def test_a_device_is_never_read_as_a_scene():
    with pytest.raises(SceneError) as caught:
        load_scene("/dev/null")
    assert str(caught.value) == "/dev/null: cannot read the file: not a regular file or a pipe"


@pytest.mark.parametrize("material", ["a\0.json", "x/\0"])
def test_a_nul_in_a_preset_path_is_a_scene_error(tmp_path, material):
    with pytest.raises(SceneError, match=r"^<scene>: material: .* can name no file: it holds a NUL character"):
        scene_from_dict({"material": material}, base_dir=tmp_path)


# --- names no file can have -----------------------------------------------------

NUL_REASON = "it holds a NUL character (U+0000)"
SURROGATE_REASON = "it holds a lone surrogate (U+D800), which is not a character"
UNUSABLE_NAMES = [("a\\u0000b.obj", NUL_REASON), ("a\\ud800b.obj", SURROGATE_REASON)]


@pytest.mark.parametrize("command", [["render", "--out", "o.png"], ["sweep", "--vary", "shading=flat,phong",
                                     "--out", "o.png"], ["export-glsl", "--out", "glsl"]])
@pytest.mark.parametrize("spelled, reason", UNUSABLE_NAMES)
def test_every_command_refuses_a_mesh_source_no_file_can_have(tmp_path, capsys, monkeypatch, command,
                                                              spelled, reason):
    """Once crashed render and sweep (ValueError: embedded null byte from os.stat,
    UnicodeEncodeError); export-glsl said "NUL" for a surrogate too."""
    from app.cli import main
    monkeypatch.chdir(tmp_path)
    (tmp_path / "n.json").write_text('{"mesh": {"source": "%s"}}' % spelled)
    code = main([command[0], "n.json", *command[1:]])
    err = capsys.readouterr().err
    assert code == 2 and err == f'lighting-explorer: n.json: mesh.source: "{spelled}" can name no file: {reason}\n'
    assert os.listdir(tmp_path) == ["n.json"]


@pytest.mark.parametrize("spelled, reason", [("a\\u0000b.json", NUL_REASON), ("a\\ud800b.json", SURROGATE_REASON),
                                             ("gold\\u0000", NUL_REASON)])
def test_impossible_material_refused(tmp_path, spelled, reason):
    """A lone surrogate was once reported as a NUL character."""
    path = tmp_path / "m.json"
    path.write_text('{"material": "%s"}' % spelled)
    with pytest.raises(SceneError) as caught:
        load_scene(path)
    assert str(caught.value) == f'{path}: material: "{spelled}" can name no file: {reason}'


@pytest.mark.parametrize("read", [lambda name: load_mesh(name), lambda name: load_preset(name + ".json"),
                                  lambda name: load_scene(name + ".png"), lambda name: load_scene(name + ".json")])
def test_the_readers_name_a_lone_surrogate_as_such(read):
    with pytest.raises((MeshError, SceneError), match=r"the name holds a lone surrogate \(U\+D800\)"):
        read("a\ud800b")


def test_bad_mesh_name_fails_in_loader():
    """A scene built in python with such a name fails in the mesh loader not in os stat."""
    from app.render.renderer import file_identity
    from app.scene.model import MeshSpec
    assert file_identity(MeshSpec(source="a\0b.obj")) is None  # load_mesh then says why


def test_a_name_in_bytes_that_are_not_utf8_still_names_its_file(tmp_path):
    """Python spells such a name's bytes as surrogates U+DC80..U+DCFF (how it reads
    argv and folders); a scene holding one, as a PNG of ours would, names the file."""
    name = os.fsdecode(b"caf\xe9.obj")
    (tmp_path / name).write_text(TRIANGLE)
    scene = scene_from_dict({"mesh": {"source": name}}, base_dir=tmp_path)
    assert load_mesh(scene.mesh.source).data.faces.shape == (1, 3)


@pytest.mark.parametrize("size", ["9" * 5000 + "x10", "10x" + "9" * 5000, "١٠x١٠"])
def test_size_flag_with_absurd_digits_is_refused(tmp_path, capsys, size):
    from app.cli import main
    scene = tmp_path / "s.json"
    scene.write_text(json.dumps(SMALL))
    code = main(["render", str(scene), "--out", str(tmp_path / "o.png"), "--size", size])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--size: expected WIDTHxHEIGHT" in err
    assert len(err) < 300 and not (tmp_path / "o.png").exists()


def test_png_of_endless_chunks_is_refused_at_the_chunk_limit(tmp_path, monkeypatch):
    from app.scene import png_text
    monkeypatch.setattr(png_text, "MAX_PNG_CHUNKS", 50)
    path = tmp_path / "many.png"
    path.write_bytes(SIGNATURE + chunk(*BASE[0]) + chunk(b"tIME", b"x" * 7) * 60 + chunk(b"IEND", b""))
    with pytest.raises(SceneError, match="no scene among the first 50 chunks"):
        load_scene(path)
    monkeypatch.setattr(png_text, "MAX_PNG_CHUNKS", 62)
    with pytest.raises(SceneError, match="carries no Lighting Explorer scene"):
        load_scene(path)
