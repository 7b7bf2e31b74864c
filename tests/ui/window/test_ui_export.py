"""File → Export GLSL…: the chosen folder gets exactly the program the
export command writes, an existing export is replaced only after a yes, a
failure leaves the folder as it was (no half export, no staging left over),
and in the real window (pyglet under Xvfb, real X clicks from xdotool) the
menu item opens the folder chooser whose OK writes the files."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from app.export.glsl import load_scene_mesh, stage_sources
from app.scene.model import Material, Scene
from app.ui.panels.dialogs import confirm_panel
from app.ui.panels.menu import menu_panel
from app.ui.state.actions import run_requests
from app.ui.files.settings import Settings
from app.ui.state.ui_state import CHOOSE, EXPORT_GLSL, UiState
from ui_support import (ScriptedWidgets, close_explorer, frames, need_xdotool, open_explorer, window_test,  # noqa: F401
                        x_click, xvfb_display)

PROGRAM_FILES = ["README.txt", "mesh.frag", "mesh.vert"]


class ChooserHost:
    """Only what an export needs from the window: none of its GL."""

    def choose(self, state, purpose):
        from app.ui.window.dialogs import in_window_dialog
        return state.with_(dialog=in_window_dialog(state, purpose))


@pytest.fixture
def state(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    return UiState(scene=Scene(), settings=Settings(screenshot_dir=str(tmp_path / "shots")))


def export(state, folder):
    return run_requests(state.ask(EXPORT_GLSL, str(folder)), ChooserHost())


def listing(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def test_menu_item_asks_for_a_folder_chooser(state):
    asked = menu_panel(state, ScriptedWidgets(clicks={"Export GLSL..."}))
    assert [(r.kind, r.path) for r in asked.requests] == [(CHOOSE, EXPORT_GLSL)]
    chosen = run_requests(asked, ChooserHost())
    assert chosen.dialog.mode == "folder" and chosen.dialog.name == "glsl-phong"


@pytest.mark.parametrize("shading", ["phong", "flat"])
def test_export_writes_the_variants_program(state, tmp_path, shading):
    scene = state.scene.with_(shading=shading)
    done = export(state.with_(scene=scene), tmp_path / "out")
    expected = stage_sources(scene, load_scene_mesh(scene))
    assert listing(tmp_path / "out") == sorted([*expected, "README.txt"])
    for name, text in expected.items():
        assert (tmp_path / "out" / name).read_text() == text
    assert not done.status.error and str(tmp_path / "out") in done.status.text
    assert ("mesh.geom" in done.status.text) == (shading == "flat")


def test_existing_export_is_replaced_only_after_yes(state, tmp_path):
    folder = tmp_path / "out"
    export(state, folder)
    before = (folder / "mesh.frag").read_text()
    shinier = state.with_(scene=state.scene.with_(material=Material(shininess=5.0)))
    asked = export(shinier, folder)
    assert asked.confirm is not None and "mesh.frag" in asked.confirm.question
    assert (folder / "mesh.frag").read_text() == before
    cancelled = run_requests(confirm_panel(asked, ScriptedWidgets(clicks={"Cancel##confirm"})), ChooserHost())
    assert (folder / "mesh.frag").read_text() == before and cancelled.confirm is None
    replaced = run_requests(confirm_panel(asked, ScriptedWidgets(clicks={"Replace"})), ChooserHost())
    assert (folder / "mesh.frag").read_text() != before and not replaced.status.error


def test_a_failed_export_leaves_the_folder_as_it_was(state, tmp_path, monkeypatch):
    from app.export import folder as export_folder

    folder = tmp_path / "out"
    folder.mkdir()
    (folder / "notes.txt").write_text("mine")
    real_write, written = export_folder.write_new_file, []

    def disk_full_on_the_second(path, text, mode):  # the first file is whole, the second fails
        if written:
            raise OSError(28, "No space left on device", str(path))
        written.append(path)
        real_write(path, text, mode)
    monkeypatch.setattr(export_folder, "write_new_file", disk_full_on_the_second)
    failed = export(state, folder)
    assert written and failed.status.error and "No space left on device" in failed.status.text
    assert listing(folder) == ["notes.txt"] and failed.scene == state.scene


def test_phong_export_replaces_flat_stage(state, tmp_path):
    """A flat exports geometry stage goes with a phong export after yes."""
    folder = tmp_path / "out"
    export(state.with_(scene=state.scene.with_(shading="flat")), folder)
    (folder / "notes.txt").write_text("mine")
    asked = export(state, folder)
    assert asked.confirm is not None and "mesh.geom" in asked.confirm.question
    replaced = run_requests(confirm_panel(asked, ScriptedWidgets(clicks={"Replace"})), ChooserHost())
    assert not replaced.status.error and listing(folder) == sorted([*PROGRAM_FILES, "notes.txt"])


def test_a_file_in_the_way_is_one_red_line(state, tmp_path):
    blocker = tmp_path / "taken"
    blocker.write_text("x")
    failed = export(state, blocker)
    assert failed.status.error and "not a folder" in failed.status.text and blocker.read_text() == "x"


@window_test
def test_file_menu_exports_through_the_folder_chooser(tmp):
    need_xdotool()
    config = open_explorer()
    try:
        config.widgets.rects = {}
        frames(config, 2)
        x_click(config, config.widgets.rects["File"])
        x_click(config, config.widgets.rects["Export GLSL..."])
        dialog = config.state.dialog
        assert dialog is not None and dialog.purpose == EXPORT_GLSL and dialog.mode == "folder"
        config.state = config.state.with_(dialog=replace(dialog, folder=str(tmp)))  # typing a path is tested elsewhere
        frames(config, 3)
        x_click(config, config.widgets.rects["Choose this folder"])
        assert config.state.dialog is None
        assert listing(tmp / "glsl-phong") == PROGRAM_FILES
        assert "Exported GLSL" in config.state.status.text and not config.state.status.error
    finally:
        close_explorer(config)
