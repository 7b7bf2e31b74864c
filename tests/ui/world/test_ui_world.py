"""The World view: its lines are where the model says (the frustum's corners
are the main view's corners, every rim point of a cone at δ from the axis and
the soft edge's at δ − edge_deg, headlights placed where the camera carries
them, the probe's N the surface normal), its camera frames the main eye and
every light, the gizmo's handle round-trips a light exactly and a moved
handle moves only what the operation says; the panels as functions; and the
real window (pyglet under Xvfb, real X events from xdotool): the View menu
opens it, it shows the mesh and the frustum, dragging the gizmo's arrow
moves the light along that axis, a press on the 3D view's gizmo does not
orbit the camera."""
from __future__ import annotations

import math
import os
import subprocess
from dataclasses import replace

import numpy as np
import pytest

from app.model.lighting import lights_in_eye_space
from app.model.transforms import projection_matrix, view_matrix
from app.scene.model import NO_CONE_DEG, Camera, Light, Scene
from app.ui.state.analysis import COMPARE
from app.ui.state.ui_state import UiState
from app.ui.layout import Layout
from app.ui.world.camera import orbited, world_camera, zoomed
from app.ui.world.geometry import (EDGE_COLOUR, FRUSTUM_COLOUR, RIM_SEGMENTS, cone_rim, frustum_corners,
                                   light_lines, world_lines, world_scene)
from app.ui.world.handle import handle_matrix, light_from_handle
from app.ui.world.panel import view_gizmo, world_window
from app.ui.state.world import MOVE, TURN, WorldState
from ui_support import (close_explorer, frames, need_xdotool, open_explorer, screen_after_frame,  # noqa: F401
                        window_test, xvfb_display)
from world_support import ScriptedWorldWidgets, screen_point

LAYOUT = Layout(1280, 720, 20, 22)
CAMERA = Camera(eye=(1.0, 2.0, 4.0), target=(0.2, -0.1, 0.3), up=(0.0, 1.0, 0.0), fov_y_deg=50.0)
SPOT = Light(type="spot", position=(1.5, 1.0, 2.0), direction=(-0.4, -0.3, -0.8), cutoff_deg=28.0, edge_deg=6.0)
HEADLIGHT = Light(type="spot", space="camera", position=(0.3, 0.2, 0.0), direction=(0.1, 0.0, -1.0))
SCENE = Scene(camera=CAMERA, lights=(SPOT, Light(type="directional", direction=(1.0, -1.0, 0.0)), HEADLIGHT))


def ndc(points, camera: Camera, aspect: float) -> np.ndarray:
    clip = (projection_matrix(camera, round(aspect * 600), 600) @ view_matrix(camera)
            @ np.c_[points, np.ones(len(points))].T).T
    return clip[:, :3] / clip[:, 3:]


def test_frustum_corners_are_the_main_views_corners():
    depth = float(np.linalg.norm(np.subtract(CAMERA.target, CAMERA.eye)))
    corners = ndc(frustum_corners(CAMERA, 4 / 3, depth), CAMERA, 4 / 3)
    assert np.allclose(corners[:, :2], [(-1, -1), (1, -1), (1, 1), (-1, 1)], atol=1e-3)


def test_cone_rims_are_at_delta_and_at_the_soft_edge():
    lines = light_lines(SPOT, CAMERA.target, 0.1, (1.0, 1.0, 1.0))
    axis = np.asarray(SPOT.direction) / np.linalg.norm(SPOT.direction)
    rim = cone_rim(SPOT.position, SPOT.direction, SPOT.cutoff_deg, 2.0)
    angles = np.degrees(np.arccos((rim - SPOT.position) @ axis / np.linalg.norm(rim - SPOT.position, axis=1)))
    assert np.allclose(angles, SPOT.cutoff_deg) and np.allclose(np.linalg.norm(rim - SPOT.position, axis=1), 2.0)
    edge = lines.points[np.all(lines.colours == EDGE_COLOUR, axis=1)]
    assert len(edge) == 2 * RIM_SEGMENTS
    edge_angles = np.degrees(np.arccos((edge - SPOT.position) @ axis / np.linalg.norm(edge - SPOT.position, axis=1)))
    assert np.allclose(edge_angles, SPOT.cutoff_deg - SPOT.edge_deg)
    hard = light_lines(replace(SPOT, edge_deg=0.0), CAMERA.target, 0.1, (1.0, 1.0, 1.0))
    assert not np.all(hard.colours == EDGE_COLOUR, axis=1).any()
    no_cone = light_lines(replace(SPOT, cutoff_deg=NO_CONE_DEG, edge_deg=0.0), CAMERA.target, 0.1, (1, 1, 1))
    assert len(no_cone.points) < len(hard.points) - 2 * RIM_SEGMENTS


def test_headlights_are_placed_where_the_camera_carries_them():
    view = view_matrix(CAMERA)
    placed = world_scene(SCENE).lights
    assert all(l.space == "world" for l in placed) and placed[:2] == SCENE.lights[:2]
    before, after = lights_in_eye_space(SCENE.lights, view), lights_in_eye_space(placed, view)
    for a, b in zip(before, after):
        assert np.allclose(a.position, b.position) and np.allclose(a.direction, b.direction)


def test_probe_arrows_are_the_probes_vectors_in_world_space():
    from app.mesh.load import load_mesh
    from app.model.probe import probe_pixel
    from app.ui.world.geometry import probe_lines
    scene = Scene()
    probe = probe_pixel(scene, load_mesh("builtin:icosphere:3", True, 180.0), 64, 48, 32, 24)
    lines = {label: (origin, tip) for label, origin, tip, _ in probe_lines(probe, view_matrix(scene.camera), 2.0)}
    origin, tip = lines["N"]
    assert np.allclose(origin, probe.world_position) and np.allclose((tip - origin) / 2.0, probe.world_normal)
    assert set(lines) == {"N", "V", "L", "R"}
    drawn = world_lines(scene, 4 / 3, 0, probe)
    assert len(drawn.points) > len(world_lines(scene, 4 / 3, 0, None).points)


def test_world_camera_frames_the_eye_and_every_light():
    for world in (WorldState(), WorldState(yaw_deg=200.0, pitch_deg=-40.0)):
        camera = world_camera(SCENE, world)
        points = [CAMERA.eye, CAMERA.target] + [l.position for l in world_scene(SCENE).lights
                                                 if l.type != "directional"]
        inside = np.abs(ndc(np.array(points, dtype=float), camera, 1.0))
        assert np.all(inside[:, :2] < 1.0) and np.all(inside[:, 2] < 1.0)
    turned = orbited(WorldState(), 50.0, 1000.0)
    assert turned.yaw_deg == pytest.approx(15.0) and turned.pitch_deg == 89.0
    assert zoomed(WorldState(), 1.0).zoom == pytest.approx(0.9)


@pytest.mark.parametrize("index", [0, 1, 2])
def test_the_handle_round_trips_each_light_exactly(index):
    matrix = handle_matrix(SCENE, index)
    assert np.isclose(np.linalg.det(matrix[:3, :3]), 1.0)
    for operation in (MOVE, TURN):
        light = light_from_handle(SCENE, index, matrix, operation)
        original = SCENE.lights[index]
        assert np.allclose(light.position, original.position) and light.space == original.space
        assert np.allclose(light.direction, np.asarray(original.direction) / np.linalg.norm(original.direction)) \
            or operation == MOVE


def test_handle_moves_and_turns_light():
    """A moved handle moves the position a turned one the direction."""
    matrix = handle_matrix(SCENE, 0)
    moved = matrix.copy()
    moved[:3, 3] += (0.5, 0.0, 0.0)
    light = light_from_handle(SCENE, 0, moved, MOVE)
    assert np.allclose(light.position, np.add(SPOT.position, (0.5, 0.0, 0.0))) and light.direction == SPOT.direction
    quarter = np.identity(4)
    quarter[:3, :3] = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]   # 90° about y
    turned = light_from_handle(SCENE, 1, quarter @ handle_matrix(SCENE, 1), TURN)
    assert np.allclose(turned.direction, np.array([0.0, -1.0, -1.0]) / math.sqrt(2.0))
    # A headlight moved in world space is stored back in camera space.
    head = handle_matrix(SCENE, 2)
    head[:3, 3] += (0.0, 1.0, 0.0)
    light = light_from_handle(SCENE, 2, head, MOVE)
    expected = view_matrix(CAMERA)[:3, :3] @ (0.0, 1.0, 0.0) + HEADLIGHT.position
    assert light.space == "camera" and np.allclose(light.position, expected)


def shown(**world) -> UiState:
    return UiState(scene=SCENE, world=WorldState(show=True, **world))


def test_world_window_gizmo_moves_light():
    """World window renders orbits and its gizmo moves the selected light."""
    rendered = []
    moved = handle_matrix(SCENE, 0)
    moved[:3, 3] += (0.0, 0.0, -1.0)
    ui = ScriptedWorldWidgets(moves={"world": moved}, drag=(10.0, 0.0))
    state = world_window(shown(), ui, LAYOUT, lambda s, size: rendered.append(size) or 42)
    assert rendered == [(400, 300)] and ui.texture == 42
    (label, view, projection, rect, matrix, operation), = ui.gizmos
    camera = world_camera(SCENE, WorldState())
    assert label == "world" and operation == MOVE and np.allclose(view, view_matrix(camera))
    assert np.allclose(projection, projection_matrix(camera, 400, 300)) and rect == (10.0, 20.0, 400.0, 300.0)
    assert np.allclose(state.scene.lights[0].position, np.add(SPOT.position, (0.0, 0.0, -1.0)))
    assert state.scene.lights[1:] == SCENE.lights[1:] and state.world.yaw_deg == pytest.approx(31.0)


def test_operation_and_closing():
    ui = ScriptedWorldWidgets(edits={"Gizmo##world": "Turn", "Gizmo in the 3D view": True})
    state = world_window(shown(), ui, LAYOUT, lambda s, size: 1)
    assert state.world.operation == TURN and state.world.gizmo_in_view and ui.gizmos[0][5] == TURN
    closed = world_window(shown(), ScriptedWorldWidgets(clicks={"close:World view"}), LAYOUT, lambda s, size: 1)
    assert not closed.world.show


def test_view_gizmo_uses_main_camera():
    """The 3d views gizmo uses the main camera and only in one picture."""
    ui = ScriptedWorldWidgets()
    view_gizmo(shown(gizmo_in_view=True), ui, LAYOUT)
    (label, view, projection, rect, _, _), = ui.gizmos
    _, _, width, height = LAYOUT.viewport()
    assert label == "view" and rect == LAYOUT.view_rect and np.allclose(view, view_matrix(CAMERA))
    assert np.allclose(projection, projection_matrix(CAMERA, width, height))
    off = ScriptedWorldWidgets()
    view_gizmo(shown(), off, LAYOUT)
    compare = shown(gizmo_in_view=True)
    view_gizmo(compare.with_(analysis=compare.analysis.with_(view_mode=COMPARE)), off, LAYOUT)
    assert not off.gizmos


def no_light(scene):
    """A scene with no light, which no file or typed Scene can be: built past
    the check, to see the gizmo's own guard."""
    from dataclasses import replace
    from app.scene.model import checked_elsewhere
    with checked_elsewhere():
        return replace(scene, lights=())


def test_gizmo_press_only_where_drawn():
    """view_gizmo_drawn (what the window asks before holding a press back a
    frame) answers as view_gizmo draws: not over compare panes, not without a
    light to put the gizmo on."""
    from app.ui.world.panel import view_gizmo_drawn
    asked = shown(gizmo_in_view=True)
    states = {"asked": asked, "off": shown(), "no light": asked.with_(scene=no_light(asked.scene)),
              "compare": asked.with_(analysis=asked.analysis.with_(view_mode=COMPARE))}
    for name, state in states.items():
        ui = ScriptedWorldWidgets()
        view_gizmo(state, ui, LAYOUT)
        assert view_gizmo_drawn(state) == bool(ui.gizmos) == (name == "asked"), name


# -- the real window -----------------------------------------------------------

def xdo(config, *args: str, frames_after: int = 2) -> None:
    subprocess.run(["xdotool", *args], check=True, env=os.environ)
    frames(config, frames_after)


def point_at(config, x: float, y: float) -> None:
    ox, oy = config.wnd.position
    xdo(config, "mousemove", str(ox + round(x)), str(oy + round(y)), frames_after=2)


def click(config, rect) -> None:
    x0, y0, x1, y1 = rect
    point_at(config, (x0 + x1) / 2, (y0 + y1) / 2)
    xdo(config, "click", "1", frames_after=4)


def drag_gizmo_x_arrow(config, view, projection, rect, light_position) -> None:
    """Press on the handle's +x arrow (its middle on screen) and drag along it."""
    origin = screen_point(light_position, view, projection, rect)
    ahead = screen_point(np.add(light_position, (0.05, 0.0, 0.0)), view, projection, rect)
    along = (ahead - origin) / np.linalg.norm(ahead - origin)
    arrow = 0.1 * rect[3]  # ImGuizmo's default size: a tenth of the view's height
    start = origin + along * 0.6 * arrow
    point_at(config, *start)
    xdo(config, "mousedown", "1")
    for step in range(1, 6):
        point_at(config, *(start + along * 12 * step))
    xdo(config, "mouseup", "1")


@window_test
def test_world_view_gizmo_drags_light(tmp):
    """World view shows the scene and its gizmo drags the light."""
    from PIL import Image
    need_xdotool()
    config = open_explorer()
    try:
        lights = (Light(type="spot", position=(0.8, 0.9, 1.6), direction=(-0.4, -0.4, -0.8), edge_deg=5.0),)
        config.state = config.state.with_(scene=config.state.scene.with_(lights=lights))
        config.widgets.rects, config.world.widgets.rects = {}, {}
        frames(config, 2)
        click(config, config.widgets.rects["View"])
        click(config, config.widgets.rects["World view"])
        assert config.state.world.show
        frames(config, 3)
        window = screen_after_frame(config)
        Image.fromarray(window).save(tmp / "world-view.png")
        x0, y0, x1, y1 = (round(v) for v in config.world.widgets.rects["##world"])
        picture = window[y0:y1, x0:x1].astype(int)
        background = np.round(np.asarray(config.state.scene.background) * 255)
        assert (np.abs(picture - background).max(axis=2) > 30).mean() > 0.01, "no mesh in the World view"
        frustum = np.round(np.asarray(FRUSTUM_COLOUR) * 255)
        assert (np.abs(picture - frustum).max(axis=2) <= 3).sum() > 50, "no frustum lines"
        # An unchanged frame draws the World view's picture again not at all; a change does.
        draws = config.world.renderer.draw_count
        frames(config, 3)
        assert config.world.renderer.draw_count == draws
        assert np.array_equal(screen_after_frame(config)[y0:y1, x0:x1], window[y0:y1, x0:x1])

        rect = (x0, y0, x1 - x0, y1 - y0)
        # A drag on the picture away from the gizmo orbits the World camera, nothing else.
        scene, yaw, pitch = config.state.scene, config.state.world.yaw_deg, config.state.world.pitch_deg
        point_at(config, x0 + 20, y1 - 20)
        xdo(config, "mousedown", "1")
        for step in range(1, 4):
            point_at(config, x0 + 20 + 15 * step, y1 - 20)
        xdo(config, "mouseup", "1")
        turned = (yaw - config.state.world.yaw_deg) % 360.0   # a drag to the right turns the view left
        assert 5.0 < turned < 40.0 and config.state.world.pitch_deg == pitch and config.state.scene == scene
        assert config.world.renderer.draw_count > draws   # the orbit drew it again
        camera = world_camera(config.state.scene, config.state.world)
        before = config.state.scene.lights[0]
        drag_gizmo_x_arrow(config, view_matrix(camera), projection_matrix(camera, rect[2], rect[3]), rect,
                           before.position)
        after = config.state.scene.lights[0]
        assert after.position[0] > before.position[0] + 0.05, (before.position, after.position)
        assert np.allclose(after.position[1:], before.position[1:], atol=1e-4)
        assert after.direction == before.direction

        # The same gizmo over the 3D view: a press on it moves the light, not the camera.
        camera_before = config.state.scene.camera
        halfway = np.add(camera_before.target, 0.5 * np.subtract(camera_before.eye, camera_before.target))
        light = replace(config.state.scene.lights[0], position=tuple(halfway + (0.15, 0.1, 0.0)))
        config.state = config.state.with_(world=config.state.world.with_(show=False, gizmo_in_view=True),
                                          scene=config.state.scene.with_(lights=(light,)))
        frames(config, 3)
        _, _, width, height = config.layout.viewport()
        before = config.state.scene.lights[0]
        drag_gizmo_x_arrow(config, view_matrix(camera_before), projection_matrix(camera_before, width, height),
                           config.layout.view_rect, before.position)
        assert config.state.scene.camera == camera_before, "the press on the gizmo orbited the camera"
        assert config.state.scene.lights[0].position[0] > before.position[0] + 0.02
    finally:
        close_explorer(config)
