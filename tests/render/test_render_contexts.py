"""Several GL contexts in one process: HeadlessRenderers open at once, used in
any order, each drawing with its own context (moderngl draws with whichever
context is current, see app.render.current), and a window opened before or
after them (in a child process under Xvfb, see ui_support.window_test)."""
from __future__ import annotations

import itertools
import random

import numpy as np
import pytest

from app.api import load_scene, render_image
from app.render.headless import HeadlessRenderer
from ui_support import window_test, xvfb_display  # noqa: F401

# Sizes whose framebuffers overlap only in part, so a clear or draw that hits
# the other renderer's framebuffer leaves a visible uncleared band.
SIZES = ((160, 120), (128, 96), (96, 144))
BACKGROUNDS = ((0.9, 0.2, 0.1), (0.1, 0.8, 0.3), (0.2, 0.3, 0.9))


def scenes():
    """One scene per renderer, each with its own background and shading."""
    base = load_scene({})
    return [base.with_(background=bg, shading=shading)
            for bg, shading in zip(BACKGROUNDS, ("phong", "gouraud", "flat"))]


@pytest.fixture(scope="module")
def references():
    """Each scene rendered by a renderer alone in the process."""
    return [render_image(scene, *size) for scene, size in zip(scenes(), SIZES)]


def test_a_second_renderer_leaves_the_first_one_whole(references):
    first_scene, second_scene = scenes()[:2]
    with HeadlessRenderer(*SIZES[0]) as first, HeadlessRenderer(*SIZES[1]) as second:
        np.testing.assert_array_equal(first.render(first_scene), references[0])
        np.testing.assert_array_equal(second.render(second_scene), references[1])
        np.testing.assert_array_equal(first.render(first_scene), references[0])


@pytest.mark.parametrize("seed", range(6))
def test_any_interleaving_matches_each_renderer_alone(references, seed):
    """Random orders of draw, read and render across three open renderers."""
    rng = random.Random(seed)
    scene_list = scenes()
    renderers = [HeadlessRenderer(*size) for size in SIZES]
    drawn = [False] * len(renderers)
    try:
        for _ in range(12):
            index, step = rng.randrange(len(renderers)), rng.choice(("draw", "read", "render"))
            renderer = renderers[index]
            if step == "draw":
                renderer.draw(scene_list[index])
                drawn[index] = True
            elif step == "render":
                np.testing.assert_array_equal(renderer.render(scene_list[index]), references[index])
                drawn[index] = True
            elif drawn[index]:  # a read returns this renderer's last frame, whatever came between
                np.testing.assert_array_equal(renderer.read(), references[index])
    finally:
        for renderer in renderers:
            renderer.close()


@pytest.mark.parametrize("closed", range(len(SIZES)))
def test_closing_one_renderer_leaves_the_others_working(references, closed):
    scene_list = scenes()
    renderers = [HeadlessRenderer(*size) for size in SIZES]
    try:
        for renderer, scene in zip(renderers, scene_list):
            renderer.render(scene)
        renderers[closed].close()
        for index in itertools.chain(range(len(SIZES)), range(len(SIZES))):
            if index != closed:
                np.testing.assert_array_equal(renderers[index].render(scene_list[index]), references[index])
    finally:
        for renderer in renderers:
            renderer.close()


def test_a_renderer_made_after_others_closed_renders_alone(references):
    scene_list = scenes()
    for size, scene in zip(SIZES, scene_list):
        with HeadlessRenderer(*size) as renderer:
            renderer.render(scene)
    with HeadlessRenderer(*SIZES[0]) as again:
        np.testing.assert_array_equal(again.render(scene_list[0]), references[0])


def test_a_bench_beside_a_renderer_measures_its_own_frames(references):
    from app.bench.measure import Bench
    from app.bench.scenes import bench_scenes
    case = bench_scenes(64, 48)[0]
    with Bench(64, 48) as alone:
        expected = alone.image(case, "phong", 2)
    with Bench(64, 48) as bench, HeadlessRenderer(*SIZES[0]) as renderer:
        renderer.render(scenes()[0])          # its context is current now
        image, coverage = bench.image(case, "phong", 2)
        np.testing.assert_array_equal(image, expected[0])
        np.testing.assert_array_equal(coverage, expected[1])
        np.testing.assert_array_equal(renderer.render(scenes()[0]), references[0])


def _view(config) -> np.ndarray:
    """The window's 3D view after one more frame (the panels and status line
    change from frame to frame: the timings)."""
    from ui_support import screen_after_frame
    window = screen_after_frame(config, before_ui=True)
    x, y, w, h = config.layout.viewport()
    top = window.shape[0] - y - h
    return window[top:top + h, x:x + w]


def _check_window_and_renderer(config, renderer, scene, reference):
    """The window's 3D view is the same picture before and after headless
    frames, and the renderer matches a renderer alone, in either order."""
    view_before = _view(config)
    assert view_before.std() > 1  # the teapot, not a blank view
    np.testing.assert_array_equal(renderer.render(scene), reference)
    np.testing.assert_array_equal(_view(config), view_before)
    np.testing.assert_array_equal(render_image(scene, *SIZES[0]), reference)
    np.testing.assert_array_equal(_view(config), view_before)
    assert config.ctx.error == "GL_NO_ERROR"


@window_test
def test_a_renderer_made_before_the_window_keeps_working_with_it(tmp):
    from ui_support import close_explorer, open_explorer
    scene = scenes()[0]
    renderer = HeadlessRenderer(*SIZES[0])
    reference = renderer.render(scene)
    config = open_explorer(size=(640, 480))
    try:
        _check_window_and_renderer(config, renderer, scene, reference)
    finally:
        close_explorer(config)
    np.testing.assert_array_equal(renderer.render(scene), reference)
    renderer.close()


@window_test
def test_a_renderer_made_after_the_window_keeps_working_with_it(tmp):
    from ui_support import close_explorer, open_explorer
    scene = scenes()[0]
    config = open_explorer(size=(640, 480))
    try:
        with HeadlessRenderer(*SIZES[0]) as renderer:
            reference = renderer.render(scene)
            _check_window_and_renderer(config, renderer, scene, reference)
        view = _view(config)
        with HeadlessRenderer(*SIZES[0], ctx=config.ctx) as on_the_window:  # its context, not set aside
            np.testing.assert_array_equal(on_the_window.render(scene), reference)
        np.testing.assert_array_equal(_view(config), view)
    finally:
        close_explorer(config)
