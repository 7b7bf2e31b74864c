"""Rendering without a window, into an offscreen framebuffer."""
from __future__ import annotations

import math
from dataclasses import replace

import moderngl
import numpy as np

from app.mesh.arrays import fingerprint, mesh_arrays, mesh_data
from app.mesh.prepare import prepare
from app.render.context import ContextError, max_framebuffer_size
from app.render.current import made_current, new_headless_context, release_all
from app.render.renderer import Renderer
from app.render.targets import OffscreenTarget
from app.render.variant import TERMS
from app.scene.errors import SceneError
from app.scene.model import MeshSpec, Scene, checked_elsewhere

MEMORY_PREFIX = "memory:"  # the MeshSpec source an in-memory mesh is held under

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

    `mesh=`: draw the scene with a mesh held in memory instead of its
    mesh.source: a trimesh.Trimesh or a (positions, faces[, normals]) tuple
    of arrays, drawn exactly as the same mesh written to an OBJ file
    (app.mesh.arrays); the scene's normalize and crease angle apply. The
    last such mesh stays uploaded while the same arrays come again.
    """

    def __init__(self, width: int, height: int, *, samples: int = 0, float_target: bool = False,
                 ctx: moderngl.Context | None = None):
        self.width, self.height = int(width), int(height)
        self._owns_ctx = ctx is None
        self._memory_spec: MeshSpec | None = None
        self.ctx = ctx or new_headless_context()
        with made_current(self.ctx):
            check_image_size(self.width, self.height, max_framebuffer_size(self.ctx))
            self.renderer = Renderer(self.ctx)
            self.target = OffscreenTarget(self.ctx, self.width, self.height, samples=samples,
                                          dtype="f4" if float_target else "f1")

    def prepare(self, scene: Scene, mesh=None) -> None:
        """Load and upload the scene's mesh now (draw does it on first use):
        the command line shows loading as its own step."""
        with made_current(self._open()):
            self.renderer.gpu_mesh(self._drawn(scene, mesh).mesh)

    def draw(self, scene: Scene, terms: str = "sum", mesh=None, max_error: float = 0.0) -> None:
        """Draw without reading back (benchmarks time this with ctx.finish());
        `terms` picks one pane of the terms view (Renderer.draw); max_error: see render."""
        with made_current(self._open()):
            self.renderer.draw(self._drawn(scene, mesh), self.target.framebuffer, self.target.viewport, terms,
                               self.check_max_error(max_error))
            self.target.resolve()

    def read(self) -> np.ndarray:
        """The last frame as an H×W×3 array, row 0 at the top."""
        with made_current(self._open()):
            return self.target.read(resolve=False)  # draw() resolved

    def render(self, scene: Scene, terms: str = "sum", mesh=None, max_error: float = 0.0) -> np.ndarray:
        """The scene's picture. max_error > 0 (8-bit levels): draw the
        coarsest level of detail whose picture stays within that of the full
        mesh's outside at most 0.1 % of the mesh's pixels (app.render.lod);
        0: the full mesh. What was drawn: `last_choice`."""
        self.draw(scene, terms, mesh, max_error)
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

    def render_terms(self, scene: Scene, mesh=None) -> dict[str, np.ndarray]:
        """The terms view's panes by name, in TERMS order: ambient, diffuse,
        specular and sum, each an H×W×3 array as `render` gives."""
        return {terms: self.render(scene, terms, mesh) for terms in TERMS}

    def _open(self) -> moderngl.Context:
        if self.ctx is None:
            raise ContextError("this HeadlessRenderer is closed (close() was called, or its with block "
                               "ended): make a new one to render again")
        return self.ctx

    def _drawn(self, scene: Scene, mesh) -> Scene:
        """The scene as drawn: with an in-memory mesh, under a MeshSpec named
        by the arrays' content, uploaded here when they are new."""
        if mesh is None:
            return scene
        arrays = mesh_arrays(mesh)
        spec = MeshSpec(MEMORY_PREFIX + fingerprint(arrays), scene.mesh.normalize, scene.mesh.crease_angle_deg)
        if spec != self._memory_spec:
            if self._memory_spec is not None:
                self.renderer.forget_mesh(self._memory_spec)  # one in-memory mesh held at a time
            self._memory_spec = None
            self.renderer.adopt_mesh(spec, prepare(mesh_data(arrays, spec.crease_angle_deg), spec.normalize), None)
            self._memory_spec = spec
        with checked_elsewhere():  # the scene is checked; the spec names no file on purpose
            return replace(scene, mesh=spec)

    def close(self) -> None:
        if self.ctx is None:
            return
        release_all(self.ctx, (self.renderer, self.target), self._owns_ctx)
        self.ctx = None

    def __enter__(self) -> "HeadlessRenderer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
