"""The window's offscreen pictures stored as Mesa stores a window
(app/ui/view/window_order.py): BGRA bytes, top row first, so that copying
one into the window is a memcpy. Drawing into them must give the render
command's picture: the right way up, the dither's pattern where it was, and
every pixel within a level but for the rare one on an edge exactly between
triangles (the rasteriser sees the picture upside down, as in the window)."""
from __future__ import annotations

import ctypes
import ctypes.util
from dataclasses import replace

import numpy as np
import pytest

from app.render.renderer import Renderer
from app.render.targets import OffscreenTarget
from app.scene.model import Camera, Light, Lighting, MeshSpec, Scene, Transform
from app.ui.view.window_order import WindowOrder

W, H = 320, 240
SPOT = Light(type="spot", position=(1.5, 2.0, 2.5), direction=(-0.5, -0.7, -1.0), cutoff_deg=35.0,
             exponent=8.0, attenuation=(1.0, 0.05, 0.0))
SCENES = {
    "teapot phong": Scene(),
    "teapot gouraud": Scene(shading="gouraud"),
    "teapot flat": Scene(shading="flat"),
    "icosphere spot": Scene(mesh=MeshSpec("builtin:icosphere:5"), lights=(SPOT,), camera=Camera(eye=(0.0, 0.4, 2.6))),
    "torus mirrored": Scene(mesh=MeshSpec("builtin:torus"), transform=Transform(scale=(-1, 1, 1), rotate_deg=(60, 0, 20))),
    "dither srgb": Scene(lighting=Lighting(output="srgb", dither=True)),
    "affine mistake": Scene(mesh=MeshSpec("builtin:plane"), camera=Camera(eye=(1.0, -2.0, 1.5)),
                            lighting=Lighting(mistakes=("affine_interpolation",))),
}
GL_FRAMEBUFFER, GL_FRAMEBUFFER_FLIP_Y_MESA = 0x8D40, 0x8BBB
GL_TEXTURE_2D, GL_TEXTURE_INTERNAL_FORMAT, GL_RGBA, GL_RGBA8 = 0x0DE1, 0x1003, 0x1908, 0x8058


@pytest.fixture(scope="module")
def order(gl_context):
    order = WindowOrder(gl_context)
    # Mesa has GL_MESA_framebuffer_flip_y in every driver, llvmpipe (the tests' GL) among them.
    assert order.available, "no GL_MESA_framebuffer_flip_y here: the window would keep moderngl's targets"
    return order


@pytest.fixture(scope="module")
def renderer(gl_context):
    renderer = Renderer(gl_context)
    yield renderer
    renderer.release()


def _gl():
    lib = ctypes.CDLL(ctypes.util.find_library("GL") or "libGL.so.1")
    lib.glGetFramebufferParameteriv.argtypes = [ctypes.c_uint, ctypes.c_uint, ctypes.POINTER(ctypes.c_int)]
    lib.glGetTexLevelParameteriv.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.c_uint,
                                            ctypes.POINTER(ctypes.c_int)]
    return lib


def flip_y(framebuffer) -> int:
    gl, value = _gl(), ctypes.c_int(-1)
    gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.glo)
    gl.glGetFramebufferParameteriv(GL_FRAMEBUFFER, GL_FRAMEBUFFER_FLIP_Y_MESA, ctypes.byref(value))
    gl.glBindFramebuffer(GL_FRAMEBUFFER, 0)
    return value.value


def internal_format(texture) -> int:
    gl, value = _gl(), ctypes.c_int(-1)
    gl.glBindTexture(GL_TEXTURE_2D, texture.glo)
    gl.glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, ctypes.byref(value))
    gl.glBindTexture(GL_TEXTURE_2D, 0)
    return value.value


def test_window_order_is_top_row_first(gl_context, order):
    """A window ordered framebuffer is stored top row first from bgra pixels."""
    framebuffer = order.framebuffer((W, H))
    plain_texture = gl_context.texture((W, H), 4)
    plain = gl_context.framebuffer([plain_texture])
    try:
        assert flip_y(framebuffer) == 1 and flip_y(plain) == 0
        assert order.is_window_ordered(framebuffer) and not order.is_window_ordered(plain)
        # Unsized GL_RGBA given BGRA pixels is what makes Mesa store B8G8R8A8;
        # moderngl's own texture is the sized GL_RGBA8 (stored R8G8B8A8).
        assert internal_format(framebuffer.color_attachments[0]) == GL_RGBA
        assert internal_format(plain_texture) == GL_RGBA8
        assert framebuffer.depth_attachment is not None and order.framebuffer((W, H), depth=False).depth_attachment is None
    finally:
        plain.release()
        plain_texture.release()


def test_a_read_back_puts_the_top_of_the_picture_at_row_0(gl_context, order):
    target = OffscreenTarget(gl_context, 8, 6, make_framebuffer=order.framebuffer)
    try:
        target.framebuffer.use()
        target.framebuffer.clear(0.0, 0.0, 0.0, 1.0)
        gl_context.scissor = (0, 3, 8, 3)  # GL's y runs up: the top half
        target.framebuffer.clear(1.0, 0.0, 0.0, 1.0)
        gl_context.scissor = None
        image = target.read()
        assert (image[:3] == (255, 0, 0)).all() and (image[3:] == 0).all()
    finally:
        target.release()


def _pictures(gl_context, renderer, scene, make, samples=0):
    targets = [OffscreenTarget(gl_context, W, H, samples=samples, make_framebuffer=m) for m in (None, make)]
    try:
        pictures = []
        for target in targets:
            renderer.draw(scene, target.framebuffer, target.viewport)
            pictures.append(target.read().astype(int))
        return pictures
    finally:
        for target in targets:
            target.release()


@pytest.mark.parametrize("name", SCENES)
def test_window_order_matches_render(gl_context, renderer, order, name):
    """The scene drawn in window order is the render commands picture."""
    expected, drawn = _pictures(gl_context, renderer, SCENES[name], order.framebuffer)
    differ = np.abs(drawn - expected).max(axis=2)
    assert (differ > 1).sum() <= 3, f"{name}: {(differ > 1).sum()} pixels more than a level apart"
    assert (differ > 0).mean() < 0.001, f"{name}: {(differ > 0).sum()} pixels differ"
    # Upside down or mirrored would differ almost everywhere the mesh is.
    assert (expected != expected[0, 0]).any()


def test_the_dither_pattern_stays_where_it_was(gl_context, renderer, order):
    """gl_FragCoord is GL's in a flipped framebuffer too: the Bayer pattern
    on the background (one value everywhere before dithering) is the same."""
    scene = replace(SCENES["dither srgb"], background=(0.3, 0.45, 0.6))
    expected, drawn = _pictures(gl_context, renderer, scene, order.framebuffer)
    corner = (slice(0, 20), slice(0, 20))  # background only
    assert len(np.unique(expected[corner].reshape(-1, 3), axis=0)) > 1  # it is dithered
    assert np.array_equal(drawn[corner], expected[corner])


def test_multisampled_matches_render(gl_context, renderer, order):
    """The samples are drawn in GL's order (flipped, their positions would
    move and anti-aliased edges differ); only the resolve turns them over."""
    expected, drawn = _pictures(gl_context, renderer, Scene(), order.framebuffer, samples=4)
    assert np.array_equal(drawn, expected)
    multisampled = order.framebuffer((W, H), samples=4)
    assert flip_y(multisampled) == 0
    for attachment in (*multisampled.color_attachments, multisampled.depth_attachment):
        attachment.release()
    multisampled.release()
