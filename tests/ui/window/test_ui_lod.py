"""Levels of detail in the window: the View panel's setting, the status line,
and the real window while the camera is dragged over a 327,680-triangle mesh
(a level drawn once the worker process has built them, within the setting's
bound of the full mesh's picture; the frame after the drag exact)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.scene.model import Scene
from app.ui.files.settings import MAX_DRAG_ERROR, Settings, settings_from_dict
from app.ui.panels.status import frame_summary
from app.ui.panels.view import view_panel
from app.ui.state.ui_state import FrameStats, MeshInfo, UiState
from ui_support import (ScriptedWidgets, close_explorer, frames, frames_until, loaded, open_explorer,  # noqa: F401
                        screen_after_frame, window_test, xvfb_display)

LEFT = 1
SOFTWARE = FrameStats(scene_ms=0.0, ui_ms=0.0, partial=True, wall_ms=8.94)


def test_the_view_panel_sets_the_drag_error_and_the_exact_option():
    state = UiState(scene=Scene(), settings=Settings(screenshot_dir="/tmp/shots"))
    assert state.settings.drag_max_error == 2.0 and not state.settings.exact_while_dragging
    ui = ScriptedWidgets({"Max error while dragging": 4.5})
    new = view_panel(state, ui)
    assert new.settings.drag_max_error == 4.5
    new = view_panel(new, ScriptedWidgets({"Exact while dragging": True}))
    assert new.settings.exact_while_dragging
    seen = ScriptedWidgets()
    view_panel(new, seen)
    assert "Max error while dragging" not in seen.seen  # exact: the error slider is not shown


def test_the_drag_error_setting_is_read_back_tolerantly():
    assert settings_from_dict({"drag_max_error": 1, "exact_while_dragging": True}).drag_max_error == 1.0
    assert settings_from_dict({"exact_while_dragging": True}).exact_while_dragging
    for bad in (-1, MAX_DRAG_ERROR + 1, "2", True, None):
        assert settings_from_dict({"drag_max_error": bad}).drag_max_error == 2.0


def test_the_status_line_says_which_level_and_its_bound():
    mesh = MeshInfo("builtin:icosphere:7", 327_680, 163_842, True)
    drawing = UiState(scene=Scene(), stats=replace(SOFTWARE, level=(20_480, 1.9)), mesh=mesh)
    assert frame_summary(drawing) == \
        "frame 8.9 ms (wall) | 20,480 of 327,680 triangles (within 1.9 levels) | Phong"
    exact = UiState(scene=Scene(), stats=SOFTWARE, mesh=mesh)
    assert frame_summary(exact) == "frame 8.9 ms (wall) | 327,680 triangles | Phong"


def _drag_once(config, pointer, dx=6.0):
    pointer[0] += dx
    config.on_mouse_drag_event(*pointer, dx, 0.0)
    frames(config, 1)


@window_test
def test_a_drag_draws_a_level_within_the_bound_and_the_frame_after_is_exact(tmp):
    from app.render.headless import HeadlessRenderer
    config = open_explorer(mesh="builtin:icosphere:7")
    try:
        loaded(config)
        # No light marker: the core's picture has none.
        config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))
        frames(config, 2)
        x, y, w, h = config.layout.view_rect
        pointer = [x + w / 2, y + h / 2]
        config.on_mouse_position_event(*pointer, 0, 0)
        config.on_mouse_press_event(*pointer, LEFT)
        frames(config, 2)
        _drag_once(config, pointer)  # asks for the levels: the full mesh meanwhile
        assert not config.view.drew_level
        frames_until(config, lambda: config.levels.built == 1 and not config.levels.busy)
        _drag_once(config, pointer)
        assert config.view.drew_level
        choice = config.view.last_choice
        assert choice.triangles < 327_680 and choice.bound < config.state.settings.drag_max_error
        frames(config, 2)
        assert f"{choice.triangles:,} of 327,680 triangles" in frame_summary(config.state)
        # The level's picture against the full mesh's at this very camera
        # (the core, its own target: the window's order may put a pixel on
        # an edge a level apart).
        drawn = screen_after_frame(config, before_ui=True)
        vx, vy, vw, vh = config.layout.viewport()
        top = config.wnd.buffer_size[1] - (vy + vh)
        level_view = drawn[top:top + vh, vx:vx + vw].astype(int)
        with HeadlessRenderer(vw, vh) as core:
            full = core.render(config.state.scene).astype(int)
        background = np.round(np.multiply(config.state.scene.background, 255)).astype(int)
        on_mesh = np.any(full != background, axis=2).sum()
        beyond = np.abs(level_view - full).max(axis=2) > config.state.settings.drag_max_error
        assert on_mesh > 50_000 and beyond.sum() <= 0.002 * on_mesh  # 0.1 %, and the window's order
        # Another view drawing on the same renderer meanwhile (the World
        # window does, exact) changes nothing of what the 3D view knows it drew.
        from app.render.targets import OffscreenTarget
        other = OffscreenTarget(config.ctx, 64, 64)
        config.view.renderer.draw(config.state.scene, other.framebuffer, other.viewport)
        other.release()
        assert config.view.renderer.last_choice.level is None and config.view.drew_level
        # Released: the next frame draws the full mesh again, and says so.
        redraws = config.view.redraw_count
        config.on_mouse_release_event(*pointer, LEFT)
        frames(config, 2)
        assert config.view.redraw_count == redraws + 1 and not config.view.drew_level
        assert config.view.last_choice.triangles == 327_680
        assert "| 327,680 triangles |" in frame_summary(config.state)
        # Exact while dragging: the drag draws the full mesh.
        config.state = config.state.with_(settings=replace(config.state.settings, exact_while_dragging=True))
        config.on_mouse_press_event(*pointer, LEFT)
        frames(config, 2)
        _drag_once(config, pointer)
        assert not config.view.drew_level
        config.on_mouse_release_event(*pointer, LEFT)
        frames(config, 1)
    finally:
        close_explorer(config)


@window_test
def test_a_small_mesh_wants_no_levels(tmp):
    config = open_explorer()  # the teapot: 16k triangles, drawn whole
    try:
        x, y, w, h = config.layout.view_rect
        pointer = [x + w / 2, y + h / 2]
        config.on_mouse_press_event(*pointer, LEFT)
        frames(config, 2)
        for _ in range(3):
            _drag_once(config, pointer)
        assert not config.view.drew_level and config.levels._pool is None
        config.on_mouse_release_event(*pointer, LEFT)
        redraws = config.view.redraw_count
        frames(config, 2)
        assert config.view.redraw_count == redraws  # nothing to draw again: the drag was exact
    finally:
        close_explorer(config)


@window_test
def test_quitting_while_the_levels_are_built_leaves_at_once(tmp):
    """The worker process is stopped with the window: the window's process
    ends (else the test's child would run into its time limit)."""
    config = open_explorer(mesh="builtin:icosphere:7")
    try:
        loaded(config)
        x, y, w, h = config.layout.view_rect
        pointer = [x + w / 2, y + h / 2]
        config.on_mouse_press_event(*pointer, LEFT)
        frames(config, 2)
        _drag_once(config, pointer)
        assert config.levels.busy
    finally:
        close_explorer(config)
    assert config.levels._pool is None
