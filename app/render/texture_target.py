"""A framebuffer whose colour and depth are textures, so a later pass can
sample what the renderer drew (the error map, the wipe). OffscreenTarget
keeps renderbuffers, which only blit and read."""
from __future__ import annotations

import moderngl
import numpy as np

from app.render.readback import rows_top_first


class TextureTarget:
    """RGBA8 colour and depth textures of `width`×`height`, nearest filtering."""

    def __init__(self, ctx: moderngl.Context, width: int, height: int):
        self.ctx = ctx
        self.width, self.height = int(width), int(height)
        self.colour = ctx.texture(self.size, 4)
        self.depth = ctx.depth_texture(self.size)
        self.depth.compare_func = ""          # sample depth values, not a shadow comparison
        for texture in (self.colour, self.depth):
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            texture.repeat_x = texture.repeat_y = False
        self.framebuffer = ctx.framebuffer([self.colour], self.depth)

    @property
    def size(self) -> tuple[int, int]:
        return self.width, self.height

    @property
    def viewport(self) -> tuple[int, int, int, int]:
        return 0, 0, self.width, self.height

    def read_colour(self) -> np.ndarray:
        """H×W×3 uint8, row 0 at the top."""
        data = self.colour.read()
        return rows_top_first(data, (self.height, self.width, 4))[:, :, :3]

    def read_depth(self) -> np.ndarray:
        """H×W float32 window depth (1.0 where nothing was drawn), row 0 at the top."""
        data = self.depth.read()
        return rows_top_first(data, (self.height, self.width), np.float32)

    def covered(self) -> np.ndarray:
        """H×W bool: the mesh was drawn there."""
        return self.read_depth() < 1.0

    def release(self) -> None:
        if self.ctx.fbo is self.framebuffer:
            # as OffscreenTarget.release: never leave moderngl bound to a deleted name
            self.ctx.detect_framebuffer(0).use()
        self.framebuffer.release()
        self.colour.release()
        self.depth.release()
