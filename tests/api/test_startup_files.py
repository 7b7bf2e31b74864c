"""Every file the window reads at start goes through app.startup_files: a
bad one (not UTF-8, nested too deep, the wrong types) is set aside with a
message, and the window starts (issue 20: invalid UTF-8 or deep nesting in
settings.json stopped the window at every start)."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from app.startup_files import read_startup_file
from app.ui.lab.kept import read_kept
from app.ui.files.session import load_session
from app.ui.files.settings import MAX_RECENT, Settings, load_settings_reporting
from ui_support import close_explorer, frames, open_explorer, window_test, xvfb_display  # noqa: F401

DEEP = b"[" * 100_000 + b"]" * 100_000
BAD = {"invalid UTF-8": b'{"recent": ["\xff\xfe"]}', "deep nesting": DEEP,
       "deep object": b'{"a": ' * 50_000 + b"1" + b"}" * 50_000, "not JSON": b"{",
       "a list": b"[]", "a number": b"42"}


def _aside(path: Path) -> list[Path]:
    return sorted(path.parent.glob(path.name + ".corrupt-*"))


@pytest.mark.parametrize("case", list(BAD))
def test_a_bad_settings_file_is_set_aside_and_the_defaults_used(tmp_path, case):
    path = tmp_path / "settings.json"
    path.write_bytes(BAD[case])
    settings, message = load_settings_reporting(path)
    assert settings == Settings()
    assert message and "\n" not in message and "set aside as settings.json.corrupt-" in message, message
    assert not path.exists() and [p.read_bytes() for p in _aside(path)] == [BAD[case]]


def test_ill_typed_setting_falls_back_and_file_stays(tmp_path):
    path = tmp_path / "settings.json"
    recent = [f"/m{i}.obj" for i in range(MAX_RECENT + 5)]
    path.write_text(json.dumps({"recent": recent + [""], "msaa_samples": "lots", "show_light": False}))
    settings, message = load_settings_reporting(path)
    assert message is None and path.exists()
    assert settings.recent == tuple(recent[:MAX_RECENT]) and settings.msaa_samples == 0
    assert settings.show_light is False


@pytest.mark.parametrize("case", ["invalid UTF-8", "deep nesting", "deep object", "a list"])
def test_a_bad_session_is_set_aside(tmp_path, case):
    path = tmp_path / "session.json"
    path.write_bytes(BAD[case])
    scene, message = load_session(path)
    assert scene is None and "set aside as session.json.corrupt-" in message and "\n" not in message
    assert len(_aside(path)) == 1


def test_a_session_of_wrong_types_is_set_aside(tmp_path):
    path = tmp_path / "session.json"
    path.write_text(json.dumps({"format": 1, "light": {"position": "up"}, "shading": 3}))
    scene, message = load_session(path)
    assert scene is None and "set aside" in message and len(_aside(path)) == 1


@pytest.mark.parametrize("data", [b"vec3 phong() { return vec3(\xff); }", b"\xc3"])
def test_a_lab_text_that_is_not_utf8_is_set_aside(tmp_path, data):
    path = tmp_path / "shader-lab.glsl"
    path.write_bytes(data)
    text, message = read_kept(path)
    assert text is None and "set aside as shader-lab.glsl.corrupt-" in message
    assert [p.read_bytes() for p in _aside(path)] == [data]


def test_guarded_reader_catches_any_exception(tmp_path):
    path = tmp_path / "x.json"
    assert read_startup_file(path, "thing", lambda p: 1 / 0) == (None, None)
    path.write_text("{}")
    for problem in (RecursionError, MemoryError, TypeError, KeyError, UnicodeDecodeError("utf-8", b"", 0, 1, "x")):
        def read(p, problem=problem):
            raise problem
        value, message = read_startup_file(path, "thing", read)
        assert value is None and message.startswith("the thing was unusable and was set aside as x.json.corrupt-")
        path.write_text("{}")
    assert read_startup_file(path, "thing", lambda p: p.read_text()) == ("{}", None)
    folder = tmp_path / "folder.json"
    folder.mkdir()
    value, message = read_startup_file(folder, "thing", lambda p: p.read_text())
    assert value is None and "not a regular file" in message and folder.is_dir()


@window_test
def test_the_window_starts_with_every_start_file_corrupt(tmp):
    from app.scene.model import Scene

    folder = tmp / "config" / "lighting-explorer"
    (folder / "presets").mkdir(parents=True)
    (folder / "settings.json").write_bytes(b'{"recent": ["\xff"]}')
    (folder / "session.json").write_bytes(DEEP)
    (folder / "shader-lab.glsl").write_bytes(b"\xff\xfe")
    (folder / "presets" / "mine.json").write_bytes(b"[" * 10_000)
    config = open_explorer()
    try:
        frames(config, 2)
        state = config.state
        assert state.scene == Scene() and state.status.error
        said = " ".join(m.text for m in state.messages)
        for name in ("session.json", "shader-lab.glsl", "settings.json", "mine.json"):
            assert f"{name}.corrupt-" in said, (name, said)
            assert list(folder.rglob(f"{name}.corrupt-*")), name
        assert "mine" not in dict(state.presets)
    finally:
        close_explorer(config)
