"""Offscreen framebuffers whose pixels are stored as Mesa stores a window's:
blue-green-red-alpha bytes, top row first. A copy from one of them into the
window is then one memcpy; from moderngl's usual RGBA, bottom-row-first
target the same copy converts and flips every pixel in a drawing pass.

Under llvmpipe that pass is most of what a window frame adds to the scene's
own drawing: a 900x676 view copied into a 1280x720 window measured 2.1 ms,
against 0.3 ms from a target made here (the teapot's scene itself takes
8-9 ms). Two Mesa facts make it work:

- glTexImage2D with the unsized internal format GL_RGBA and pixels given as
  GL_BGRA/GL_UNSIGNED_BYTE makes Mesa store the texture as B8G8R8A8, the
  window's format but for the alpha it ignores (a sized GL_RGBA8, all
  moderngl asks for, stays R8G8B8A8);
- GL_MESA_framebuffer_flip_y stores a framebuffer top row first, as the
  window is: coordinates, gl_FragCoord, scissor and viewport stay GL's.

Drawing into such a framebuffer is drawing into the window: the rasteriser
sees the picture upside down, so a pixel on an edge exactly between two
triangles, or an interpolated value exactly between two levels, may come out
as it does in the window (where the first frame is drawn) rather than as in
`render`'s target, a level apart in a few pixels of a picture. Where the
extension or libGL's entry points are missing, `available` is False and the
window keeps moderngl's targets.
"""
from __future__ import annotations

import ctypes

import moderngl

from app.ui.view.gl_calls import gl_calls

_TEXTURE_2D, _RGBA, _BGRA, _UNSIGNED_BYTE = 0x0DE1, 0x1908, 0x80E1, 0x1401
_FRAMEBUFFER, _FRAMEBUFFER_FLIP_Y_MESA = 0x8D40, 0x8BBB
FLIP_Y_EXTENSION = "GL_MESA_framebuffer_flip_y"


class WindowOrder:
    """Makes framebuffers of one moderngl context stored in the window's order."""

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._gl = gl_calls() if FLIP_Y_EXTENSION in ctx.extensions else None

    @property
    def available(self) -> bool:
        return self._gl is not None

    def framebuffer(self, size: tuple[int, int], samples: int = 0, depth: bool = True) -> moderngl.Framebuffer:
        """B8G8R8A8 colour and, with `depth`, a depth renderbuffer, stored
        top row first. Multisampled, a framebuffer as moderngl makes it: upside
        down, the sample positions would move and an anti-aliased edge come
        out unlike `render`'s; its resolve into a window-ordered picture is a
        pass either way."""
        size = (int(size[0]), int(size[1]))
        if samples:
            colour = self.ctx.renderbuffer(size, 4, samples=samples)
            return self.ctx.framebuffer([colour], self.ctx.depth_renderbuffer(size, samples=samples) if depth else None)
        attachment = self.ctx.depth_renderbuffer(size) if depth else None
        framebuffer = self.ctx.framebuffer([self._bgra_texture(size)], attachment)
        self._flip_y(framebuffer)
        return framebuffer

    def is_window_ordered(self, framebuffer: moderngl.Framebuffer) -> bool:
        """Whether `framebuffer` is stored top row first (GL_FRAMEBUFFER_FLIP_Y_MESA set)."""
        if self._gl is None:
            return False
        gl, value = self._gl, ctypes.c_int(0)
        gl.BindFramebuffer(_FRAMEBUFFER, framebuffer.glo)
        gl.GetFramebufferParameteriv(_FRAMEBUFFER, _FRAMEBUFFER_FLIP_Y_MESA, ctypes.byref(value))
        self._rebind()
        return bool(value.value)

    def _bgra_texture(self, size: tuple[int, int]) -> moderngl.Texture:
        gl = self._gl
        texture = self.ctx.texture(size, 4)
        # The same texture name, its storage made again in the window's format.
        gl.BindTexture(_TEXTURE_2D, texture.glo)
        gl.TexImage2D(_TEXTURE_2D, 0, _RGBA, size[0], size[1], 0, _BGRA, _UNSIGNED_BYTE, None)
        gl.BindTexture(_TEXTURE_2D, 0)
        return texture

    def _flip_y(self, framebuffer: moderngl.Framebuffer) -> None:
        gl = self._gl
        gl.BindFramebuffer(_FRAMEBUFFER, framebuffer.glo)
        gl.FramebufferParameteri(_FRAMEBUFFER, _FRAMEBUFFER_FLIP_Y_MESA, 1)
        self._rebind()

    def _rebind(self) -> None:
        current = self.ctx.fbo  # moderngl's idea of the bound framebuffer: bind it again
        self._gl.BindFramebuffer(_FRAMEBUFFER, current.glo if current is not None else 0)
