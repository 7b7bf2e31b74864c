"""The window's cached pictures (app/ui/view/draw.py View3D.update/show,
app/ui/window/ui_layer.py, app/ui/window/present.py): what it shows from them is what it shows when
everything is drawn again, a change of the panels rasterises them again, an
orbit draws the scene again and leaves the panels' picture alone. Plus the
pure helpers (the signature of ImGui's draw data, the window less the view)."""
from __future__ import annotations

import numpy as np

from app.ui.window.ui_layer import outside
from app.ui.window.imgui_renderer import intersect
from ui_support import close_explorer, frames, open_explorer, screen_after_frame, window_test, xvfb_display  # noqa: F401


def test_the_window_less_the_view_is_four_boxes_that_tile_it():
    boxes = outside((380, 23, 900, 676), (1280, 720))
    covered = np.zeros((720, 1280), int)
    for x, y, w, h in boxes:
        covered[y:y + h, x:x + w] += 1
    covered[23:23 + 676, 380:380 + 900] += 1
    assert covered.min() == 1 and covered.max() == 1
    assert outside((0, 0, 64, 32), (64, 32)) == []


def test_intersect_clips_a_scissor_box():
    assert intersect((0, 0, 100, 50), (20, 10, 200, 200)) == (20, 10, 80, 40)
    assert intersect((0, 0, 10, 10), (10, 0, 5, 5)) is None
    assert intersect((1, 2, 3, 4), None) == (1, 2, 3, 4)
    assert intersect(None, (0, 0, 1, 1)) is None


def _steady(config):
    """No status-line number changes from here on; frames until nothing else does."""
    config._update_stats = lambda now: None
    frames(config, 3)
    assert config.view.cached and config.gui.layer is not None  # glBlitFramebuffer found in libGL


@window_test
def test_cached_pictures_show_what_drawing_everything_again_shows(tmp):
    config = open_explorer()
    try:
        _steady(config)
        rasters, redraws = config.gui.layer.raster_count, config.view.redraw_count
        cached = screen_after_frame(config)
        assert (config.gui.layer.raster_count, config.view.redraw_count) == (rasters, redraws)
        config.gui.layer.forget()
        config.view.drop_picture()
        fresh = screen_after_frame(config)
        assert (config.gui.layer.raster_count, config.view.redraw_count) == (rasters + 1, redraws + 1)
        assert np.array_equal(cached, fresh)
        # Drawn straight into the window (no cache): the same, but for
        # llvmpipe blending anti-aliased edges into an RGBA8 texture and into
        # the window's BGRX8 a level apart now and then.
        config.view.cached, layer, config.gui.layer = False, config.gui.layer, None
        direct = screen_after_frame(config)
        differ = np.abs(direct.astype(int) - cached).max(axis=2)
        assert differ.max() <= 1 and (differ > 0).mean() < 0.001
        config.gui.layer = layer
    finally:
        close_explorer(config)


@window_test
def test_a_panel_change_rasterises_the_panels_again_and_then_not(tmp):
    config = open_explorer()
    try:
        _steady(config)
        rasters, redraws = config.gui.layer.raster_count, config.view.redraw_count
        before = screen_after_frame(config)
        config.state = config.state.with_(scene=config.state.scene.with_(shading="flat"))
        after = screen_after_frame(config)
        assert config.gui.layer.raster_count == rasters + 1   # the Shading radio moved
        assert config.view.redraw_count == redraws + 1        # and the picture changed
        x, y, w, h = config.layout.viewport()
        column = (slice(None), slice(0, x))
        assert not np.array_equal(before[column], after[column])
        # ImGui lays a panel whose height changed out a frame late (the Model
        # panel's greyed mistakes move the column's scrollbar): once more at most.
        frames(config, 2)
        settled = config.gui.layer.raster_count
        assert settled <= rasters + 2
        frames(config, 2)
        assert config.gui.layer.raster_count == settled and config.view.redraw_count == redraws + 1
        # Only the damaged box was rasterised again and written: the same as everything anew.
        for shininess in (77.5, 3.25):   # the α slider's knob and number move
            material = config.state.scene.material
            config.state = config.state.with_(scene=config.state.scene.with_(
                material=type(material)(**{**material.__dict__, "shininess": shininess})))
            partial = screen_after_frame(config)
            config.gui.layer.forget()
            config.gui.screen_kept = False
            assert np.array_equal(partial, screen_after_frame(config)), shininess
    finally:
        close_explorer(config)


@window_test
def test_an_orbit_draws_the_view_again_and_not_the_panels(tmp):
    config = open_explorer()
    try:
        _steady(config)
        rasters, redraws = config.gui.layer.raster_count, config.view.redraw_count
        x, y, w, h = config.layout.viewport()
        height = config.wnd.buffer_size[1]
        view = (slice(height - y - h, height - y), slice(x, x + w))
        before = screen_after_frame(config)
        config.drag.press(1, False, False)
        for step in range(3):
            config.state = config.drag.move(config.state, 12.0, 0.0, h)
            after = screen_after_frame(config)
            assert config.view.redraw_count == redraws + step + 1
        config.drag.release(1)
        assert config.gui.layer.raster_count == rasters
        assert not np.array_equal(before[view], after[view])
        assert np.array_equal(before[:, :x], after[:, :x])  # the panels as they were
        # Under llvmpipe only the view was written into the kept buffer: the
        # same as composing the whole window again.
        assert config.presenter is not None
        config.gui.screen_kept = False
        assert np.array_equal(screen_after_frame(config), after)
    finally:
        close_explorer(config)


def test_the_frame_clock_counts_only_frames_that_drew_the_view():
    from app.ui.window.frame_clock import FrameClock
    clock = FrameClock()
    clock.add(0.012, drew_view=True)
    for _ in range(30):
        clock.add(0.001, drew_view=False)   # the last picture copied again: not a drawing's cost
    assert clock.ms() == 12.0
    clock.add(0.010)
    assert clock.ms() == 11.0


def test_without_a_glx_window_the_frame_is_swapped():
    from types import SimpleNamespace
    from app.ui.window.present import CopyPresenter
    assert CopyPresenter.for_window(SimpleNamespace()) is None           # not pyglet's window
    no_glx = SimpleNamespace(_window=SimpleNamespace(context=SimpleNamespace(glx_window=None)))
    assert CopyPresenter.for_window(no_glx) is None                       # e.g. EGL, or closed
