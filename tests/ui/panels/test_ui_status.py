"""The status line's frame time: GL timer queries where they see the work,
the measured wall time of a frame under software GL (where the queries read
about 0 ms), said to be that, in a few characters. Last, the real window
under Xvfb (llvmpipe): the number shown is the frames' measured wall time."""
from __future__ import annotations

from dataclasses import replace

import pytest

from app.scene.model import Scene
from app.ui.panels.status import WALL_HINT, frame_summary, frame_time, status_panel
from app.ui.state.ui_state import FrameStats, MeshInfo, UiState
from app.ui.window.frame_clock import AVERAGE_FRAMES, FrameClock
from ui_support import ScriptedWidgets, close_explorer, frames, open_explorer, window_test, xvfb_display  # noqa: F401

SOFTWARE = FrameStats(scene_ms=0.0, ui_ms=0.0, partial=True, wall_ms=8.94)
HARDWARE = FrameStats(scene_ms=4.12, ui_ms=0.61, partial=False, wall_ms=16.7)


def test_the_first_frames_that_draw_the_view_are_left_out():
    clock = FrameClock(warm_up=3)
    for seconds in (0.400, 0.090, 0.080):   # fonts, the panels' first raster, shader JIT
        clock.add(seconds)
    clock.add(0.001, drew_view=False)       # a copied picture neither counts nor warms up
    assert clock.ms() is None
    clock.add(0.009)
    assert clock.ms() == pytest.approx(9.0)


def test_the_clock_averages_the_last_frames_only():
    clock = FrameClock(warm_up=0)
    assert clock.ms() is None
    for _ in range(AVERAGE_FRAMES):
        clock.add(0.100)
    for _ in range(AVERAGE_FRAMES):
        clock.add(0.010)
    assert clock.ms() == pytest.approx(10.0)  # the slow frames have left the window
    clock.add(0.030)
    assert clock.ms() == pytest.approx((19 * 10.0 + 30.0) / 20)


def test_software_gl_shows_the_wall_time_and_says_so():
    assert frame_time(SOFTWARE) == "frame 8.9 ms (wall)"
    assert frame_time(FrameStats(partial=True)) == "frame … (wall)"  # before the first frame
    assert frame_time(HARDWARE) == "GPU 3D 4.1 ms + UI 0.6 ms"
    assert "0.0 ms" not in frame_summary(UiState(scene=Scene(), stats=SOFTWARE))


def test_the_frame_time_leaves_the_status_line_to_the_rest():
    state = UiState(scene=Scene(), stats=SOFTWARE, mesh=MeshInfo("builtin:teapot", 6_320, 3_300, False))
    summary = frame_summary(state)
    assert summary == "frame 8.9 ms (wall) | 6,320 triangles | Phong"
    assert len(frame_time(SOFTWARE)) <= 20 and len(frame_time(HARDWARE)) <= 26


def test_the_tooltip_tells_what_the_number_is():
    ui = ScriptedWidgets()
    status_panel(UiState(scene=Scene(), stats=SOFTWARE), ui)
    assert ("tooltip", WALL_HINT) in ui.seen and "wall time" in WALL_HINT


@window_test
def test_the_window_under_llvmpipe_shows_its_measured_frame_time(tmp):
    from imgui_bundle import imgui

    config = open_explorer()
    try:
        for step in range(25):   # the camera moves: every frame draws the view (the clock counts those)
            camera = config.state.scene.camera
            moved = replace(camera, eye=(camera.eye[0] + 0.01, *camera.eye[1:]))
            config.state = config.state.with_(scene=config.state.scene.with_(camera=moved))
            frames(config, 1)
        stats = config.state.stats
        assert config.view.software and stats.partial  # Xvfb's GL is llvmpipe
        assert stats.wall_ms is not None and stats.wall_ms > 0.0
        shown = frame_summary(config.state)
        assert shown.startswith(f"frame {stats.wall_ms:.1f} ms (wall) | ")
        # frames() runs run_frames: the same clock, fed around render and swap.
        assert stats.wall_ms == pytest.approx(config.frame_clock.ms(), rel=0.5)
        config.gui.new_frame(1 / 60)  # a frame to measure text in, with the window's font
        width = imgui.calc_text_size(frame_time(stats)).x
        imgui.end_frame()
        assert width < 0.25 * config.layout.status_rect[2], width
    finally:
        close_explorer(config)
