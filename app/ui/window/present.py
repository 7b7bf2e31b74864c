"""Putting the frame on screen without losing it: under software GL the
window shows its back buffer with glXCopySubBufferMESA (GLX_MESA_copy_sub_buffer)
instead of a swap. The extension leaves the back buffer as it is, so the
next frame writes only what changed into it (the 3D view while the camera
orbits, nothing when idle), where after a swap its contents are undefined
and every pixel must be written again. Under llvmpipe that matters: writing
the window's buffer costs about 4 ns a pixel (a copy between offscreen
framebuffers, 0.7), while showing the whole buffer is one memcpy to the X
server either way.

Only for llvmpipe on GLX (pyglet's X11 context): with a GPU the swap is
cheap, can wait for the vertical blank, and the frame is composed whole."""
from __future__ import annotations

import logging

log = logging.getLogger(__name__)


class CopyPresenter:
    """Shows the whole back buffer of a pyglet GLX window, keeping it."""

    def __init__(self, native, copy_sub_buffer):
        self.native, self._copy = native, copy_sub_buffer
        self._display, self._drawable = native.context.x_display, native.context.glx_window

    @classmethod
    def for_window(cls, wnd) -> "CopyPresenter | None":
        """The presenter for moderngl-window's pyglet window, or None where
        GLX_MESA_copy_sub_buffer (or a GLX window) is missing."""
        native = getattr(wnd, "_window", None)  # moderngl-window keeps the pyglet window here
        context = getattr(native, "context", None)
        if getattr(context, "glx_window", None) is None:
            return None
        try:
            if not context.config.glx_info.have_extension("GLX_MESA_copy_sub_buffer"):
                return None
            from pyglet.gl import glxext_arb
            return cls(native, glxext_arb.glXCopySubBufferMESA)
        except (AttributeError, ImportError) as exc:
            log.info("no GLX_MESA_copy_sub_buffer: %s", exc)
            return None

    def refit(self) -> None:
        """After the window's size changed: one real swap (of the last frame,
        already on screen). Mesa's software driver reads the window's size
        again only when a swap invalidates its buffers, which the copy never
        does: without this every frame after a resize is drawn into a buffer
        of the old size and shown shifted by the difference in height (GL's
        origin is the bottom left), or cut to the old size."""
        from pyglet.gl import glx
        glx.glXSwapBuffers(self._display, self._drawable)

    def present(self, size: tuple[int, int], box=None) -> None:
        """Show the back buffer (`size`: its pixels), or only its `box` (x, y,
        w, h; GL pixels, y up) where nothing else changed, and take pending events.
        Measured under Xvfb: 0.1 ms and about 0.5 ns a pixel (0.6 ms for 1280x720)."""
        x, y, w, h = box if box is not None else (0, 0, *size)
        if w > 0 and h > 0:  # an empty box: nothing changed, nothing to send
            self._copy(self._display, self._drawable, int(x), int(y), int(w), int(h))
        self.native.dispatch_events()
