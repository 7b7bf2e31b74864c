"""Rendering without a window, into an offscreen framebuffer."""
from __future__ import annotations

import math

import moderngl
import numpy as np

from app.render.context import max_framebuffer_size
from app.render.current import made_current, new_headless_context, release_all
from app.render.renderer import Renderer
from app.render.targets import OffscreenTarget
from app.scene.errors import SceneError
from app.scene.model import Scene

MAX_ERROR_LEVELS = 255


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

    Each call makes this renderer's context current first (see
    app.render.current), so several renderers, and a window, can be open in
    one process and used in any order.

    `float_target=True` renders into a float32 framebuffer (render returns
    float32 colours): tests use it to see a NaN that an 8-bit target would hide.
    `samples` > 0 renders with MSAA and resolves before reading.
    """

    def __init__(self, width: int, height: int, *, samples: int = 0, float_target: bool = False,
                 ctx: moderngl.Context | None = None):
        self.width, self.height = int(width), int(height)
        self._owns_ctx = ctx is None
        self.ctx = ctx or new_headless_context()
        with made_current(self.ctx):
            check_image_size(self.width, self.height, max_framebuffer_size(self.ctx))
            self.renderer = Renderer(self.ctx)
            self.target = OffscreenTarget(self.ctx, self.width, self.height, samples=samples,
                                          dtype="f4" if float_target else "f1")

    def prepare(self, scene: Scene) -> None:
        """Load and upload the scene's mesh now (draw does it on first use):
        the command line shows loading as its own step."""
        with made_current(self.ctx):
            self.renderer.gpu_mesh(scene.mesh)

    def draw(self, scene: Scene, max_error: float = 0.0) -> None:
        """Draw without reading back (benchmarks time this with ctx.finish()).
        max_error: see render."""
        with made_current(self.ctx):
            self.renderer.draw(scene, self.target.framebuffer, self.target.viewport,
                               self.check_max_error(max_error))
            self.target.resolve()

    def read(self) -> np.ndarray:
        """The last frame as an H×W×3 array, row 0 at the top."""
        with made_current(self.ctx):
            return self.target.read(resolve=False)  # draw() resolved

    def render(self, scene: Scene, max_error: float = 0.0) -> np.ndarray:
        """The scene's picture. max_error > 0 (8-bit levels): draw the
        coarsest level of detail whose picture stays within that of the full
        mesh's outside at most 0.1 % of the mesh's pixels (app.render.lod);
        0: the full mesh. What was drawn: `last_choice`."""
        self.draw(scene, max_error)
        return self.read()

    @staticmethod
    def check_max_error(max_error: float) -> float:
        """A max_error as a float, or SceneError naming it."""
        try:
            value = float(max_error)
        except (TypeError, ValueError):
            value = math.nan
        if isinstance(max_error, bool) or not 0.0 <= value <= MAX_ERROR_LEVELS:
            raise SceneError("<render>", "max_error",
                             f"expected a number of 8-bit levels from 0 to {MAX_ERROR_LEVELS}, got {max_error!r}")
        return value

    @property
    def last_choice(self):
        """The level the last frame drew (app.render.lod.Choice), None before any."""
        return self.renderer.last_choice

    def close(self) -> None:
        if self.ctx is None:
            return
        release_all(self.ctx, (self.renderer, self.target), self._owns_ctx)
        self.ctx = None

    def __enter__(self) -> "HeadlessRenderer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
