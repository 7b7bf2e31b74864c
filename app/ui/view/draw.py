"""Drawing the 3D view into the window: the shared Renderer in the layout's
viewport, the light markers over it, MSAA through an offscreen target when
chosen, each pass timed by GL timer queries.

The view is drawn into an offscreen target of exactly its size (as the
`render` command's core draws) and only when what it shows changed; that
picture is copied into the window when it is needed, so an idle window or one
whose panels change draws no scene at all. `update` draws, `show` copies."""
from __future__ import annotations

import math
import weakref

import moderngl
import numpy as np

from app.render.frame import FrameMatrices
from app.render.overlay import LightOverlay
from app.render.renderer import Renderer
from app.render.screen_box import enclosing_points, projected_box, union
from app.render.targets import OffscreenTarget
from app.render.variant import Variant
from app.scene.model import Transform
from app.ui.view.blit import Blitter
from app.ui.view.gpu_timer import GpuTimer
from app.ui.view.window_order import WindowOrder
from app.ui.state.ui_state import UiState


def view_key(state: UiState, renderer: Renderer, viewport, *more) -> tuple:
    """Everything the 3D view's picture depends on: equal keys, equal pictures.
    The error numbers are an output of drawing, not an input; the upload
    count catches a mesh read again under the same spec (a load, a reference
    mesh adopted); the shader lab's text and the frame's program catch the lab
    drawing another function. `more`: what the caller knows besides (the
    error view waiting for its reference)."""
    override = renderer.lighting_override
    lab_text = override.source if override is not None else None
    program = renderer.frame_program(Variant.of(state.scene))
    return (state.scene, state.settings, state.selected_light, state.analysis.with_(error=None),
            state.mesh, state.world.gizmo_in_view, tuple(viewport), renderer.upload_count,
            lab_text, program, *more)


def mesh_radius(mesh, transform: Transform) -> float:
    """Half the mesh's box diagonal in eye space. The view is rigid and the
    model matrix is T·R·S, so lengths grow by at most the largest |scale|
    (the spectral norm of its 3x3, without an SVD every frame)."""
    half_diagonal = 0.5 * math.dist(mesh.bounds_max, mesh.bounds_min)
    return half_diagonal * max(abs(float(s)) for s in transform.scale)


def scene_box(enclosing: np.ndarray, matrices: FrameMatrices, size: tuple[int, int], markers) -> tuple | None:
    """The box (view pixels) outside which a draw of a mesh with `enclosing`
    points (screen_box.enclosing_points: their hull holds the mesh) and of
    the marker lines with corners `markers` (eye space) leaves only the
    background; None: anywhere."""
    box = projected_box(matrices.projection @ matrices.model_view, enclosing, size)
    for corners in markers:
        box = union(box, projected_box(matrices.projection, corners, size))
    return box


class View3D:
    """Owns what the window draws the scene with; `renderer` is the same core
    the render command uses."""

    def __init__(self, ctx: moderngl.Context, clear_colour=(0.16, 0.16, 0.17)):
        self.ctx = ctx
        self.renderer = Renderer(ctx)
        self.overlay = LightOverlay(ctx, self.renderer.programs)
        self.software = "llvmpipe" in ctx.info.get("GL_RENDERER", "").lower()
        self.timer = GpuTimer(ctx, enabled=not self.software)
        self.clear_colour = clear_colour
        self.blitter = Blitter(ctx)
        self.cached = self.blitter.available  # False: draw into the window every frame (as before)
        # The picture stored as the window stores its pixels: copied in with a memcpy.
        self.window_order = WindowOrder(ctx)
        self._msaa: OffscreenTarget | None = None
        self._picture: OffscreenTarget | None = None  # the view as last drawn, of its exact size
        self._picture_key = None
        self._last_draw = None  # (mesh, matrices, size, marker corners) of the last draw_scene
        self._enclosing = None  # (a weak reference to a mesh, its enclosing_points)
        self.redraw_count = 0  # for tests and the benchmark: scenes actually drawn
        # 8-bit levels a frame's picture may be off the full mesh's (a level of
        # detail, app.render.lod): set by the window while a drag lasts, else 0.
        self.max_error = 0.0
        self.last_choice = None  # the level of detail the view's last scene drew (other views draw too)

    def _msaa_target(self, size: tuple[int, int], samples: int) -> OffscreenTarget:
        """A window-sized multisampled target, remade when the size or count changes."""
        if self._msaa is None or (self._msaa.size, self._msaa.samples) != (size, samples):
            self.drop_msaa()
            self._msaa = OffscreenTarget(self.ctx, *size, samples=samples, readable=False)
        return self._msaa

    def drop_msaa(self) -> None:
        if self._msaa is not None:
            self._msaa.release()
            self._msaa = None

    def _picture_target(self, size: tuple[int, int], samples: int) -> OffscreenTarget:
        if self._picture is None or (self._picture.size, self._picture.samples) != (size, samples):
            self.drop_picture()
            make = self.window_order.framebuffer if self.window_order.available else None
            self._picture = OffscreenTarget(self.ctx, *size, samples=samples, make_framebuffer=make)
        return self._picture

    @property
    def picture(self) -> OffscreenTarget | None:
        """The view as last drawn (None before the first cached frame)."""
        return self._picture

    def drop_picture(self) -> None:
        if self._picture is not None:
            self._picture.release()
            self._picture, self._picture_key = None, None

    def update(self, key, size: tuple[int, int], samples: int, draw) -> bool:
        """Draw the view into its own target (`size`, `samples` deep, the view
        at its origin) with `draw(framebuffer)`, only when `key` changed since
        the last draw; True when it drew."""
        target = self._picture_target(tuple(size), samples)
        # The frame after a drag that drew a level of detail draws the full mesh again.
        if key == self._picture_key and not (self.max_error == 0 and self.drew_level):
            return False
        with self.timer.span("scene"):
            draw(target.framebuffer)
            target.resolve()
        self._picture_key, self.redraw_count = key, self.redraw_count + 1
        return True

    @property
    def drew_level(self) -> bool:
        """Whether the view's last scene was a level of detail, not the full mesh."""
        choice = self.last_choice
        return choice is not None and choice.level is not None

    def show(self, screen: moderngl.Framebuffer, viewport, box=None) -> None:
        """Copy the view's picture into `viewport` of `screen` (one pass), or
        only its `box` (app.render.screen_box: view pixels) where the rest is
        known to be in `screen` already."""
        x, y = viewport[:2]
        if box is None:
            self.blitter.copy(self._picture.resolved, self._picture.viewport, screen, (x, y))
        elif box[2] and box[3]:
            self.blitter.copy(self._picture.resolved, box, screen, (x + box[0], y + box[1]))

    def draw(self, state: UiState, screen: moderngl.Framebuffer, viewport, screen_size) -> None:
        """Draw the scene (and markers) so that `screen` (`screen_size` pixels)
        shows it in `viewport` (the uncached path: straight into the window,
        every frame)."""
        samples = state.settings.msaa_samples
        with self.timer.span("scene"):
            if samples:
                target = self._msaa_target(tuple(screen_size), samples)
                target.framebuffer.clear(*self.clear_colour, 1.0)
                self.draw_scene(state, state.scene, target.framebuffer, viewport)
                # Resolving blit straight into the window: same size, one pass
                # (moderngl's copy takes the screen's size from when it was made).
                if self.blitter.available:
                    self.blitter.copy(target.multisampled, (0, 0, *screen_size), screen, (0, 0))
                else:
                    self.ctx.copy_framebuffer(screen, target.multisampled)
            else:
                self.drop_msaa()
                self.draw_scene(state, state.scene, screen, viewport)

    def draw_scene(self, state: UiState, scene, framebuffer, viewport) -> None:
        """`scene` (the state's, or a compare pane's variant of it) and its
        light markers; last_scene_box says where in `viewport` they can be."""
        matrices = self.renderer.draw(scene, framebuffer, viewport, max_error=self.max_error)
        self.last_choice = self.renderer.last_choice
        mesh = self.renderer.prepared_mesh(scene.mesh)
        markers = []
        if state.settings.show_light:
            markers = self.overlay.draw(scene, matrices, framebuffer, viewport, state.selected_light,
                                      mesh_radius(mesh, scene.transform))
        self.ctx.enable_only(moderngl.NOTHING)
        self._last_draw = (mesh, matrices, tuple(viewport[2:]), markers)

    def last_scene_box(self) -> tuple | None:
        """scene_box of the last draw_scene (worked out only when asked: the
        compare panes never are)."""
        if self._last_draw is None:
            return None
        mesh, *rest = self._last_draw
        return scene_box(self._enclosing_points(mesh), *rest)

    def _enclosing_points(self, mesh) -> np.ndarray:
        """enclosing_points of `mesh`, found once per mesh (about 60 ns a vertex).
        The mesh is held weakly: a mesh dropped for another is not kept alive."""
        if self._enclosing is None or self._enclosing[0]() is not mesh:
            points = enclosing_points(mesh.positions, (mesh.bounds_min, mesh.bounds_max))
            self._enclosing = (weakref.ref(mesh), points)
        return self._enclosing[1]

    def release(self) -> None:
        self.drop_msaa()
        self.drop_picture()
        self.overlay.release()
        self.renderer.release()
        self.timer.release()
