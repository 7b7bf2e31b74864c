"""Rendering without a window, into an offscreen framebuffer."""
from __future__ import annotations

import moderngl
import numpy as np

from app.render.context import create_headless_context, max_framebuffer_size
from app.render.renderer import Renderer
from app.scene.errors import SceneError
from app.scene.model import Scene


def check_image_size(width: int, height: int, limit: int) -> None:
    """Refuse a size the GL cannot allocate, before anything is allocated."""
    for key, value in (("width", width), ("height", height)):
        if not 1 <= value <= limit:
            raise SceneError("<render>", f"image.{key}",
                             f"expected a whole number from 1 to {limit} (this GL's maximum), got {value}")


class HeadlessRenderer:
    """Renders scenes to numpy images at a fixed size, reusing GPU resources
    (meshes, programs, the framebuffer) across calls. Use as a context manager
    or call close().

    `float_target=True` renders into a float32 framebuffer (render returns
    float32 colours): tests use it to see a NaN that an 8-bit target would hide.
    `samples` > 0 renders with MSAA and resolves before reading.
    """

    def __init__(self, width: int, height: int, *, samples: int = 0, float_target: bool = False,
                 ctx: moderngl.Context | None = None):
        self.width, self.height = int(width), int(height)
        self._owns_ctx = ctx is None
        self.ctx = ctx or create_headless_context()
        check_image_size(self.width, self.height, max_framebuffer_size(self.ctx))
        self.renderer = Renderer(self.ctx)
        self._float = float_target
        dtype = "f4" if float_target else "f1"
        self._resolved = self._framebuffer(0, dtype)
        self._msaa = self._framebuffer(samples, dtype) if samples > 0 else None
        self._pixels = bytearray(self.width * self.height * 3 * (4 if float_target else 1))

    def _framebuffer(self, samples: int, dtype: str) -> moderngl.Framebuffer:
        size = (self.width, self.height)
        colour = self.ctx.renderbuffer(size, 4, samples=samples, dtype=dtype)
        depth = self.ctx.depth_renderbuffer(size, samples=samples)
        return self.ctx.framebuffer(colour, depth)

    def draw(self, scene: Scene) -> None:
        """Draw without reading back (benchmarks time this with ctx.finish())."""
        target = self._msaa or self._resolved
        self.renderer.draw(scene, target, (0, 0, self.width, self.height))
        if self._msaa is not None:
            self.ctx.copy_framebuffer(self._resolved, self._msaa)

    def read(self) -> np.ndarray:
        """The last frame as an H×W×3 array, row 0 at the top."""
        dtype = "f4" if self._float else "f1"
        self._resolved.read_into(self._pixels, components=3, dtype=dtype)
        image = np.frombuffer(self._pixels, dtype=np.float32 if self._float else np.uint8)
        return image.reshape(self.height, self.width, 3)[::-1].copy()

    def render(self, scene: Scene) -> np.ndarray:
        self.draw(scene)
        return self.read()

    def close(self) -> None:
        if self.ctx is None:
            return
        self.renderer.release()
        for fbo in filter(None, (self._resolved, self._msaa)):
            for attachment in (*fbo.color_attachments, fbo.depth_attachment):
                attachment.release()
            fbo.release()
        if self._owns_ctx:
            self.ctx.release()
        self.ctx = None

    def __enter__(self) -> "HeadlessRenderer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
