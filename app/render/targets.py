"""Offscreen framebuffers the renderer draws into: colour and depth at one
size, optionally multisampled (MSAA) and resolved into a single-sample copy
before reading. The headless renderer, window screenshots and the window's
MSAA view all use this one class."""
from __future__ import annotations

import moderngl
import numpy as np

from app.render.readback import rows_top_first


class OffscreenTarget:
    """A colour + depth framebuffer of `width`×`height`.

    `samples` > 0 draws into a multisampled framebuffer; `resolve()` (which
    `read()` calls) blits it into the single-sample one. `dtype` is "f1"
    (8-bit colour) or "f4" (float32, where an 8-bit target would hide a NaN).
    `make_framebuffer(size, samples)`, when given, makes each framebuffer in
    place of the renderbuffers here (the window's targets stored in its order:
    app.ui.view.window_order).
    """

    def __init__(self, ctx: moderngl.Context, width: int, height: int, *, samples: int = 0,
                 dtype: str = "f1", readable: bool = True, make_framebuffer=None):
        self.ctx = ctx
        self._make_framebuffer = make_framebuffer
        self.width, self.height = int(width), int(height)
        self.samples, self.dtype = int(samples), dtype
        self.multisampled = self._framebuffer(self.samples) if self.samples > 0 else None
        # A multisampled target the caller resolves elsewhere (the window blits
        # it straight to the screen) needs no single-sample copy to read from.
        readable = readable or self.multisampled is None
        self.resolved = self._framebuffer(0) if readable else None
        itemsize = 4 if dtype == "f4" else 1
        self._pixels = bytearray(self.width * self.height * 3 * itemsize) if readable else None

    def _framebuffer(self, samples: int) -> moderngl.Framebuffer:
        size = (self.width, self.height)
        if self._make_framebuffer is not None:
            return self._make_framebuffer(size, samples)
        colour = self.ctx.renderbuffer(size, 4, samples=samples, dtype=self.dtype)
        depth = self.ctx.depth_renderbuffer(size, samples=samples)
        return self.ctx.framebuffer(colour, depth)

    @property
    def size(self) -> tuple[int, int]:
        return self.width, self.height

    @property
    def framebuffer(self) -> moderngl.Framebuffer:
        """The framebuffer to draw into."""
        return self.multisampled or self.resolved

    @property
    def viewport(self) -> tuple[int, int, int, int]:
        return 0, 0, self.width, self.height

    def resolve(self) -> None:
        """Average the samples into the single-sample framebuffer (no-op without MSAA)."""
        if self.multisampled is not None and self.resolved is not None:
            self.ctx.copy_framebuffer(self.resolved, self.multisampled)

    def read(self, resolve: bool = True) -> np.ndarray:
        """The picture as an H×W×3 array (uint8, or float32 for "f4"), row 0 at
        the top. `resolve=False` skips the MSAA resolve a caller already did."""
        if resolve:
            self.resolve()
        self.resolved.read_into(self._pixels, components=3, dtype=self.dtype)
        return rows_top_first(self._pixels, (self.height, self.width, 3),
                              np.float32 if self.dtype == "f4" else np.uint8)

    def release(self) -> None:
        mine = [fbo for fbo in (self.resolved, self.multisampled) if fbo is not None]
        if any(self.ctx.fbo is fbo for fbo in mine):
            # moderngl rebinds its current framebuffer by name when making the
            # next one: a deleted name there is GL_INVALID_OPERATION.
            self.ctx.detect_framebuffer(0).use()
        for fbo in mine:
            for attachment in (*fbo.color_attachments, fbo.depth_attachment):
                attachment.release()
            fbo.release()
        self.resolved = self.multisampled = None
