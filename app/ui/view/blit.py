"""Copying a rectangle of one framebuffer to another place in another, as
glBlitFramebuffer does; moderngl 5.13's copy_framebuffer only copies from
the origin to the origin.

The window keeps the 3D view and the ImGui panels in offscreen framebuffers
and copies them into its own each frame: under llvmpipe, from pictures
stored as the window stores its pixels (app.ui.view.window_order), a copy is
a memcpy, where drawing the panels again or the scene into a sub-rectangle
of the window (whose scissored clear becomes a full quad) costs passes.
glBlitFramebuffer is reached through libGL (app.ui.view.gl_calls); where it
cannot be found, `Blitter.available` is False and callers draw directly
instead.
"""
from __future__ import annotations

import moderngl

from app.ui.view.gl_calls import gl_calls

_READ_FRAMEBUFFER, _DRAW_FRAMEBUFFER, _FRAMEBUFFER = 0x8CA8, 0x8CA9, 0x8D40
_COLOR_BUFFER_BIT, _NEAREST = 0x4000, 0x2600


class Blitter:
    """Colour copies between framebuffers of one moderngl context."""

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._gl = gl_calls()

    @property
    def available(self) -> bool:
        return self._gl is not None

    def copy(self, src: moderngl.Framebuffer, src_rect, dst: moderngl.Framebuffer, dst_origin) -> None:
        """Copy `src_rect` (x, y, w, h; GL pixels, y up) of `src` to `dst` at `dst_origin`.

        The scissor test (which a blit obeys) is off afterwards, as moderngl
        leaves it between passes; moderngl's bound framebuffer is bound again.
        """
        bind, blit = self._gl.BindFramebuffer, self._gl.BlitFramebuffer
        x, y, w, h = src_rect
        dx, dy = dst_origin
        self.ctx.scissor = None
        bind(_READ_FRAMEBUFFER, src.glo)
        bind(_DRAW_FRAMEBUFFER, dst.glo)
        blit(x, y, x + w, y + h, dx, dy, dx + w, dy + h, _COLOR_BUFFER_BIT, _NEAREST)
        bind(_FRAMEBUFFER, self.ctx.fbo.glo)
