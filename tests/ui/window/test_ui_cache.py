"""The window's cached pictures (app/ui/view/draw.py View3D.update/show,
app/ui/window/ui_layer.py, app/ui/window/present.py): what it shows from them is what it shows when
everything is drawn again, a change of the panels rasterises them again, an
orbit draws the scene again and leaves the panels' picture alone. Plus the
pure helpers (the signature of ImGui's draw data, the window less the view)."""
from __future__ import annotations

from dataclasses import replace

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
def test_cached_pictures_match_full_redraw(tmp):
    """Cached pictures show what drawing everything again shows."""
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
        # Drawn straight into the window (no cache): the same, but for a
        # few pixels of the mesh a level apart (9 of 921,600 seen): there the
        # view sits at an offset in the window, so the rasteriser interpolates
        # from other pixel positions than in the picture of the view's size.
        config.view.cached, layer, config.gui.layer = False, config.gui.layer, None
        direct = screen_after_frame(config)
        differ = np.abs(direct.astype(int) - cached).max(axis=2)
        assert differ.max() <= 1 and (differ > 0).mean() < 0.001
        config.gui.layer = layer
    finally:
        close_explorer(config)


@window_test
def test_llvmpipe_pictures_stored_as_window(tmp):
    """The view's picture and the panels' are copied into the window as
    memcpys only when stored top row first in BGRA (app/ui/view/window_order.py)."""
    config = open_explorer()
    try:
        _steady(config)
        order = config.view.window_order
        assert config.view.software and order.available
        assert order.is_window_ordered(config.view.picture.resolved)
        assert order.is_window_ordered(config.gui.layer.picture)
        config.state = config.state.with_(settings=replace(config.state.settings, msaa_samples=4))
        frames(config, 2)
        # With MSAA the samples keep GL's order; the resolved picture is the window's.
        assert config.view.picture.samples == 4 and not order.is_window_ordered(config.view.picture.multisampled)
        assert order.is_window_ordered(config.view.picture.resolved)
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
    clock = FrameClock(warm_up=0)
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


# -- what the view's key holds (main's tools that change the picture) -----------

class _Lab:
    """A shader lab as the renderer sees it: a text, no program of its own
    (the exact one draws), so only the key's text tells the two apart."""

    def __init__(self, source):
        self.source = source

    def program(self, variant):
        return None


def test_view_key_follows_lab_text(gl_context):
    """The view key changes with the shader labs text and the program."""
    from app.render.renderer import Renderer
    from app.scene.model import Scene
    from app.ui.state.ui_state import UiState
    from app.ui.view.draw import view_key

    renderer = Renderer(gl_context)
    try:
        state, viewport = UiState(scene=Scene()), (0, 0, 64, 48)
        exact = view_key(state, renderer, viewport)
        assert view_key(state, renderer, viewport) == exact
        renderer.lighting_override = _Lab("vec3 phong() { return vec3(1.0); }")
        edited = view_key(state, renderer, viewport)
        assert edited != exact
        renderer.lighting_override = _Lab("vec3 phong() { return vec3(0.5); }")
        assert view_key(state, renderer, viewport) not in (exact, edited)
        renderer.lighting_override = None
        assert view_key(state, renderer, viewport) == exact
        flat = state.with_(scene=state.scene.with_(shading="flat"))
        assert view_key(flat, renderer, viewport)[9] is not exact[9]   # another variant's program
        gizmo = state.with_(world=state.world.with_(gizmo_in_view=True))
        assert view_key(gizmo, renderer, viewport) != exact
        assert view_key(state, renderer, viewport, True) != view_key(state, renderer, viewport, False)
    finally:
        renderer.release()


def test_error_view_waits_for_reference(gl_context, monkeypatch):
    """While the reference mesh is built the scene stands in; once the build is
    done awaiting_reference turns False (the window's key changes, so the
    cached picture is drawn again) and the next draw is the error map."""
    import threading

    from app.render import reference_meshes
    from app.render.targets import OffscreenTarget
    from app.scene.model import MeshSpec, Scene
    from app.ui.analysis.draw import AnalysisView
    from app.ui.state.analysis import ERROR
    from app.ui.files.settings import Settings
    from app.ui.state.ui_state import UiState
    from app.ui.view.draw import View3D
    from app.ui.layout import Layout

    release = threading.Event()
    build = reference_meshes._build
    monkeypatch.setattr(reference_meshes, "_build", lambda *args: (release.wait(60.0), build(*args))[1])
    view = View3D(gl_context, (0.16, 0.16, 0.17))
    analysis = AnalysisView(view, background=True)
    layout = Layout(640.0, 360.0, 20.0, 22.0, side_width=190.0)
    _, _, width, height = layout.viewport()
    target = OffscreenTarget(gl_context, width, height)
    scene = Scene(mesh=MeshSpec("builtin:torus"), shading="gouraud")
    state = UiState(scene=scene, settings=Settings(show_light=False, screenshot_dir="/tmp"))
    state = state.with_(analysis=state.analysis.with_(view_mode=ERROR))
    try:
        drawn = analysis.draw(state, target.framebuffer, layout, layout.viewport()[:2], view_target=True)
        assert drawn.analysis.error is None and analysis.awaiting_reference()
        stand_in = target.read()
        release.set()
        for _ in range(600):   # a bound on a hung build, not a timing
            if not analysis.awaiting_reference():
                break
            threading.Event().wait(0.05)
        assert not analysis.awaiting_reference()
        drawn = analysis.draw(state, target.framebuffer, layout, layout.viewport()[:2], view_target=True)
        assert drawn.analysis.error is not None and not analysis.awaiting_reference()
        assert not np.array_equal(stand_in, target.read())   # the heat map, not the scene
    finally:
        release.set()
        target.release()
        analysis.release()
        view.release()


@window_test
def test_a_panels_own_picture_is_shown_as_it_is_now(tmp):
    """The World view's picture changes (its camera turns) while ImGui's draw
    data stays the same: the cached panels show the new picture, as a full
    redraw does. The window is put over the panel column, whose picture is
    the cached one (over the 3D view ImGui draws anew every frame anyway)."""
    from app.ui.world import panel

    panel.window_rect = lambda layout: (20.0, layout.menu_height + 40.0, 320.0, 260.0)
    config = open_explorer()
    try:
        config.state = config.state.with_(world=config.state.world.with_(show=True))
        _steady(config)
        before = screen_after_frame(config)
        config.state = config.state.with_(world=config.state.world.with_(yaw_deg=125.0))
        cached = screen_after_frame(config)
        assert not np.array_equal(before, cached)
        config.gui.layer.forget()
        config.gui.screen_kept = False
        assert np.array_equal(cached, screen_after_frame(config))
    finally:
        close_explorer(config)
