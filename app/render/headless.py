"""Rendering without a window, into an offscreen framebuffer."""
from __future__ import annotations

import moderngl
import numpy as np

from app.render.context import max_framebuffer_size
from app.render.current import made_current, new_headless_context, release_all
from app.render.renderer import Renderer
from app.render.targets import OffscreenTarget
from app.render.variant import TERMS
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

    def draw(self, scene: Scene, terms: str = "sum") -> None:
        """Draw without reading back (benchmarks time this with ctx.finish());
        `terms` picks one pane of the terms view (Renderer.draw)."""
        with made_current(self.ctx):
            self.renderer.draw(scene, self.target.framebuffer, self.target.viewport, terms)
            self.target.resolve()

    def read(self) -> np.ndarray:
        """The last frame as an H×W×3 array, row 0 at the top."""
        with made_current(self.ctx):
            return self.target.read(resolve=False)  # draw() resolved

    def render(self, scene: Scene, terms: str = "sum") -> np.ndarray:
        self.draw(scene, terms)
        return self.read()

    def render_terms(self, scene: Scene) -> dict[str, np.ndarray]:
        """The terms view's panes by name, in TERMS order: ambient, diffuse,
        specular and sum, each an H×W×3 array as `render` gives."""
        return {terms: self.render(scene, terms) for terms in TERMS}

    def close(self) -> None:
        if self.ctx is None:
            return
        release_all(self.ctx, (self.renderer, self.target), self._owns_ctx)
        self.ctx = None

    def __enter__(self) -> "HeadlessRenderer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
