"""Frames that leave ImGui out while the camera is dragged
(app/ui/window/still_panels.py): no panel shows where the camera is, so its
drag changes nothing they draw; such a frame shows exactly what building
the panels shows, on the X server too; and anything else (a key, the
pointer at rest over a panel, a window that shows the camera) builds them."""
from __future__ import annotations

import time
from dataclasses import replace

import numpy as np
import pytest
from imgui_bundle import imgui

from app.scene.model import OPENGL1, Light, Scene
from app.ui.panels.menu import menu_panel
from app.ui.panels.status import status_panel
from app.ui.files.settings import Settings
from app.ui.state.ui_state import UiState
from app.ui.view import camera as moves
from app.ui.view.input import LEFT
from app.ui.window.compose import SIDE_PANELS
from app.ui.window.still_panels import panels_read_camera, panels_view
from ui_support import (ScriptedWidgets, close_explorer, frames, on_x_screen, open_explorer,  # noqa: F401
                        screen_after_frame, window_test, xvfb_display)

PANELS = (*SIDE_PANELS, menu_panel, status_panel)


class Recording(ScriptedWidgets):
    """ScriptedWidgets (every section open) that logs each call with what it was given."""

    def __init__(self):
        super().__init__()
        self.log = []

    def __getattribute__(self, name):
        attr = super().__getattribute__(name)
        if name.startswith("_") or name == "log" or not callable(attr):
            return attr
        log = super().__getattribute__("log")

        def recorded(*args, **kwargs):
            log.append(repr((name, args, sorted(kwargs.items()))))
            return attr(*args, **kwargs)
        return recorded


def drawn(panel, state: UiState) -> list[str]:
    ui = Recording()
    panel(state, ui)
    return ui.log


LIGHTS = (
    Light(type="spot", position=(1.0, 3.0, 2.0), direction=(-0.3, -0.8, -0.5), edge_deg=5.0),
    Light(type="point", space="camera", position=(0.5, 0.5, 0.0)),
    Light(type="directional", direction=(0.2, -1.0, -0.3)),
    Light(type="spot", space="camera", position=(0.0, 0.0, 0.0), direction=(0.0, 0.0, -1.0)),
)
SCENES = {
    "default": Scene(),
    "every light": Scene(lights=LIGHTS),
    "opengl1, flat": Scene(lights=LIGHTS[1:3], lighting=OPENGL1, shading="flat"),
}


def camera_moves(camera):
    """Where a drag takes the camera: orbits both ways, a pan, and their sum."""
    orbited = moves.orbit(camera, 37.0, -12.0)
    panned = moves.pan(camera, 25.0, 40.0, 600)
    return [orbited, moves.orbit(camera, -90.0, 30.0), panned, moves.pan(orbited, -10.0, 5.0, 600)]


@pytest.mark.parametrize("unsaved", (False, True))
@pytest.mark.parametrize("scene", SCENES.values(), ids=SCENES.keys())
@pytest.mark.parametrize("panel", PANELS, ids=lambda p: p.__name__)
def test_no_panel_shows_where_the_camera_is(panel, scene, unsaved):
    # Unsaved before the move or never: the first move of a drag makes a saved
    # scene unsaved, which panels_view tells apart (the panels are built then).
    saved = replace(scene, shading="gouraud" if scene.shading != "gouraud" else "flat") if unsaved else None
    state = UiState(scene=scene, settings=Settings(screenshot_dir="/tmp/shots"), saved_scene=saved)
    assert not panels_read_camera(state) and state.unsaved == unsaved
    shown = drawn(panel, state)
    for camera in camera_moves(scene.camera):
        moved = state.with_(scene=replace(scene, camera=camera))
        assert panels_view(moved) == panels_view(state)
        assert drawn(panel, moved) == shown


def test_a_saved_scene_moved_is_unsaved_to_the_panels():
    scene = Scene()
    state = UiState(scene=scene, saved_scene=scene)
    moved = state.with_(scene=replace(scene, camera=moves.orbit(scene.camera, 10.0, 0.0)))
    assert panels_view(moved) != panels_view(state)


def test_the_record_sees_what_a_panel_shows():
    """The comparison above can fail: the View panel shows the field of view."""
    from app.ui.panels.view import view_panel
    state = UiState(scene=Scene())
    wider = state.with_(scene=replace(state.scene, camera=replace(state.scene.camera, fov_y_deg=60.0)))
    assert drawn(view_panel, wider) != drawn(view_panel, state)
    assert panels_view(wider) != panels_view(state)


def test_windows_that_show_the_camera_keep_the_panels_built():
    state = UiState(scene=Scene())
    assert not panels_read_camera(state)
    shown = [state.with_(code=state.code.with_(show=True)), state.with_(world=state.world.with_(show=True)),
             state.with_(world=state.world.with_(gizmo_in_view=True)), state.with_(lab=state.lab.with_(show=True)),
             state.with_(analysis=state.analysis.with_(show_window=True)),
             state.with_(analysis=state.analysis.with_(view_mode="compare")),
             state.with_(sweep=state.sweep.with_(show=True))]
    assert all(panels_read_camera(s) for s in shown)


# -- in the window ---------------------------------------------------------------

def _steady(config):
    config._update_stats = lambda now: None  # no new frame time in the status line
    frames(config, 3)


def _press_in_view(config, button=LEFT):
    """On a steady window, a press in the middle of the view and a first move,
    which makes the scene unsaved (the panels are built for that); the pointer."""
    _steady(config)
    x, y, w, h = config.layout.view_rect
    pointer = [x + w / 2, y + h / 2]
    config.on_mouse_position_event(*pointer, 0, 0)
    config.on_mouse_press_event(*pointer, button)
    frames(config, 3)
    _drag(config, pointer)
    frames(config, 2)
    return pointer


def _drag(config, pointer, dx=8.0):
    pointer[0] += dx
    config.on_mouse_drag_event(*pointer, dx, 0.0)


def _mostly_equal(shown, drawn) -> bool:
    """The X server's picture is the drawn frame (a few pixels a level or two
    apart, as tests/ui/window/test_ui_window.py finds for every frame)."""
    return shown.shape == drawn.shape and (np.abs(shown.astype(int) - drawn).max(axis=2) > 2).mean() < 0.001


def _built_afresh(config):
    """The frame the window shows with the panels built and composed anew."""
    config._panels_may_wait = lambda: False
    config.gui.layer.forget()
    config.gui.screen_kept = False
    try:
        return screen_after_frame(config)
    finally:
        del config._panels_may_wait


@window_test
def test_a_camera_drag_leaves_imgui_out_and_shows_the_same(tmp):
    config = open_explorer()
    try:
        pointer = _press_in_view(config)
        left_out, redraws = config.gui.frames_left_out, config.view.redraw_count
        for step in range(4):
            _drag(config, pointer, 8.0)
            shown = screen_after_frame(config)
            assert config.gui.frames_left_out == left_out + step + 1
            assert config.view.redraw_count == redraws + step + 1
        # What the X server shows (only the view's box was sent) is the frame.
        assert _mostly_equal(on_x_screen(config), shown)
        # The camera has not moved since: building everything again draws the same.
        assert np.array_equal(_built_afresh(config), shown)
        config.on_mouse_release_event(*pointer, LEFT)
        frames(config, 2)
        assert config.gui.frames_left_out == left_out + 4  # the release built the panels
    finally:
        close_explorer(config)


@window_test
def test_a_long_drag_with_markers_in_view_leaves_nothing_behind(tmp):
    """Frames without ImGui copy and show only the boxes of the last and the
    new drawing (app/render/screen_box.py): after a drag that carries the
    teapot, a spot's cone and a directional light's arrow far across the
    view, the window holds what drawing everything anew gives."""
    spot = Light(type="spot", position=(0.6, 0.5, 1.2), direction=(-0.4, -0.3, -0.9), cutoff_deg=25.0, edge_deg=8.0)
    config = open_explorer()
    try:
        config.state = config.state.with_(scene=replace(config.state.scene, lights=(spot, LIGHTS[2])))
        pointer = _press_in_view(config)
        left_out = config.gui.frames_left_out
        boxes = []
        for step in range(6):
            _drag(config, pointer, 35.0)
            if step == 2:
                config.on_mouse_drag_event(*pointer, 0.0, -40.0)  # and up
            shown = screen_after_frame(config)
            boxes.append(config.redraw.damage)
        assert config.gui.frames_left_out == left_out + 6
        width, height = config.layout.viewport()[2:]
        assert all(box is not None and 0 < box[2] * box[3] < width * height for box in boxes), boxes
        assert _mostly_equal(on_x_screen(config), shown)
        assert np.array_equal(_built_afresh(config), shown)
        assert _mostly_equal(on_x_screen(config), shown)
        config.on_mouse_release_event(*pointer, LEFT)
        frames(config, 2)
    finally:
        close_explorer(config)


@window_test
def test_a_pan_is_left_out_too_and_imgui_keeps_its_clock(tmp):
    from app.ui.window.main import run_frames

    config = open_explorer()
    try:
        pointer = _press_in_view(config, 2)  # the right button pans
        left_out, target = config.gui.frames_left_out, config.state.scene.camera.target
        # The pointer's moves come in while a frame is shown, as X delivers
        # them; the last event is the release.
        events = [lambda: _drag(config, pointer)] * 3 + [lambda: config.on_mouse_release_event(*pointer, 2)]
        show = config.presenter.present

        def show_then_move(size, box=None):
            show(size, box)
            time.sleep(0.04)
            if events:
                events.pop(0)()
        config.presenter.present = show_then_move
        imgui_start, start = imgui.get_time(), time.perf_counter()
        run_frames(config, 5, pace=False)
        imgui_time, passed = imgui.get_time() - imgui_start, time.perf_counter() - start
        config.presenter.present = show
        assert config.state.scene.camera.target != target
        # Four frames without ImGui (the first had no move yet: the held button
        # changes nothing either), then the release's frame builds the panels.
        assert config.gui.frames_left_out == left_out + 4
        # That frame tells ImGui the time of all five (without it its clock
        # would have seen one frame's).
        assert 0.7 * passed < imgui_time <= passed, (imgui_time, passed)
    finally:
        close_explorer(config)


@window_test
def test_other_input_or_a_change_builds_the_panels(tmp):
    config = open_explorer()
    try:
        pointer = _press_in_view(config)
        for _ in range(2):
            _drag(config, pointer)
            frames(config, 1)
        left_out = config.gui.frames_left_out
        assert left_out >= 2
        # A key during the drag: ImGui must see it.
        config.on_key_event(config.wnd.keys.LEFT_SHIFT, config.wnd.keys.ACTION_PRESS, config.wnd.modifiers)
        _drag(config, pointer)
        frames(config, 1)
        assert config.gui.frames_left_out == left_out
        config.on_key_event(config.wnd.keys.LEFT_SHIFT, config.wnd.keys.ACTION_RELEASE, config.wnd.modifiers)
        frames(config, 2)
        # A change the panels show (a message): built in the frame after it.
        left_out = config.gui.frames_left_out
        config.state = config.state.report("a message")
        _drag(config, pointer)
        frames(config, 1)
        assert config.gui.frames_left_out == left_out
        # The code view shows the camera's matrices: built every frame while open.
        config.state = config.state.with_(code=config.state.code.with_(show=True))
        frames(config, 3)
        left_out = config.gui.frames_left_out
        for _ in range(3):
            _drag(config, pointer)
            frames(config, 1)
        assert config.gui.frames_left_out == left_out
        config.on_mouse_release_event(*pointer, LEFT)
        frames(config, 2)
    finally:
        close_explorer(config)


@window_test
def test_a_pointer_at_rest_over_a_panel_builds_every_frame(tmp):
    """No button held: the pointer over a panel waits for its tooltip, which
    takes frames of ImGui's to come."""
    config = open_explorer()
    try:
        _steady(config)
        x, y, w, h = config.layout.side_rect
        config.on_mouse_position_event(x + w / 2, y + 60.0, 0, 0)
        left_out = config.gui.frames_left_out
        frames(config, 6)
        assert config.gui.frames_left_out == left_out
    finally:
        close_explorer(config)
