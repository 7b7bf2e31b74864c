"""Every read-back puts row 0 at the top: GL's bottom-left origin is flipped
in one helper, used by the offscreen, texture and bench targets alike."""
from __future__ import annotations

import numpy as np
import pytest

from app.bench.target import BenchTarget
from app.render.readback import rows_top_first
from app.render.targets import OffscreenTarget
from app.render.texture_target import TextureTarget

W, H = 8, 6
RED = (1.0, 0.0, 0.0, 1.0)


def test_rows_top_first_flips_rows_only_and_owns_its_memory():
    data = bytearray(np.arange(H * W * 3, dtype=np.uint8).tobytes())
    image = rows_top_first(data, (H, W, 3))
    expected = np.arange(H * W * 3, dtype=np.uint8).reshape(H, W, 3)[::-1]
    np.testing.assert_array_equal(image, expected)
    data[:] = bytes(len(data))                       # the GL read buffer is reused
    np.testing.assert_array_equal(image, expected)
    depth = rows_top_first(np.arange(H * W, dtype=np.float32).tobytes(), (H, W), np.float32)
    assert depth.dtype == np.float32 and depth[0, 0] == (H - 1) * W


def clear_top_half_red(ctx, framebuffer) -> None:
    """GL's y runs up: the top half is y from H/2 to H."""
    framebuffer.use()
    framebuffer.clear(0.0, 0.0, 0.0, 1.0)
    ctx.scissor = (0, H // 2, W, H // 2)
    framebuffer.clear(*RED)
    ctx.scissor = None


@pytest.mark.parametrize("make, read", [
    (lambda ctx: OffscreenTarget(ctx, W, H), lambda t: t.read()),
    (lambda ctx: OffscreenTarget(ctx, W, H, dtype="f4"), lambda t: t.read() * 255),
    (lambda ctx: OffscreenTarget(ctx, W, H, samples=4), lambda t: t.read()),  # resolved, then read
    (lambda ctx: TextureTarget(ctx, W, H), lambda t: t.read_colour()),
    (lambda ctx: BenchTarget(ctx, W, H), lambda t: t.read_colour()),
])
def test_the_top_of_the_picture_is_row_0(gl_context, make, read):
    target = make(gl_context)
    try:
        clear_top_half_red(gl_context, target.framebuffer)
        image = np.asarray(read(target))
        assert image.shape == (H, W, 3)
        assert (image[: H // 2] == (255, 0, 0)).all() and (image[H // 2:] == 0).all()
    finally:
        target.release()
