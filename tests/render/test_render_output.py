"""The written value: sRGB encoding (background included) and the 8×8 Bayer
dither, exactly the reference's pattern, indexed from the saved image's
top-left whatever the viewport's place in the framebuffer."""
from __future__ import annotations

import numpy as np
import pytest

from app.model.output import bayer_matrix, dithered_8bit, srgb_encode, written_8bit
from app.render.renderer import Renderer
from app.render.targets import OffscreenTarget
from app.scene.model import Camera, Light, Lighting, MeshSpec, Scene

W, H = 40, 30
# 255·x has fractional part 0.25 per channel: the dither's threshold falls
# between two Bayer levels, far from any float32 rounding.
BACKGROUND = (25.25 / 255, 100.25 / 255, 200.25 / 255)
SPHERE = Scene(mesh=MeshSpec("builtin:icosphere:1"), background=BACKGROUND,
               lights=(Light(type="point", position=(1.5, 1.2, 2.0)),), camera=Camera(eye=(0.0, 0.0, 3.2)))


def test_bayer_matrix_is_the_spec_one():
    b = bayer_matrix(8)
    assert list(b[0]) == [0, 32, 8, 40, 2, 34, 10, 42]
    assert sorted(b.ravel()) == list(range(64))
    assert np.array_equal(bayer_matrix(2), [[0, 2], [3, 1]])


@pytest.mark.parametrize("x", [0.1, 0.5, 25.25 / 255, 0.9999])
def test_dither_keeps_the_mean_of_a_flat_colour(x):
    block = dithered_8bit(np.full((8, 8, 3), x)).astype(float)
    assert abs(block.mean() - 255 * x) <= 0.5 / 64 + 1e-9
    assert written_8bit(np.full((1, 1, 3), x), dither=False)[0, 0, 0] == round(255 * x)


def test_srgb_encoding_values():
    assert srgb_encode(np.array([0.0, 1.0]))[1] == pytest.approx(1.0)
    assert srgb_encode(np.array([0.002]))[0] == pytest.approx(12.92 * 0.002)
    assert srgb_encode(np.array([0.5]))[0] == pytest.approx(1.055 * 0.5 ** (1 / 2.4) - 0.055)


@pytest.mark.parametrize("output", ("linear", "srgb"))
def test_background_is_written_as_the_reference_writes_it(pool, output):
    scene = SPHERE.with_(lighting=Lighting(output=output))
    image = pool.render(scene, W, H, float_target=False)
    expected = written_8bit(srgb_encode(np.asarray(BACKGROUND)) if output == "srgb" else np.asarray(BACKGROUND),
                            dither=False)
    assert np.array_equal(image[0, 0], expected)


@pytest.mark.parametrize("output", ("linear", "srgb"))
@pytest.mark.parametrize("float_target", (True, False))
def test_dithered_background_is_exactly_the_reference_pattern(pool, output, float_target):
    looking_away = Camera(eye=(0.0, 0.0, 3.0), target=(0.0, 0.0, 4.0))  # background only
    scene = SPHERE.with_(camera=looking_away, lighting=Lighting(output=output, dither=True))
    image = pool.render(scene, W, H, float_target=float_target)
    levels = np.round(image * 255.0) if float_target else image.astype(float)
    background = np.asarray(BACKGROUND)
    written = srgb_encode(background) if output == "srgb" else background
    expected = dithered_8bit(np.broadcast_to(written, (H, W, 3)))
    assert np.array_equal(levels, expected)
    assert len(np.unique(levels[..., 0])) == 2  # really dithered, not one flat level


def test_dithered_mesh_is_the_reference_dither_of_its_values(pool):
    """On the mesh: the dithered picture is the reference's dither applied to the
    undithered values, pixel for pixel (except values within a float32 hair of
    a dither threshold)."""
    values = pool.render(SPHERE, W, H)  # float, undithered
    dithered = np.round(pool.render(SPHERE.with_(lighting=Lighting(dither=True)), W, H) * 255.0)
    expected = dithered_8bit(values.astype(np.float64))
    offset = (bayer_matrix(8)[np.arange(H)[:, None] % 8, np.arange(W) % 8] + 0.5) / 64.0
    scaled = 255.0 * values + offset[..., None]
    near_threshold = np.abs(scaled - np.round(scaled)) < 1e-3
    assert near_threshold.mean() < 0.02
    assert np.array_equal(dithered[~near_threshold], expected[~near_threshold])


def test_dither_pattern_follows_the_viewport_not_the_framebuffer(gl_context):
    """A viewport placed anywhere in a larger framebuffer (a window's view pane)
    gives the same pattern as the standalone render: rows from its own top."""
    scene = SPHERE.with_(lighting=Lighting(dither=True))
    renderer = Renderer(gl_context)
    alone = OffscreenTarget(gl_context, W, H)
    big = OffscreenTarget(gl_context, W + 13, H + 9)
    try:
        renderer.draw(scene, alone.framebuffer, alone.viewport)
        renderer.draw(scene, big.framebuffer, (5, 3, W, H))
        offset = big.read()[9 - 3:9 - 3 + H, 5:5 + W]  # rows from the top: 9 + H - (3 + H) = 6
        assert np.array_equal(offset, alone.read())
    finally:
        renderer.release()
        alone.release()
        big.release()
