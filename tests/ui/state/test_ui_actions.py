"""Requests carried out (app.ui.state.actions) with a stand-in for the window's GL
side: opening files by their content, saving without overwriting unasked,
bad files leaving the state as it was, presets round-tripping through the
GUI's own buttons and file chooser."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from app.scene.io import save_scene
from app.scene.model import Material, MeshSpec, Scene
from app.scene.png import write_png
from app.ui.state.actions import apply_mesh_change, preset_choices, run_requests
from app.ui.window.dialogs import in_window_dialog, relisted
from app.ui.panels.dialogs import confirm_panel, path_dialog_panel
from app.ui.panels.material import material_panel
from app.ui.files.settings import Settings
from app.ui.state.ui_state import CANCEL_LOAD, LOAD_PRESET, OPEN, OPEN_MESH, SAVE_SCENE, SCREENSHOT, LoadProgress, MeshInfo, Request, UiState
from ui_support import ScriptedWidgets

CUBE_OBJ = """v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1
f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"""


class FakeHost:
    """The window's side without a window: meshes loaded on the CPU only."""

    def __init__(self):
        self.shots = []

    def mesh_info(self, spec):
        from app.mesh.load import load_mesh
        data = load_mesh(spec.source, spec.normalize, spec.crease_angle_deg).data
        return MeshInfo(spec.source, data.triangle_count, data.vertex_count, data.normals_from_file)

    def show_mesh(self, state, spec, finish):
        return finish(state, self.mesh_info(spec))

    def cancel_loading(self):
        return None

    def mesh_sphere(self, state):
        return (0.0, 0.0, 0.0), 1.0

    def view_aspect(self):
        return 4 / 3

    def screenshot(self, state, path, include_ui):
        write_png(path, np.zeros((4, 4, 3), np.uint8), state.scene)
        self.shots.append(Path(path))

    def choose(self, state, purpose):
        return state.with_(dialog=in_window_dialog(state, purpose))


class LoadingHost(FakeHost):
    """Loads every mesh "off the UI thread": nothing is shown until `complete`."""

    def __init__(self):
        super().__init__()
        self.pending = None  # (spec, finish)

    def show_mesh(self, state, spec, finish):
        self.pending = (spec, finish)
        return state.with_(loading=LoadProgress(spec.source, None, 1, 3, "reading", 0.0))

    def cancel_loading(self):
        spec, self.pending = (self.pending or (None, None))[0], None
        return spec

    def complete(self, state):
        spec, finish = self.pending
        self.pending = None
        return finish(state.with_(loading=None), self.mesh_info(spec))


@pytest.fixture
def home(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    return tmp_path


@pytest.fixture
def state(home):
    return UiState(scene=Scene(), settings=Settings(screenshot_dir=str(home / "shots")),
                   presets=preset_choices())


def run(state, *requests):
    for kind, path in requests:
        state = state.ask(kind, str(path))
    return run_requests(state, FakeHost())


def test_open_by_content_mesh_scene_preset(state, home):
    obj = home / "cube.obj"
    obj.write_text(CUBE_OBJ)
    new = run(state, (OPEN, obj))
    assert new.scene.mesh.source == str(obj) and new.mesh.triangles == 12 and not new.status.error
    assert new.settings.recent[0] == str(obj)
    scene_file = home / "s.json"
    save_scene(Scene(shading="flat"), scene_file)
    new = run(new, (OPEN, scene_file))
    assert new.scene.shading == "flat" and new.scene_path == str(scene_file)
    preset = home / "p.json"
    preset.write_text(json.dumps({"ambient": [0, 0, 0], "diffuse": [1, 0, 0], "specular": [0, 0, 0],
                                  "shininess": 5}))
    new = run(new, (OPEN, preset))
    assert new.scene.material.diffuse == (1, 0, 0) and new.scene.shading == "flat"


def test_open_our_png_loads_its_scene_but_never_saves_over_it(state, home):
    png = home / "shot.png"
    write_png(png, np.zeros((2, 2, 3), np.uint8), Scene(shading="gouraud"))
    new = run(state.with_(scene_path=str(home / "old.json"), scene_path_confirmed=True), (OPEN, png))
    assert new.scene.shading == "gouraud" and new.scene_path is None and not new.status.error


@pytest.mark.parametrize("name, content", [
    ("bad.obj", "v 0 0 nan\nf 1 1 1\n"),
    ("bad.json", "{\"lights\": []}"),
    ("notjson.json", "{oops"),
    ("picture.png", "not a png"),
    ("model.xyz", "?"),
    ("missing.obj", None),
])
def test_bad_file_reports_and_changes_nothing(state, home, name, content):
    path = home / name
    if content is not None:
        path.write_text(content)
    new = run(state, (OPEN, path))
    assert new.status.error and new.status.text
    assert new.scene == state.scene and new.settings == state.settings


def test_bad_mesh_from_a_panel_is_undone(state):
    after = state.with_(scene=state.scene.with_(mesh=MeshSpec(source="builtin:nonsense")))
    new = apply_mesh_change(state, after, FakeHost())
    assert new.scene.mesh == state.scene.mesh and new.status.error and "nonsense" in new.status.text


def test_old_mesh_shown_while_loading(state, home):
    """A mesh still loading leaves the old one shown until it is ready."""
    obj = home / "cube.obj"
    obj.write_text(CUBE_OBJ)
    host = LoadingHost()
    waiting = run_requests(state.ask(OPEN_MESH, str(obj)), host)
    assert waiting.scene == state.scene and waiting.loading is not None
    assert waiting.settings.recent == ()  # listed once it is shown, not before
    edited = waiting.with_(scene=waiting.scene.with_(shading="flat"))  # the user goes on meanwhile
    shown = host.complete(edited)
    assert shown.scene.mesh.source == str(obj) and shown.mesh.triangles == 12 and shown.loading is None
    assert shown.scene.shading == "flat" and shown.settings.recent == (str(obj),)


def test_a_panels_mesh_change_waits_for_the_load(state):
    host = LoadingHost()
    after = state.with_(scene=state.scene.with_(mesh=MeshSpec(source="builtin:cube")))
    waiting = apply_mesh_change(state, after, host)
    assert waiting.scene.mesh == state.scene.mesh and waiting.loading is not None
    assert host.complete(waiting).scene.mesh.source == "builtin:cube"


def test_opening_a_scene_waits_for_its_mesh_then_takes_it_whole(state, home):
    scene_file = home / "s.json"
    save_scene(Scene(shading="gouraud", mesh=MeshSpec(source="builtin:torus")), scene_file)
    host = LoadingHost()
    waiting = run_requests(state.ask(OPEN, str(scene_file)), host)
    assert waiting.scene == state.scene and waiting.scene_path is None
    shown = host.complete(waiting)
    assert shown.scene.shading == "gouraud" and shown.scene.mesh.source == "builtin:torus"
    assert shown.scene_path == str(scene_file)


def test_cancelling_a_load_keeps_everything_and_says_so(state, home):
    obj = home / "cube.obj"
    obj.write_text(CUBE_OBJ)
    host = LoadingHost()
    waiting = run_requests(state.ask(OPEN_MESH, str(obj)), host)
    stopped = run_requests(waiting.ask(CANCEL_LOAD), host)
    assert host.pending is None and stopped.loading is None and stopped.scene == state.scene
    assert "cube.obj" in stopped.status.text and not stopped.status.error
    assert run_requests(stopped.ask(CANCEL_LOAD), host).status == stopped.status  # nothing to stop


def test_save_scene_asks_before_replacing(state, home):
    target = home / "scene.json"
    new = run(state, (SAVE_SCENE, target))
    assert target.exists() and new.scene_path == str(target) and new.confirm is None
    before = target.read_bytes()
    changed = new.with_(scene=new.scene.with_(shading="gouraud"))
    asked = run(changed.with_(scene_path_confirmed=False), (SAVE_SCENE, target))
    assert asked.confirm is not None and target.read_bytes() == before
    cancelled = confirm_panel(asked, ScriptedWidgets(clicks={"Cancel##confirm"}))
    assert cancelled.confirm is None and not cancelled.requests and target.read_bytes() == before
    replaced = run_requests(confirm_panel(asked, ScriptedWidgets(clicks={"Replace"})), FakeHost())
    assert json.loads(target.read_text())["shading"] == "gouraud" and replaced.confirm is None


def test_screenshot_goes_to_a_new_name_in_the_chosen_folder(state, home):
    first = run(state, (SCREENSHOT, ""))
    second = run(first, (SCREENSHOT, ""))
    shots = sorted((home / "shots").glob("*.png"))
    assert len(shots) == 2 and not second.status.error


def test_in_window_chooser_lists_folders_and_files(state, home):
    (home / "sub").mkdir()
    (home / "a.obj").write_text(CUBE_OBJ)
    (home / "notes.txt").write_text("x")
    dialog = in_window_dialog(state.with_(settings=Settings(recent=(str(home / "a.obj"),))), "open_mesh")
    assert [(e.name, e.is_dir) for e in dialog.entries] == [("sub", True), ("a.obj", False)]
    picked = path_dialog_panel(state.with_(dialog=dialog), ScriptedWidgets(clicks={"a.obj##entry"}))
    assert picked.dialog.name == "a.obj"
    opened = path_dialog_panel(picked, ScriptedWidgets(clicks={"Open"}))
    assert opened.dialog is None and opened.requests[-1].path == str(home / "a.obj")


@pytest.mark.parametrize("purpose", [OPEN, SAVE_SCENE])
def test_in_window_chooser_gives_the_name_field_the_keyboard(state, home, purpose):
    """Typing goes to the name at once: focus is asked for right before that field."""
    ui = ScriptedWidgets()
    path_dialog_panel(state.with_(dialog=in_window_dialog(state, purpose)), ui)
    at = ui.seen.index("File name or path")
    assert ui.seen[at - 1] == "focus on appearing"


def chooser_frames(state, *clicks):
    """One frame of the in-window chooser per click, the folder re-listed after each (as the window does)."""
    for click in clicks:
        state = path_dialog_panel(state, ScriptedWidgets(clicks={click}))
        state = state.with_(dialog=relisted(state.dialog)) if state.dialog else state
    return state


def test_a_double_click_enters_a_folder_once_and_chooses_a_file(state, home):
    """Its first click acts (a folder entered, a file picked); its second click
    lands on the listing the first one made: on a folder's it does nothing, on
    the file the first click picked it opens that file."""
    (home / "sub" / "inner").mkdir(parents=True)
    (home / "sub" / "files").mkdir()
    (home / "sub" / "files" / "a.obj").write_text(CUBE_OBJ)
    start = state.with_(settings=Settings(recent=(str(home / "sub" / "inner" / "x.obj"),)))
    chooser = start.with_(dialog=in_window_dialog(start, "open_mesh"))
    up = chooser_frames(chooser, "../", "double:../")
    assert up.dialog.folder == str(home / "sub"), "a double click on ../ went up twice"
    entered = chooser_frames(up, "files/##entry", "double:a.obj##entry")  # a.obj: under the pointer now
    assert entered.dialog.folder == str(home / "sub" / "files") and entered.dialog.name == ""
    assert entered.requests == ()
    opened = chooser_frames(entered, "a.obj##entry", "double:a.obj##entry")
    assert opened.dialog is None and opened.requests[-1] == Request(OPEN_MESH, str(home / "sub" / "files" / "a.obj"))


def preset_combo(state) -> tuple[str, list[str]]:
    """What the Material panel's Preset combo shows, and the names it lists."""
    ui = ScriptedWidgets()
    material_panel(state, ui)
    return ui.combos["Preset"]


def write_preset(path, name, ambient, diffuse, specular, shininess):
    path.write_text(json.dumps({"name": name, "ambient": ambient, "diffuse": diffuse, "specular": specular,
                                "shininess": shininess}))
    return path


def test_file_preset_name_survives_restart(home):
    """A preset loaded from a file shows its name also after a restart."""
    from app.ui.files.paths import session_path
    from app.ui.window.main import initial_state

    state, _ = initial_state(None, None, None)  # as the window starts
    redish = write_preset(home / "redish.json", "redish", [0.2, 0, 0], [0.8, 0.1, 0.1], [0.5, 0.5, 0.5], 20)
    for kind in (LOAD_PRESET, OPEN):  # Material -> Load preset..., and Ctrl+O or a drop
        loaded = run(state, (kind, redish))
        assert loaded.status.text == "Material: redish" and loaded.scene.material.name == "redish"
        shown, listed = preset_combo(loaded)
        assert shown == "redish", f"{kind}: the combo shows {shown!r} for a preset nobody edited"
        assert listed[0] == "redish" and "emerald" in listed  # offered while it is the material
    session_path().parent.mkdir(parents=True, exist_ok=True)
    save_scene(loaded.scene, session_path())  # what the session keeps on exit
    restarted, _ = initial_state(None, None, None)
    assert restarted.scene.material == loaded.scene.material
    assert preset_combo(restarted)[0] == "redish", "after a restart"
    edited = material_panel(restarted, ScriptedWidgets({"Shininess α": 3.0}))
    assert preset_combo(edited)[0] == "(edited)", "an edit drops the preset's name"


def test_preset_name_only_with_its_values(home):
    """A copy of the listed gold is gold; another "gold" differs from the
    preset the name stands for in the list: "(edited)", and picking gold in
    the list gives the listed one."""
    from app.scene.materials import load_preset
    from app.ui.window.main import initial_state

    state, _ = initial_state(None, None, None)
    gold = load_preset("gold")
    same = write_preset(home / "copy.json", "gold", list(gold.ambient), list(gold.diffuse), list(gold.specular),
                        gold.shininess)
    assert preset_combo(run(state, (LOAD_PRESET, same)))[0] == "gold"
    other = run(state, (LOAD_PRESET, write_preset(home / "gold.json", "gold", [0, 0, 0], [1, 1, 0], [0, 0, 0], 5)))
    shown, listed = preset_combo(other)
    assert shown == "(edited)" and listed.count("gold") == 1
    picked = run_requests(material_panel(other, ScriptedWidgets({"Preset": "gold"})), FakeHost())
    assert picked.scene.material == gold and preset_combo(picked)[0] == "gold"


def test_preset_round_trip_through_the_gui(state, home):
    """Save preset... -> chooser -> Save writes the user's preset; after an
    edit, picking it in the preset list brings the material back."""
    gold = Material((0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648),
                    (0.628281, 0.555802, 0.366065), 51.2, "gold")
    state = state.with_(scene=state.scene.with_(material=gold))
    state = run_requests(material_panel(state, ScriptedWidgets(clicks={"Save preset..."})), FakeHost())
    assert state.dialog is not None and state.dialog.folder == str(home / "config/lighting-explorer/presets")
    state = path_dialog_panel(state, ScriptedWidgets({"File name or path": "my gold"}, clicks={"Save"}))
    state = run_requests(state, FakeHost())
    saved = home / "config/lighting-explorer/presets/my gold.json"
    assert saved.exists() and ("my gold", str(saved)) in state.presets
    edited = material_panel(state, ScriptedWidgets({"Shininess α": 3.0}))
    assert edited.scene.material.shininess == 3.0
    picked = run_requests(material_panel(edited, ScriptedWidgets({"Preset": "my gold"})), FakeHost())
    assert picked.scene.material == Material(gold.ambient, gold.diffuse, gold.specular, 51.2, "my gold")
    again = run_requests(material_panel(picked, ScriptedWidgets(clicks={"Save preset..."})), FakeHost())
    again = run_requests(path_dialog_panel(again, ScriptedWidgets(clicks={"Save"})), FakeHost())
    assert again.confirm is not None, "saving over the existing preset must ask first"


def test_every_corrupt_start_up_file_reaches_the_user(home):
    """Four corrupt start-up files: the status line counts 4, the Messages
    window holds one message naming each, and each file is set aside."""
    from app.ui.window.main import initial_state

    folder = home / "config" / "lighting-explorer"
    (folder / "presets").mkdir(parents=True)
    names = ("session.json", "settings.json", "shader-lab.glsl", "presets/mine.json")
    for name in names:
        (folder / name).write_bytes(b"\xff\xfe not UTF-8")
    state, _ = initial_state(None, None, None)
    assert state.status.error and state.status.text.startswith("4 start-up files")
    problems = [m.text for m in state.messages if m.error]
    assert len(problems) == 4
    for name in names:
        stem = name.split("/")[-1]
        assert sum(stem + ".corrupt-" in text for text in problems) == 1, (stem, problems)
        assert not (folder / name).exists() and list((folder / name).parent.glob(stem + ".corrupt-*"))
