"""Panels as functions: a state and a scripted edit give the expected new
state (no window, no GL). Presets round-trip through the GUI's own save and
load path: the button, the in-window file chooser, the request."""
from __future__ import annotations

import math
from dataclasses import replace

import pytest

from app.scene.model import Light, Scene
from app.ui.panels.screenshot import capture_panel
from app.ui.panels.lights import light_panel
from app.ui.panels.material import material_panel
from app.ui.panels.mesh import mesh_panel
from app.ui.panels.shading import shading_panel
from app.ui.panels.view import view_panel
from app.ui.files.settings import Settings
from app.ui.state.ui_state import CHOOSE, LOAD_PRESET, SAVE_PRESET, SCREENSHOT, UiState
from ui_support import ScriptedWidgets, Track

PANELS = (shading_panel, material_panel, light_panel, mesh_panel, view_panel, capture_panel)


def base_state(**scene_changes) -> UiState:
    presets = (("emerald", "/p/emerald.json"), ("gold", "/p/gold.json"))
    return UiState(scene=Scene().with_(**scene_changes), settings=Settings(screenshot_dir="/tmp/shots"),
                   presets=presets)


def edit(panel, state, edits=None, clicks=()):
    ui = ScriptedWidgets(edits, clicks)
    return panel(state, ui), ui


@pytest.mark.parametrize("panel", PANELS)
def test_untouched_panel_returns_the_same_state(panel):
    state = base_state()
    new, ui = edit(panel, state)
    assert new == state
    assert ui.seen, "the panel drew nothing"


def test_shading_radio_switches_mode():
    new, _ = edit(shading_panel, base_state(), {"shading": "Gouraud"})
    assert new.scene.shading == "gouraud"
    new, _ = edit(shading_panel, new, {"Two-sided lighting": False})
    assert new.scene.two_sided is False and new.scene.shading == "gouraud"


def test_colour_edit_drops_preset_name():
    """Material colour editor sets the term and drops the preset name."""
    new, _ = edit(material_panel, base_state(), {"Diffuse kd##material.diffuse": (0.5, 0.25, 0.0)})
    assert new.scene.material.diffuse == (0.5, 0.25, 0.0)
    assert new.scene.material.name is None
    assert new.scene.material.specular == Scene().material.specular


def test_material_strength_scales_keeping_hue_even_through_zero():
    state = base_state()
    kd = state.scene.material.diffuse
    half, _ = edit(material_panel, state, {"strength##material.diffuse": max(kd) / 2})
    assert half.scene.material.diffuse == pytest.approx(tuple(c / 2 for c in kd))
    black, _ = edit(material_panel, half, {"strength##material.diffuse": 0.0})
    assert black.scene.material.diffuse == (0.0, 0.0, 0.0)
    back, _ = edit(material_panel, black, {"strength##material.diffuse": max(kd)})
    assert back.scene.material.diffuse == pytest.approx(kd)


def shininess_at(track: float) -> float:
    return material_panel(base_state(), ScriptedWidgets({"Shininess α": Track(track)})).scene.material.shininess


def test_shininess_slider_is_logarithmic_and_reaches_past_1000():
    assert shininess_at(1.0) > 1000.0                     # the right end: a pin-point highlight
    assert 1.0 < shininess_at(0.5) < 50.0                 # half way is ~14, not 1024: logarithmic
    assert shininess_at(0.25) < shininess_at(0.5) / 5.0   # equal steps multiply
    typed = material_panel(base_state(), ScriptedWidgets({"Shininess α": 5000.0}))
    assert typed.scene.material.shininess == 5000.0      # ctrl+click typing goes past the end


def test_preset_picker_and_buttons_queue_requests():
    new, _ = edit(material_panel, base_state(), {"Preset": "gold"})
    assert [(r.kind, r.path) for r in new.requests] == [(LOAD_PRESET, "/p/gold.json")]
    new, _ = edit(material_panel, base_state(), clicks={"Save preset...", "Load preset..."})
    assert [(r.kind, r.path) for r in new.requests] == [(CHOOSE, LOAD_PRESET), (CHOOSE, SAVE_PRESET)]


def test_light_switched_to_spot():
    """Light switched to spot with cone and exponent beyond 128."""
    edits = {"Type##light0": "spot", "Cone δ##light0": 12.5, "Spot exponent##light0": 300.0}
    new, _ = edit(light_panel, base_state(), edits)
    light = new.scene.lights[0]
    assert (light.type, light.cutoff_deg, light.exponent) == ("spot", 12.5, 300.0)


def test_no_cone_means_180_and_unticking_restores_a_cone():
    spot = base_state(lights=(Light(type="spot", cutoff_deg=20.0),))
    new, _ = edit(light_panel, spot, {"No cone (δ = 180°)##light0": True})
    assert new.scene.lights[0].cutoff_deg == 180.0
    back, _ = edit(light_panel, new, {"No cone (δ = 180°)##light0": False})
    assert 0.0 < back.scene.lights[0].cutoff_deg <= 90.0


def test_light_edits_never_make_an_invalid_light():
    state = base_state(lights=(Light(type="spot"),))
    zero = {"Constant a##light0": 0.0, "Linear b##light0": 0.0, "Quadratic c##light0": 0.0,
            "Direction##light0": (0.0, 0.0, 0.0)}
    new, _ = edit(light_panel, state, zero)
    assert new.scene.lights[0] == state.scene.lights[0]


def test_light_colours_position_and_headlight():
    edits = {"Diffuse Ld##light0.diffuse": (2.0, 1.0, 0.5), "Position##light0": (0.0, 3.0, 1.0),
             "Space##light0": "camera (headlight)"}
    new, _ = edit(light_panel, base_state(), edits)
    light = new.scene.lights[0]
    assert light.diffuse == (2.0, 1.0, 0.5)  # light colours may exceed 1
    assert light.position == (0.0, 3.0, 1.0) and light.space == "camera"


def test_add_select_and_remove_lights_up_to_eight():
    state = base_state()
    for count in range(2, 9):
        state, _ = edit(light_panel, state, clicks={"Add light"})
        assert len(state.scene.lights) == count and state.selected_light == count - 1
    state, ui = edit(light_panel, state, clicks={"Add light"})
    assert len(state.scene.lights) == 8 and "Add light" not in ui.seen
    state, _ = edit(light_panel, state, clicks={"2: point##light1"})
    assert state.selected_light == 1
    state, _ = edit(light_panel, state, {"Diffuse Ld##light1.diffuse": (0.0, 0.0, 1.0)})
    assert state.scene.lights[1].diffuse == (0.0, 0.0, 1.0) and state.scene.lights[0].diffuse == (1, 1, 1)
    state, _ = edit(light_panel, state, clicks={"Remove light"})
    assert len(state.scene.lights) == 7 and state.selected_light == 1
    assert all(l.diffuse == (1.0, 1.0, 1.0) for l in state.scene.lights)


def test_aim_at_target_points_a_spot_at_the_camera_target():
    state = base_state(lights=(Light(type="spot", position=(0.0, 4.0, 0.0)),))
    new, _ = edit(light_panel, state, clicks={"Aim at target##light0"})
    assert new.scene.lights[0].direction == pytest.approx((0.0, -1.0, 0.0))


def test_mesh_builtins_and_sliders_applied_on_release():
    new, _ = edit(mesh_panel, base_state(), {"Built-in": "icosphere"})
    assert new.scene.mesh.source == "builtin:icosphere:4"
    new, _ = edit(mesh_panel, new, {"Subdivision": 7})
    assert new.scene.mesh.source == "builtin:icosphere:7"
    new, _ = edit(mesh_panel, new, {"Crease angle": 30.0, "Normalise (centre, radius 1)": False})
    assert (new.scene.mesh.crease_angle_deg, new.scene.mesh.normalize) == (30.0, False)
    new, _ = edit(mesh_panel, new, clicks={"Open mesh..."})
    assert new.requests[-1].path == "open_mesh"


@pytest.mark.parametrize("source, origin", [
    ("builtin:teapot", "from its Bezier patches"), ("builtin:icosphere:4", "from the sphere"),
    ("builtin:torus", "from the torus surface"), ("builtin:plane", "of the plane (+z)"),
    ("builtin:cube", "of each side (sharp edges)"), ("/m/bunny.obj", "from the file")])
def test_mesh_facts_say_where_the_normals_come_from(source, origin):
    """A built-in has no file: its normals are its surface's."""
    from app.ui.state.ui_state import MeshInfo
    state = base_state().with_(mesh=MeshInfo(source, 100, 60, True))
    _, ui = edit(mesh_panel, state)
    facts = [seen[1] for seen in ui.seen if isinstance(seen, tuple) and "triangles" in str(seen[1])]
    assert facts == [f"100 triangles, 60 vertices; normals {origin}"]


def test_slider_drag_is_held_as_a_draft_until_release():
    from app.ui.panels.mesh import released_slider

    class Dragging(ScriptedWidgets):
        def committed(self):
            return False

    state = base_state()
    state, value = released_slider(state, Dragging({"Crease angle": 40.0}), "crease", "Crease angle",
                                   180.0, 0.0, 180.0, "%.0f")
    assert value is None and state.draft("crease", 180.0) == 40.0 and state.scene == Scene()
    state, value = released_slider(state, ScriptedWidgets({"Crease angle": 40.0}), "crease",
                                   "Crease angle", 180.0, 0.0, 180.0, "%.0f")
    assert value == 40.0 and state.drafts == ()


def test_view_panel_msaa_background_fov_and_camera_buttons():
    edits = {"MSAA": "4x", "Background": (0.5, 0.5, 1.5), "Field of view": 60.0,
             "Show light markers": False}
    new, _ = edit(view_panel, base_state(), edits, clicks={"Reset camera (R)", "Frame mesh (F)"})
    assert new.settings.msaa_samples == 4 and not new.settings.show_light
    assert new.scene.background == (0.5, 0.5, 1.0) and new.scene.camera.fov_y_deg == 60.0
    assert [r.kind for r in new.requests] == ["reset_camera", "frame_mesh"]


def test_screenshot_panel_size_choice_and_buttons():
    new, _ = edit(capture_panel, base_state(), {"size": "Custom", "Width x height": (640, 99999)})
    assert new.settings.screenshot_size == (640, 16384)
    new, _ = edit(capture_panel, new, {"size": "3D view size"}, clicks={"Screenshot (F12)", "Whole window"})
    assert new.settings.screenshot_size is None
    assert [(r.kind, r.include_ui) for r in new.requests] == [(SCREENSHOT, False), (SCREENSHOT, True)]


def test_panels_keep_float32_noise_out_of_the_scene():
    """A widget that hands back float32-rounded values it did not change must
    not alter the scene (the real ImguiWidgets return the input then)."""
    state = base_state()
    assert math.isclose(state.scene.material.shininess, 76.8)
    new, _ = edit(material_panel, state, {"Shininess α": 76.8})
    assert new.scene == state.scene and replace(new, requests=()) == state


def test_messages_window_lists_and_closes():
    """Messages window lists every message and its close button hides it."""
    from app.ui.panels.messages import TITLE, messages_window
    from app.ui.layout import Layout

    layout = Layout(1280.0, 720.0, 20.0, 22.0)
    state = UiState(scene=Scene(), show_messages=True).report("Opened a.json").report("b.json: not JSON", True)
    ui = ScriptedWidgets()
    assert messages_window(state, ui, layout) == state
    assert [entry for entry in ui.seen if entry[0] == "text"] == [
        ("text", "Opened a.json", False), ("text", "b.json: not JSON", True)]
    empty = ScriptedWidgets()
    messages_window(UiState(scene=Scene(), show_messages=True), empty, layout)
    assert ("text", "(no messages yet)", False) in empty.seen
    closed = messages_window(state, ScriptedWidgets(clicks={"close:" + TITLE}), layout)
    assert not closed.show_messages and closed.messages == state.messages
    hidden = ScriptedWidgets()
    assert messages_window(state.with_(show_messages=False), hidden, layout).show_messages is False
    assert hidden.seen == []
