"""What serves Windows and macOS, checked where it can be on Linux: GLSL that
macOS's 4.1 core profile compiles, native dialogs without a tool to install,
Cmd for the shortcuts, and a window that needs no DISPLAY there."""
from __future__ import annotations

import re
from types import SimpleNamespace

import pytest

from app.render.programs import GLSL_VERSION
from app.ui.state.keys import BINDINGS, key_command
from app.ui.window import dialogs
from app.ui.window.imgui_renderer import _FRAGMENT_SHADER, _VERTEX_SHADER
from app.ui.window.main import command_as_ctrl, needs_a_display
from repo_paths import ROOT

MACOS_CORE = 410  # the newest GLSL macOS compiles (OpenGL 4.1 core, forward-compatible)
# What a forward-compatible core profile no longer has (GLSL 1.x / compatibility).
REMOVED = ("gl_FragColor", "gl_FragData", "gl_ModelViewMatrix", "gl_NormalMatrix", "texture2D(",
           "attribute ", "varying ", "gl_LightSource", "ftransform(")


def glsl_sources() -> dict[str, str]:
    sources = {path.name: path.read_text(encoding="utf-8") for path in (ROOT / "app" / "shaders").glob("*.glsl")}
    return {**sources, "imgui vertex": _VERTEX_SHADER, "imgui fragment": _FRAGMENT_SHADER,
            "prelude": GLSL_VERSION}


def test_glsl_stays_within_macos_core_profile():
    sources = glsl_sources()
    assert len(sources) >= 12
    versions = []
    for name, text in sources.items():
        assert "#extension" not in text and "compatibility" not in text, name
        for word in REMOVED:
            assert word not in text, (name, word)
        versions += [(name, int(v), profile) for v, profile in re.findall(r"#version[ \t]+(\d+)[ \t]*(\w*)", text)]
    # The shader files carry no #version: programs.py's prelude gives it.
    assert {name for name, _, _ in versions} == {"imgui vertex", "imgui fragment", "prelude"}
    for name, version, profile in versions:
        assert 330 <= version <= MACOS_CORE and profile in ("", "core"), (name, version, profile)


@pytest.mark.parametrize("platform", ["win32", "darwin"])
def test_windows_and_macos_have_native_dialogs_without_tools(monkeypatch, platform):
    monkeypatch.delenv(dialogs.NO_NATIVE_ENV, raising=False)
    monkeypatch.setattr(dialogs.shutil, "which", lambda tool: None)
    assert dialogs.native_available(platform)
    assert not dialogs.native_available("linux")
    monkeypatch.setenv(dialogs.NO_NATIVE_ENV, "1")
    assert not dialogs.native_available(platform)


def test_linux_has_native_dialogs_with_zenity(monkeypatch):
    monkeypatch.delenv(dialogs.NO_NATIVE_ENV, raising=False)
    monkeypatch.setattr(dialogs.shutil, "which", lambda tool: "/usr/bin/zenity" if tool == "zenity" else None)
    assert dialogs.native_available("linux")


def test_shortcuts_say_cmd_on_macos_and_ctrl_elsewhere():
    save = next(binding for binding in BINDINGS if binding.name == "save_scene")
    assert (save.shown("Cmd"), save.shown("Ctrl")) == ("Cmd+S", "Ctrl+S")
    help_key = next(binding for binding in BINDINGS if binding.name == "help")
    assert help_key.shown("Cmd") == "F1"


def test_cmd_on_macos_counts_as_ctrl():
    """moderngl-window's pyglet backend keeps shift (1), ctrl (2), alt (4) of
    pyglet's modifiers; Cmd is pyglet's MOD_COMMAND, 64."""
    modifiers = SimpleNamespace(shift=False, ctrl=False, alt=False)

    def handle(mods):  # moderngl_window.context.pyglet.window.Window._handle_modifiers
        modifiers.shift, modifiers.ctrl, modifiers.alt = mods & 1 == 1, mods & 2 == 2, mods & 4 == 4
    wnd = SimpleNamespace(_handle_modifiers=handle, _modifiers=modifiers)
    command_as_ctrl(wnd)
    wnd._handle_modifiers(64)
    keys = SimpleNamespace(S=83)
    assert modifiers.ctrl and key_command(keys, 83, modifiers) == "save_scene"
    wnd._handle_modifiers(0)
    assert not modifiers.ctrl and key_command(keys, 83, modifiers) is None


def test_only_x11_systems_need_a_display():
    assert needs_a_display("linux") and needs_a_display("freebsd14")
    assert not needs_a_display("win32") and not needs_a_display("darwin")
