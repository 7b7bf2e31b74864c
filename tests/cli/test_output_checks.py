"""--out never destroys an input, replaces a file of another kind only with
--force, and a Ctrl+C ends a command with one line, exit 130 and no file."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from app.cli import main
from repo_paths import ROOT

TRIANGLE = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"


@pytest.fixture
def folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "m.obj").write_bytes(TRIANGLE)
    scene = {"format": 1, "image": {"width": 32, "height": 24}, "mesh": {"source": "m.obj"}}
    (tmp_path / "s.json").write_text(json.dumps(scene))
    preset = {"ambient": [0.1, 0.1, 0.1], "diffuse": [0.5, 0.5, 0.5],
              "specular": [0.2, 0.2, 0.2], "shininess": 10}
    (tmp_path / "p.json").write_text(json.dumps(preset))
    return tmp_path


def _run(capsys, *argv):
    code = main(list(argv))
    return code, capsys.readouterr().err


@pytest.mark.parametrize("argv, victim", [
    (["render", "s.json", "--out", "s.json"], "s.json"),
    (["render", "s.json", "--out", "m.obj"], "m.obj"),  # the mesh the scene names
    (["render", "s.json", "--mesh", "m.obj", "--out", "m.obj"], "m.obj"),
    (["render", "s.json", "--material", "p.json", "--out", "p.json"], "p.json"),
    (["render", "s.json", "--out", "m.obj", "--force"], "m.obj"),  # --force never allows this
    (["sweep", "s.json", "--vary", "shading=flat,phong", "--out", "s.json"], "s.json"),
    (["sweep", "s.json", "--vary", "shading=flat,phong", "--out", "m.obj"], "m.obj"),
    (["lobe", "s.json", "--incidence", "30", "--out", "s.json"], "s.json"),
    (["lobe", "s.json", "--incidence", "30", "--out", "m.obj", "--force"], "m.obj"),
])
def test_an_out_naming_an_input_is_refused_and_the_input_kept(folder, capsys, argv, victim):
    before = (folder / victim).read_bytes()
    code, err = _run(capsys, *argv)
    assert code == 2 and err.count("\n") == 1, err
    assert "is the same file as the input" in err and victim in err
    assert (folder / victim).read_bytes() == before


@pytest.mark.parametrize("command", [
    ["render"], ["render", "--terms"], ["sweep", "--vary", "shading=flat,phong"],
    ["lobe", "--incidence", "30"]])
def test_the_preset_file_a_scene_names_is_an_input(folder, capsys, command):
    """A scene naming its material as a file ("material": "p.json") reads that
    file as surely as its mesh: --out over it is refused even with --force."""
    scene = json.loads((folder / "s.json").read_text())
    (folder / "s.json").write_text(json.dumps({**scene, "material": "p.json"}))
    before = (folder / "p.json").read_bytes()
    code, err = _run(capsys, command[0], "s.json", *command[1:], "--out", "p.json", "--force")
    assert code == 2 and err.count("\n") == 1, err
    assert "is the same file as the input" in err and "p.json" in err
    assert (folder / "p.json").read_bytes() == before


def test_lobe_replaces_a_file_of_another_kind_only_with_force(folder, capsys):
    (folder / "notes.txt").write_bytes(b"keep me")
    code, err = _run(capsys, "lobe", "s.json", "--incidence", "30", "--out", "notes.txt")
    assert code == 2 and err.count("\n") == 1 and "not a .csv" in err and "--force" in err, err
    assert (folder / "notes.txt").read_bytes() == b"keep me"
    code, err = _run(capsys, "lobe", "s.json", "--incidence", "30", "--out", "notes.txt", "--force")
    assert code == 0, err
    assert (folder / "notes.txt").read_text().startswith("angle_deg,r,g,b\n")


@pytest.mark.parametrize("link", ["symlink", "hardlink"])
def test_an_out_linked_to_an_input_is_refused(folder, capsys, link):
    (folder / "alias.obj").unlink(missing_ok=True)
    make = os.symlink if link == "symlink" else os.link
    make(folder / "m.obj", folder / "alias.obj")
    code, err = _run(capsys, "render", "s.json", "--out", "alias.obj")
    assert code == 2 and "is the same file as the input" in err
    assert (folder / "m.obj").read_bytes() == TRIANGLE


def test_a_scene_reached_through_a_link_is_its_target(folder, capsys):
    os.symlink(folder / "s.json", folder / "link.json")
    before = (folder / "s.json").read_bytes()
    code, err = _run(capsys, "render", "link.json", "--out", "s.json")
    assert code == 2 and (folder / "s.json").read_bytes() == before


@pytest.mark.parametrize("name", ["other.json", "other.obj", "noext"])
def test_a_file_of_another_kind_is_replaced_only_with_force(folder, capsys, name):
    (folder / name).write_bytes(b"keep me")
    code, err = _run(capsys, "render", "s.json", "--out", name)
    assert code == 2 and err.count("\n") == 1 and "--force" in err, err
    assert (folder / name).read_bytes() == b"keep me"
    code, err = _run(capsys, "render", "s.json", "--out", name, "--force")
    assert code == 0, err
    assert (folder / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_replacing_an_existing_png_stays_allowed(folder, capsys):
    assert _run(capsys, "render", "s.json", "--out", "x.png")[0] == 0
    assert _run(capsys, "render", "s.json", "--out", "X.PNG")[0] == 0  # suffix in any case
    code, err = _run(capsys, "render", "s.json", "--out", "x.png")
    assert code == 0, err


def test_ctrl_c_in_render_is_one_line_and_exit_130(folder, capsys, monkeypatch):
    from app.render.headless import HeadlessRenderer

    def interrupted(self, scene, **_):  # render takes keywords too (terms, max_error)
        raise KeyboardInterrupt
    monkeypatch.setattr(HeadlessRenderer, "render", interrupted)
    code, err = _run(capsys, "render", "s.json", "--out", "x.png")
    assert code == 130 and err.strip().splitlines()[-1] == \
        "lighting-explorer: interrupted (Ctrl+C): nothing was written"
    assert "Traceback" not in err and not (folder / "x.png").exists()


# A real SIGINT to the whole process group, as a terminal sends it, while the
# cells render in worker processes (each cell's render is slowed down so the
# signal surely arrives mid-sweep).
_SLOW_SWEEP = """
import pathlib, sys, time
import app.render.headless as headless
real = headless.HeadlessRenderer.render
def slow(self, scene):
    pathlib.Path("rendering").touch()
    time.sleep(60)
    return real(self, scene)
headless.HeadlessRenderer.render = slow
if __name__ == "__main__":
    from app.cli import main
    sys.exit(main(sys.argv[1:]))
"""


def test_ctrl_c_in_sweep_is_one_line_exit_130_and_no_file(folder):
    # The workers import the slowed renderer through the spawn's main module.
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    (folder / "slow_sweep.py").write_text(_SLOW_SWEEP)
    child = subprocess.Popen(
        [sys.executable, "slow_sweep.py", "sweep", "s.json", "--vary", "shading=flat,gouraud,phong",
         "--vary", "material.shininess=1,10,100", "--jobs", "2", "--out", "sheet.png"],
        cwd=folder, env=env, stderr=subprocess.PIPE, text=True, start_new_session=True,
        # A shell's background job (this test's runner may be one) ignores SIGINT;
        # the command must see it as from a terminal.
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 60
    while not (folder / "rendering").exists() and time.monotonic() < deadline:
        time.sleep(0.1)
    time.sleep(0.3)
    os.killpg(child.pid, signal.SIGINT)
    _, err = child.communicate(timeout=30)  # the workers' 60 s cells are not waited for
    lines = [line for line in err.replace("\r", "\n").splitlines() if line.strip()]
    assert child.returncode == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert lines[-1] == "lighting-explorer: interrupted (Ctrl+C): nothing was written", err
    assert not (folder / "sheet.png").exists()
    assert [p.name for p in folder.iterdir() if p.name.startswith(".")] == []
    (folder / "rendering").unlink()


# Valid, extreme coordinates overflow in numpy on the way (handled: the
# picture is drawn), which once printed RuntimeWarning lines around the run.
_EXTREME = b"v 1e308 0 0\nv -1e308 0 0\nv 0 1e308 0\nf 1 2 3\n"
_TINY = b"v 0 0 0\nv 1e-310 0 0\nv 0 1e-310 0\nv 1 1 1\nf 1 2 3\nf 1 2 4\n"


@pytest.mark.parametrize("argv", [
    ["render", "s.json", "--mesh", "huge.obj", "--out", "o.png"],
    ["render", "s.json", "--mesh", "tiny.obj", "--out", "o.png"],
    ["sweep", "s.json", "--vary", "mesh.source=huge.obj,tiny.obj", "--jobs", "1", "--out", "o.png"],
])
def test_numpy_warnings_never_reach_stderr(folder, argv):
    (folder / "huge.obj").write_bytes(_EXTREME)
    (folder / "tiny.obj").write_bytes(_TINY)
    env = dict(os.environ, PYTHONPATH=str(ROOT),
               PYTHONWARNINGS="default")
    done = subprocess.run([sys.executable, "-m", "app.cli", *argv], cwd=folder, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "Warning" not in done.stderr, done.stderr
    assert (folder / "o.png").exists()
