"""The `render` command as a user runs it: a PNG carrying its scene, or exit 2
with one line on stderr and nothing written."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from app.api import load_scene, render_image
from app.cli import main

SMALL = {"image": {"width": 48, "height": 36}, "mesh": {"source": "builtin:icosphere:2"}}


def write(path, data):
    path.write_text(data if isinstance(data, str) else json.dumps(data), encoding="utf-8")
    return path


def run(capsys, *argv):
    code = main(list(argv))
    return code, capsys.readouterr().err


def test_render_writes_png_with_its_scene(tmp_path, capsys):
    scene_file = write(tmp_path / "s.json", SMALL)
    out = tmp_path / "out.png"
    code, err = run(capsys, "render", str(scene_file), "--out", str(out), "--shading", "gouraud",
                    "--material", "gold", "--size", "40x30")
    assert (code, err) == (0, "")
    image = np.asarray(Image.open(out).convert("RGB"))
    assert image.shape == (30, 40, 3)
    back = load_scene(out)  # the PNG loads back as the scene that made it
    assert back.shading == "gouraud" and back.material.name == "gold" and back.image.width == 40
    assert np.array_equal(render_image(back), image)


def test_mesh_override_is_relative_to_the_working_folder(tmp_path, capsys, monkeypatch):
    obj = tmp_path / "tri.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    scene_file = write(tmp_path / "s.json", SMALL)
    monkeypatch.chdir(tmp_path)
    code, err = run(capsys, "render", str(scene_file), "--out", "o.png", "--mesh", "tri.obj")
    assert code == 0, err
    assert load_scene(tmp_path / "o.png").mesh.source == str(obj)


BAD_SCENES = {
    "malformed": ("{\"shading\": \"phong\",", "line 1"),
    "wrong type": ({"shading": 3}, "shading"),
    "out of range": ({"lights": [{"cutoff_deg": 95}]}, "lights[0].cutoff_deg"),
    "non-finite": ("{\"background\": [NaN, 0, 0]}", "NaN"),
    "unknown key": ({"lihgts": []}, "lihgts"),
}


@pytest.mark.parametrize("case", BAD_SCENES)
def test_bad_scene_exits_2_with_one_line_and_no_file(tmp_path, capsys, case):
    data, where = BAD_SCENES[case]
    scene_file = write(tmp_path / "bad.json", data)
    out = tmp_path / "out.png"
    code, err = run(capsys, "render", str(scene_file), "--out", str(out))
    assert code == 2
    assert err.count("\n") == 1 and "bad.json" in err and where in err
    assert not out.exists() and os.listdir(tmp_path) == ["bad.json"]


@pytest.mark.parametrize("content, expected", [
    ("", "empty"),
    ("v 0 0 0\nv 1 0 0\n", "no faces"),
    (b"\x00\xff\xfe\x89PNG garbage \x00\x01" * 50, "garbage.obj"),
    ("v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "non-finite"),
])
def test_bad_mesh_exits_2(tmp_path, capsys, content, expected):
    obj = tmp_path / "garbage.obj"
    obj.write_bytes(content if isinstance(content, bytes) else content.encode())
    scene_file = write(tmp_path / "s.json", {**SMALL, "mesh": {"source": "garbage.obj"}})
    out = tmp_path / "out.png"
    code, err = run(capsys, "render", str(scene_file), "--out", str(out))
    assert code == 2 and err.count("\n") == 1 and expected in err.lower() and "garbage.obj" in err
    assert not out.exists()


@pytest.mark.parametrize("argv, expected", [
    (["render", "missing.json", "--out", "o.png"], "missing.json"),
    (["render", ".", "--out", "o.png"], "cannot read"),                 # a folder: unreadable
    (["render", "{scene}", "--out", "o.png", "--size", "0x10"], "--size"),
    (["render", "{scene}", "--out", "o.png", "--size", "99999x10"], "--size"),
    (["render", "{scene}", "--out", "o.png", "--shading", "toon"], "--shading"),
    (["render", "{scene}", "--out", "o.png", "--material", "unobtainium"], "unobtainium"),
    (["render", "{scene}", "--out", "o.png", "--mesh", "builtin:icosphere:99"], "icosphere"),
    (["render", "{scene}", "--out", "no/such/folder/o.png"], "cannot write"),
    (["render", "{scene}"], "--out"),
])
def test_bad_command_line_exits_2(tmp_path, capsys, monkeypatch, argv, expected):
    write(tmp_path / "s.json", SMALL)
    monkeypatch.chdir(tmp_path)
    argv = [a.replace("{scene}", "s.json") for a in argv]
    code, err = run(capsys, *argv)
    assert code == 2 and err.count("\n") == 1 and expected in err, err
    assert sorted(os.listdir(tmp_path)) == ["s.json"]


def test_console_script_renders_the_default_scene(tmp_path):
    """The real process, as a user starts it: default scene to PNG."""
    scene_file = write(tmp_path / "default.json", {})
    out = tmp_path / "default.png"
    done = subprocess.run([sys.executable, "-m", "app.cli", "render", str(scene_file), "--out", str(out)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    image = np.asarray(Image.open(out).convert("RGB"))
    assert image.shape == (600, 800, 3)
    background = np.round(np.array([0.1, 0.1, 0.1]) * 255)
    teapot = np.any(image != background, axis=-1)
    assert 0.05 < teapot.mean() < 0.6          # the teapot is there, not filling the frame
    assert image[teapot][:, 1].mean() > image[teapot][:, 0].mean()  # emerald is green


@pytest.mark.parametrize("argv, named", [
    (["s.json", "now"], "now"),
    (["--frob"], "--frob"),
    (["render", "s.json", "--out", "o.png", "--frob"], "--frob"),
    (["bench", "--frob"], "--frob"),
])
def test_an_unknown_argument_gets_one_line_with_one_prefix(tmp_path, capsys, monkeypatch, argv, named):
    write(tmp_path / "s.json", SMALL)
    monkeypatch.chdir(tmp_path)
    code, err = run(capsys, *argv)
    assert code == 2 and err.count("\n") == 1, err
    assert err.startswith("lighting-explorer: unrecognized arguments: " + named), err
    assert err.count("lighting-explorer:") == 1 and "lighting-explorer: lighting-explorer" not in err
    assert sorted(os.listdir(tmp_path)) == ["s.json"]


@pytest.mark.parametrize("argv", [["frobnicate"], ["rendr", "s.json", "--out", "o.png"]])
def test_a_mistyped_subcommand_is_refused_not_opened_as_a_scene(tmp_path, capsys, monkeypatch, argv):
    write(tmp_path / "s.json", SMALL)
    monkeypatch.chdir(tmp_path)
    code, err = run(capsys, *argv)
    assert code == 2 and err.count("\n") == 1, err
    assert err.startswith(f"lighting-explorer: no subcommand or scene file named '{argv[0]}' "
                          "(subcommands: render, bench, sweep, export-glsl, lobe, figures;"), err
    assert sorted(os.listdir(tmp_path)) == ["s.json"]


def test_unknown_argument_refused_with_prefix():
    """The console script refuses an unknown argument with one prefix."""
    done = subprocess.run([sys.executable, "-m", "app.cli", "render", "s.json", "--out", "o.png", "--frob"],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert done.stderr == ("lighting-explorer: unrecognized arguments: --frob "
                           "(see lighting-explorer render --help)\n")


def test_the_command_modules_import_without_a_cycle():
    """app.bench.cli stands on the shared parser module, not on app.cli."""
    code = ("import sys; import app.bench.cli; "
            "assert 'app.cli' not in sys.modules, 'app.bench.cli imports app.cli'")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr


@pytest.mark.parametrize("argv", [
    ["render", "s.json", "--size", "80x60"],
    ["sweep", "s.json", "--vary", "shading=flat,phong"],
    ["export-glsl", "s.json"],
    ["bench", "--quick"],
], ids=lambda argv: argv[0])
@pytest.mark.parametrize("spelling", [["--out", ""], ["--out="]], ids=["separate", "joined"])
def test_an_empty_out_is_refused_for_every_command(tmp_path, capsys, monkeypatch, argv, spelling):
    """An empty --out is no file name (render crashed) and no folder (export-glsl
    and bench wrote into the current one): one line, before any work."""
    write(tmp_path / "s.json", SMALL)
    monkeypatch.chdir(tmp_path)
    code, err = run(capsys, *argv, *spelling)
    assert code == 2 and err == (f"lighting-explorer: argument --out: expected a path, got an empty one "
                                 f"(see lighting-explorer {argv[0]} --help)\n")
    assert sorted(os.listdir(tmp_path)) == ["s.json"]


KNOWN_BUILTINS = "builtin:plane, builtin:cube, builtin:torus, builtin:teapot, builtin:icosphere:N"


@pytest.mark.parametrize("named, expected", [
    ({"mesh": {"source": "missing.obj"}}, "s.json: mesh.source: {tmp}/missing.obj: no such file"),
    ({"mesh": {"source": "builtin:nope"}}, f"s.json: mesh.source: builtin:nope: unknown built-in mesh "
                                           f"(known: {KNOWN_BUILTINS})"),
    ({"material": "missing.json"}, "s.json: material: {tmp}/missing.json: cannot read the file: "
                                   "No such file or directory"),
])
def test_a_missing_file_a_scene_names_is_said_as_the_scene_s(tmp_path, capsys, monkeypatch, named, expected):
    """Once only "/abs/missing.obj: no such file": which scene, which key?"""
    write(tmp_path / "s.json", {**SMALL, **named})
    monkeypatch.chdir(tmp_path)
    code, err = run(capsys, "render", "s.json", "--out", "o.png")
    assert (code, err) == (2, "lighting-explorer: " + expected.format(tmp=tmp_path) + "\n")
    assert sorted(os.listdir(tmp_path)) == ["s.json"]


@pytest.mark.parametrize("flags, expected", [
    (["--mesh", ""], "--mesh: expected a mesh file path (.obj, .ply, .stl, .off, .gltf, .glb) or builtin:NAME, got an empty string"),
    (["--material", ""], "--material: expected a preset name or a preset .json file, got an empty string"),
    (["--mesh", "missing.obj"], "--mesh: {tmp}/missing.obj: no such file"),
    (["--mesh", "builtin:nope"], f"--mesh: builtin:nope: unknown built-in mesh (known: {KNOWN_BUILTINS})"),
])
@pytest.mark.parametrize("command", [["render", "s.json", "--out", "o.png"], ["s.json"], []])
def test_mesh_and_material_flags_checked_first(tmp_path, capsys, monkeypatch,
                                                                    command, flags, expected):
    """--mesh "" once opened the working folder as a mesh; in the window command
    a missing --mesh was only told after "no display to open a window on"."""
    write(tmp_path / "s.json", SMALL)
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    code, err = run(capsys, *command, *flags)
    assert (code, err) == (2, "lighting-explorer: " + expected.format(tmp=tmp_path) + "\n")
    assert sorted(os.listdir(tmp_path)) == ["s.json"]


def test_an_empty_material_in_a_scene_is_refused_as_such(tmp_path, capsys):
    scene_file = write(tmp_path / "s.json", {**SMALL, "material": ""})
    code, err = run(capsys, "render", str(scene_file), "--out", str(tmp_path / "o.png"))
    assert (code, err) == (2, f"lighting-explorer: {scene_file}: material: expected a preset name, "
                              "a preset file path or an object, got an empty string\n")


@pytest.mark.parametrize("size", [["--size", "-5x10"], ["--size=-5x10"], ["--size", "-.5x2"]])
def test_a_size_starting_with_a_minus_gets_the_size_message(tmp_path, capsys, monkeypatch, size):
    """argparse took "-5x10" for a flag: "argument --size: expected one argument"."""
    write(tmp_path / "s.json", SMALL)
    monkeypatch.chdir(tmp_path)
    code, err = run(capsys, "render", "s.json", "--out", "o.png", *size)
    value = size[-1].removeprefix("--size=")
    assert (code, err) == (2, "lighting-explorer: --size: expected WIDTHxHEIGHT with whole numbers "
                              f"from 1 to 16384, got '{value}'\n")


def test_a_flag_with_its_value_missing_is_still_said_so(tmp_path, capsys, monkeypatch):
    write(tmp_path / "s.json", SMALL)
    monkeypatch.chdir(tmp_path)
    code, err = run(capsys, "render", "s.json", "--size", "--out", "o.png")
    assert (code, err) == (2, "lighting-explorer: argument --size: expected one argument "
                              "(see lighting-explorer render --help)\n")


@pytest.mark.parametrize("argv", [["sweep", "s.json", "--vary", "shading=flat,phong", "--out", "o.png"],
                                  ["export-glsl", "s.json", "--out", "glsl"]], ids=lambda argv: argv[0])
def test_missing_mesh_named_as_the_scenes(tmp_path, capsys, monkeypatch, argv):
    """The sweep once blamed the first --vary value, export-glsl named no scene."""
    write(tmp_path / "s.json", {**SMALL, "mesh": {"source": "missing.obj"}})
    monkeypatch.chdir(tmp_path)
    code, err = run(capsys, *argv)
    assert (code, err) == (2, f"lighting-explorer: s.json: mesh.source: {tmp_path}/missing.obj: no such file\n")
    assert sorted(os.listdir(tmp_path)) == ["s.json"]


@pytest.mark.parametrize("vary", ["mesh.source =builtin:cube,builtin:torus",
                                  'mesh={"source": "builtin:cube"},{"source": "builtin:torus"}'])
def test_sweep_replacing_missing_mesh_renders(tmp_path, capsys, monkeypatch, vary):
    """Only a mesh some cell keeps from the scene is checked (a check on the
    --vary text once missed these spellings and refused the sweep)."""
    write(tmp_path / "s.json", {**SMALL, "mesh": {"source": "missing.obj"}})
    monkeypatch.chdir(tmp_path)
    code, err = run(capsys, "sweep", "s.json", "--vary", vary, "--jobs", "1", "--out", "o.png")
    assert (code, err) == (0, "")
    assert sorted(os.listdir(tmp_path)) == ["o.png", "s.json"]
