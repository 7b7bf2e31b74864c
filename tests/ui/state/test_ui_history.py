"""Undo and redo as plain data (app.ui.state.history): which steps are kept,
what each is called, and the commands and the Edit menu that walk them. No
window: the window test is in tests/ui/window/test_ui_window_issue21.py."""
from __future__ import annotations

from dataclasses import replace

from app.scene.lighting import switch_to_opengl1
from app.scene.model import Light, Scene
from app.ui.panels.menu import menu_panel
from app.ui.state.commands import run_command
from app.ui.state.history import History, change_label, recorded, redone, shown_scene, undone
from app.ui.state.keys import key_of
from app.ui.state.ui_state import UiState
from ui_support import ScriptedWidgets


def with_light(scene: Scene, **changes) -> Scene:
    return scene.with_(lights=(replace(scene.lights[0], **changes), *scene.lights[1:]))


def test_each_change_is_named_as_its_panel_names_it():
    start = Scene()
    assert change_label(start, with_light(start, diffuse=(0.2, 0.2, 0.2))) == "Diffuse Ld"
    assert change_label(start, with_light(start, ambient=(0.0, 0.0, 0.0))) == "Ambient La"
    assert change_label(start, start.with_(lights=(*start.lights, Light()))) == "Add light"
    two = start.with_(lights=(*start.lights, Light()))
    assert change_label(two, start) == "Remove light"
    assert change_label(start, start.with_(shading="flat")) == "Shading"
    assert change_label(start, switch_to_opengl1(start)[0]) == "OpenGL 1.x"  # lighting and light ambients at once
    assert change_label(start, start.with_(material=replace(start.material, shininess=10.0))) == "Shininess α"
    ruby = replace(start.material, ambient=(0.17, 0.01, 0.01), diffuse=(0.6, 0.04, 0.04), name="ruby")
    assert change_label(start, start.with_(material=ruby)) == "Preset ruby"
    assert change_label(start, start.with_(mesh=replace(start.mesh, source="builtin:sphere"))) == "Mesh"
    assert change_label(start, start.with_(shading="flat", background=(0, 0, 0))) == "Scene"


def test_undo_redo_walk_and_new_change_drops_redo():
    a = Scene()
    b, c, d = a.with_(shading="flat"), a.with_(shading="gouraud"), a.with_(two_sided=False)
    history = recorded(recorded(recorded(History(), a), b), c)
    assert [s.scene for s in history.steps] == [a, b, c] and history.undo_label == "Shading"
    assert recorded(history, c) is history  # the scene shown already: no step
    back = undone(undone(history))
    assert shown_scene(back) == a and back.undo_label is None and back.redo_label == "Shading"
    assert undone(back) is back  # nothing before the start
    assert shown_scene(redone(back)) == b
    forked = recorded(redone(back), d)
    assert [s.scene for s in forked.steps] == [a, b, d] and forked.redo_label is None


def test_the_history_keeps_its_last_limit_steps():
    history, scenes = History(), [Scene().with_(background=(i / 1000, 0.0, 0.0)) for i in range(300)]
    for scene in scenes:
        history = recorded(history, scene, limit=200)
    assert len(history.steps) == 201 and history.steps[0].scene == scenes[99]
    for _ in range(250):
        history = undone(history)
    assert shown_scene(history) == scenes[99]  # 200 undos, then nothing more


def test_close_camera_ticks_are_one_step():
    a = Scene()
    eyes = [a.with_(camera=replace(a.camera, eye=(0.0, 0.0, 3.0 + i / 10))) for i in range(1, 4)]
    history = recorded(History(), a, 0.0)
    for i, scene in enumerate(eyes):
        history = recorded(history, scene, 10.0 + 0.2 * i)
    assert len(history.steps) == 2 and shown_scene(history) == eyes[-1]
    later = recorded(history, a.with_(camera=replace(a.camera, fov_y_deg=30.0)), 20.0)
    assert len(later.steps) == 3


def test_undo_restores_scene_and_clears_unsaved_mark():
    saved = Scene()
    state = UiState(scene=saved, saved_scene=saved).with_(history=recorded(History(), saved))
    edited = with_light(saved, diffuse=(0.2, 0.2, 0.2))
    state = state.with_(scene=edited)
    state = state.with_(history=recorded(state.history, state.scene))
    assert state.unsaved
    undone_state = run_command(state, "undo")
    assert undone_state.scene == saved and not undone_state.unsaved
    assert undone_state.status.text == "Undone: Diffuse Ld"
    redone_state = run_command(undone_state, "redo")
    assert redone_state.scene == edited and redone_state.unsaved
    assert run_command(redone_state, "redo").status.text == "Nothing to redo"


def test_undoing_added_light_keeps_a_valid_selection():
    one = Scene()
    two = one.with_(lights=(*one.lights, Light(position=(-2.0, 2.0, 2.0))))
    state = UiState(scene=two, selected_light=1).with_(history=recorded(recorded(History(), one), two))
    assert run_command(state, "undo").selected_light == 0


def test_edit_menu_names_the_next_undo_and_runs_it():
    a = Scene()
    b = with_light(a, diffuse=(0.2, 0.2, 0.2))
    state = UiState(scene=b).with_(history=recorded(recorded(History(), a), b))
    ui = ScriptedWidgets()
    menu_panel(state, ui)
    assert "Undo Diffuse Ld###undo" in ui.seen and ui.shortcuts["Undo Diffuse Ld###undo"] == key_of("undo")
    assert ("disabled", "Redo###redo") in ui.seen
    assert menu_panel(state, ScriptedWidgets(clicks={"Undo Diffuse Ld###undo"})).scene == a
