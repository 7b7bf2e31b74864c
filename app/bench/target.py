"""The bench's own framebuffer: 8-bit colour as the product writes it, and a
depth texture whose cleared value tells which pixels the mesh covers."""
from __future__ import annotations

import moderngl
import numpy as np

from app.render.readback import rows_top_first

CLEARED_DEPTH = 1.0


class BenchTarget:
    """Colour (RGBA8 renderbuffer) and depth (texture) at a fixed size."""

    def __init__(self, ctx: moderngl.Context, width: int, height: int):
        self._ctx = ctx
        self.width, self.height = width, height
        self.viewport = (0, 0, width, height)
        self._colour = ctx.renderbuffer((width, height), 4, dtype="f1")
        self._depth = ctx.depth_texture((width, height))
        self.framebuffer = ctx.framebuffer(self._colour, self._depth)

    def read_colour(self) -> np.ndarray:
        """H×W×3 uint8, row 0 at the top."""
        data = self.framebuffer.read(components=3, dtype="f1")
        return rows_top_first(data, (self.height, self.width, 3))

    def read_coverage(self) -> np.ndarray:
        """H×W bool: True where a fragment was written, row 0 at the top."""
        return rows_top_first(self._depth.read(), (self.height, self.width), np.float32) < CLEARED_DEPTH

    def release(self) -> None:
        """Free the GL objects. Framebuffer 0 is bound first: moderngl rebinds the
        last used framebuffer after making a new one, and binding a deleted name is
        GL_INVALID_OPERATION."""
        self._ctx.detect_framebuffer(0).use()
        for thing in (self.framebuffer, self._colour, self._depth):
            thing.release()
