"""The window's logic without a window: orbit camera and light dragging,
layout, keys, the session and settings files, the light overlay's geometry
(numpy) and its draw plus the GPU timer on the shared EGL context."""
from __future__ import annotations

import json
import math
from types import SimpleNamespace

import numpy as np
import pytest

from app.model.transforms import view_matrix
from app.scene.io import scene_from_dict, scene_to_dict
from app.scene.model import Camera, Light, Scene
from app.ui.view import camera as orbit
from app.ui.layout import Layout
from app.ui.files.session import Autosaver, load_session
from app.ui.files.settings import MAX_RECENT, Settings, add_recent, load_settings, save_settings


def distance(camera):
    return float(np.linalg.norm(np.subtract(camera.eye, camera.target)))


def test_orbit_keeps_distance_and_target_and_turns_the_right_way():
    camera = Camera()
    right = orbit.orbit(camera, 100, 0)
    assert distance(right) == pytest.approx(3.0) and right.target == camera.target
    assert right.eye[0] < 0  # dragging right swings the eye left: the model turns right
    up = orbit.orbit(camera, 0, 50)
    assert up.eye[1] > 0  # dragging down looks from above


def test_orbit_pitch_stops_short_of_the_up_vector():
    camera = orbit.orbit(Camera(), 0, 10_000)
    scene_from_dict(scene_to_dict(Scene(camera=camera)))  # still a valid camera (up not parallel)
    offset = np.subtract(camera.eye, camera.target)
    pitch = math.degrees(math.asin(offset[1] / np.linalg.norm(offset)))
    assert pitch == pytest.approx(orbit.MAX_PITCH_DEG)


def test_pan_and_zoom_limits():
    """Pan moves eye and target together and zoom stays within near far."""
    panned = orbit.pan(Camera(), 10, 0, 600)
    assert panned.eye[0] < 0 and panned.target[0] == pytest.approx(panned.eye[0])
    assert distance(orbit.zoom(Camera(), 1)) == pytest.approx(3.0 * orbit.ZOOM_PER_STEP)
    assert distance(orbit.zoom(Camera(), 1000)) == pytest.approx(2 * Camera().near)
    assert distance(orbit.zoom(Camera(), -1000)) == pytest.approx(0.5 * Camera().far)


def test_reset_on_a_normalised_mesh_is_the_default_camera():
    reset = orbit.reset((0.0, 0.0, 0.0), 1.0)
    assert reset.eye == pytest.approx(Camera().eye) and reset.target == Camera().target
    framed = orbit.frame(Camera(), (10.0, 0.0, 0.0), 100.0)
    assert framed.target == (10.0, 0.0, 0.0) and distance(framed) > 100 and framed.far > distance(framed) + 100


def test_light_drag_stays_on_sphere():
    """Dragging a light moves it on a sphere and keeps a spot aimed."""
    camera = Camera()
    spot = Light(type="spot", position=(0.0, 0.0, 2.0), direction=(0.0, 0.0, -1.0))
    moved = orbit.drag_light(spot, camera, view_matrix(camera), 60, 0)
    assert np.linalg.norm(moved.position) == pytest.approx(2.0)
    assert moved.position[0] > 0  # drag right: the light goes right on screen
    aim = -np.asarray(moved.position) / np.linalg.norm(moved.position)
    assert np.asarray(moved.direction) == pytest.approx(aim)
    head = Light(space="camera", position=(0.0, 0.0, 0.0))
    moved = orbit.drag_light(head, camera, view_matrix(camera), 0, 45)
    pivot = np.array([0.0, 0.0, -3.0])  # the target seen from the eye
    assert np.linalg.norm(np.subtract(moved.position, pivot)) == pytest.approx(3.0)


def test_layout_puts_the_view_beside_the_panels():
    layout = Layout(1280, 720, 20, 22, scale=(1.0, 1.0))
    assert layout.view_rect == (380.0, 20, 900.0, 678)
    assert layout.viewport() == (380, 22, 900, 678)  # GL: origin bottom left
    assert layout.in_view(400, 100) and not layout.in_view(100, 100) and not layout.in_view(400, 710)
    hidpi = Layout(1280, 720, 20, 22, scale=(2.0, 2.0))
    assert hidpi.viewport() == (760, 44, 1800, 1356)


def test_keys_map_to_commands_only_with_the_right_modifiers():
    from app.ui.state.keys import key_command

    keys = SimpleNamespace(O=1, S=2, NUMBER_1=3, NUMBER_2=4, NUMBER_3=5, NUMPAD_1=6, NUMPAD_2=7,
                           NUMPAD_3=8, F12=9, R=10, F=11, F1=12)
    plain, ctrl = SimpleNamespace(ctrl=False), SimpleNamespace(ctrl=True)
    assert [key_command(keys, k, plain) for k in (3, 4, 5, 9, 10, 12)] == \
        ["flat", "gouraud", "phong", "screenshot", "reset_camera", "help"]
    assert key_command(keys, 1, ctrl) == "open" and key_command(keys, 2, ctrl) == "save_scene"
    assert key_command(keys, 1, plain) is None and key_command(keys, 3, ctrl) is None


def test_session_round_trip_and_corrupt_file_set_aside(tmp_path):
    path = tmp_path / "session.json"
    assert load_session(path) == (None, None)
    saver = Autosaver(path, interval_s=5.0)
    scene = Scene(shading="flat")
    assert saver.maybe_save(scene, now=100.0) is None and path.exists()
    assert load_session(path)[0] == scene
    mtime = path.stat().st_mtime_ns
    assert saver.maybe_save(Scene(shading="gouraud"), now=101.0) is None
    assert path.stat().st_mtime_ns == mtime  # not due yet
    saver.flush(Scene(shading="gouraud"))
    assert load_session(path)[0].shading == "gouraud"
    path.write_text('{"lights": [], "shading": 3')
    scene, message = load_session(path)
    assert scene is None and "set aside" in message and not path.exists()
    aside = list(tmp_path.glob("session.json.corrupt-*"))
    assert len(aside) == 1 and aside[0].read_text().startswith('{"lights"')


def test_session_write_failure_is_a_message_not_a_crash(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    saver = Autosaver(blocker / "session.json")
    assert "could not save" in saver.flush(Scene())


def test_settings_tolerate_bad_entries_and_keep_recent_short(tmp_path):
    path = tmp_path / "settings.json"
    settings = Settings(screenshot_dir=str(tmp_path))
    for i in range(MAX_RECENT + 3):
        settings = add_recent(settings, f"/f{i}.obj")
    settings = add_recent(settings, "/f5.obj")
    assert len(settings.recent) == MAX_RECENT and settings.recent[0] == "/f5.obj"
    save_settings(settings, path)
    assert load_settings(path) == settings
    path.write_text(json.dumps({"msaa_samples": 3, "recent": "nope", "show_light": False}))
    loaded = load_settings(path)
    assert loaded.msaa_samples == 0 and loaded.recent == () and loaded.show_light is False
    path.write_text("not json")
    assert load_settings(path) == Settings() and list(tmp_path.glob("settings.json.corrupt-*"))


def test_xdg_config_home_decides_the_folder(monkeypatch, tmp_path):
    from app.ui.files.paths import config_dir, session_path

    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path))
    assert session_path() == tmp_path / "lighting-explorer" / "session.json"
    monkeypatch.setenv("XDG_CONFIG_HOME", "relative/ignored")
    assert config_dir() == __import__("pathlib").Path.home() / ".config" / "lighting-explorer"


def test_overlay_shapes_for_each_light_type():
    from app.render.overlay import light_shapes

    lights = (Light(type="point"), Light(type="directional", direction=(0, -1, 0)),
              Light(type="spot", cutoff_deg=20.0), Light(type="spot", cutoff_deg=180.0))
    scene = Scene(lights=lights)
    shapes = light_shapes(scene, view_matrix(scene.camera))
    assert [(i, s) for i, s, _, _ in shapes] == [(0, "marker"), (1, "arrow"), (2, "marker"), (2, "cone"),
                                                  (3, "marker")]
    _, _, place, cone = shapes[3]
    assert cone == pytest.approx((math.sin(math.radians(20)), math.cos(math.radians(20))))
    eye_light = view_matrix(scene.camera) @ np.array([*lights[2].position, 1.0])
    assert place[:3, 3] == pytest.approx(eye_light[:3])
    _, _, arrow, _ = shapes[1]
    tip = arrow @ np.array([0.0, 0.0, -1.0, 1.0])  # the arrow ends at the target (eye space)
    assert tip[:3] == pytest.approx([0.0, 0.0, -3.0])


def test_soft_spot_shows_inner_rim():
    """As the World view does: the cone at δ and, for a soft edge, a rim at
    γ = δ − edge_deg on the same placement (the cone's rim vertices alone)."""
    from dataclasses import replace
    from app.render.overlay import RIM_SEGMENTS, RIM_VERTICES, SHAPES, light_shapes

    soft = Light(type="spot", cutoff_deg=30.0, edge_deg=8.0)
    scene = Scene(lights=(soft, replace(soft, edge_deg=0.0)))
    shapes = light_shapes(scene, view_matrix(scene.camera))
    assert [(i, s) for i, s, _, _ in shapes] == [(0, "marker"), (0, "cone"), (0, "rim"), (1, "marker"), (1, "cone")]
    (_, _, cone_place, cone), (_, _, rim_place, rim) = shapes[1], shapes[2]
    assert rim == pytest.approx((math.sin(math.radians(22.0)), math.cos(math.radians(22.0))))
    assert cone == pytest.approx((math.sin(math.radians(30.0)), math.cos(math.radians(30.0))))
    assert np.array_equal(rim_place, cone_place)
    assert RIM_VERTICES == 2 * RIM_SEGMENTS and np.all(SHAPES["cone"][:RIM_VERTICES, 2] == 1.0)  # no spoke


def test_the_inner_rim_is_drawn_inside_the_cone(gl_context):
    from dataclasses import replace
    from app.render.frame import FrameMatrices
    from app.render.overlay import LightOverlay
    from app.render.renderer import Renderer
    from app.render.targets import OffscreenTarget

    hard = Light(type="spot", position=(0.0, 3.0, 0.0), direction=(0.0, -1.0, 0.0), cutoff_deg=30.0)
    renderer, target = Renderer(gl_context), OffscreenTarget(gl_context, 160, 120)
    overlay = LightOverlay(gl_context, renderer.programs)
    try:
        pictures = []
        for light in (hard, replace(hard, edge_deg=10.0)):
            scene = Scene(lights=(light,))
            renderer.draw(scene, target.framebuffer, target.viewport)
            matrices = FrameMatrices.of(scene, renderer.prepared_mesh(scene.mesh), 160, 120)
            overlay.draw(scene, matrices, target.framebuffer, target.viewport, selected=0)
            pictures.append(target.read())
    finally:
        overlay.release(), renderer.release(), target.release()
    from app.render.overlay import EDGE_COLOUR, SELECTED_COLOUR
    cone = [(p == np.round(np.array(SELECTED_COLOUR) * 255)).all(axis=2) for p in pictures]
    rim = [(p == np.round(np.array(EDGE_COLOUR) * 255)).all(axis=2) for p in pictures]
    assert rim[0].sum() == 0 and rim[1].sum() > 40         # the rim, in the edge's colour, only when soft
    assert cone[0].sum() > 100 and (cone[1] | rim[1])[cone[0]].mean() > 0.95  # the cone as it was
    gl_context.enable_only(0)


def test_overlay_draws_the_cone_edge_and_timer_reports(gl_context):
    from app.render.frame import FrameMatrices
    from app.render.overlay import LightOverlay
    from app.render.renderer import Renderer
    from app.render.targets import OffscreenTarget
    from app.ui.view.gpu_timer import GpuTimer

    spot = Light(type="spot", position=(0.0, 3.0, 0.0), direction=(0.0, -1.0, 0.0), cutoff_deg=30.0)
    scene = Scene(lights=(spot,))
    renderer, target = Renderer(gl_context), OffscreenTarget(gl_context, 160, 120)
    overlay, timer = LightOverlay(gl_context, renderer.programs), GpuTimer(gl_context)
    try:
        renderer.draw(scene, target.framebuffer, target.viewport)
        plain = target.read()
        matrices = FrameMatrices.of(scene, renderer.prepared_mesh(scene.mesh), 160, 120)
        for _ in range(4):
            with timer.span("scene"):
                renderer.draw(scene, target.framebuffer, target.viewport)
                overlay.draw(scene, matrices, target.framebuffer, target.viewport, selected=0)
            timer.end_frame()
        marked = target.read()
    finally:
        overlay.release(), renderer.release(), target.release()
    changed = np.any(marked != plain, axis=2)
    assert changed.sum() > 100, "no marker or cone drawn"
    assert (marked[changed] == np.round(np.array([1.0, 0.85, 0.2]) * 255)).all(axis=1).mean() > 0.9
    assert timer.ms("scene") is not None and timer.ms("scene") >= 0.0
    gl_context.enable_only(0)


def test_partial_redraw_writes_two_boxes():
    """Partial redraw writes the last and new drawings box only in a frame without imgui."""
    from app.ui.window.partial_redraw import PartialRedraw
    redraw = PartialRedraw()
    redraw.view_only, redraw.window_box = True, (0, 0, 10, 10)
    redraw.picture_drawn((20, 20, 5, 5))
    assert redraw.must_show(drawn=True, kept=True, imgui_over_view=False)
    assert redraw.damage == (0, 0, 25, 25)          # by hand: the box holding both
    assert redraw.shown_box((100, 50, 200, 100)) == (100, 50, 25, 25)
    redraw.shown()
    assert redraw.window_box == (20, 20, 5, 5)
    assert not redraw.must_show(drawn=False, kept=True, imgui_over_view=False)   # nothing changed
    assert redraw.damage == (0, 0, 0, 0)
    redraw.view_only = False                        # ImGui drawn too: the whole view
    assert redraw.must_show(drawn=False, kept=True, imgui_over_view=True) and redraw.damage is None
    assert redraw.shown_box((100, 50, 200, 100)) == (100, 50, 200, 100)


def test_persistence_saves_and_reports(tmp_path):
    """Persistence saves scene settings and lab text and reports a failure."""
    from app.ui.state.ui_state import UiState
    from app.ui.window.persistence import Persistence
    blocker = tmp_path / "file"
    blocker.write_text("x")
    texts = []
    persistence = Persistence(Autosaver(tmp_path / "session.json"),
                              Autosaver(blocker / "settings.json", write=lambda value, path: path.write_text("")),
                              Autosaver(tmp_path / "lab.glsl", write=lambda value, path: texts.append(value)))
    scene = Scene(shading="gouraud")
    state = persistence.save(UiState(scene=scene).with_(lab=UiState(scene=scene).lab.with_(text="x")), None)
    assert load_session(tmp_path / "session.json")[0] == scene
    assert texts == ["x"]
    assert state.status.error and "could not save" in state.status.text
    placed = Persistence.window_placed(state, (800, 600), (10, 20))
    assert (placed.settings.window_size, placed.settings.window_position) == ((800, 600), (10, 20))
