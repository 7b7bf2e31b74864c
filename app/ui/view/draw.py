"""Drawing the 3D view into the window: the shared Renderer in the layout's
viewport, the light markers over it, MSAA through an offscreen target when
chosen, each pass timed by GL timer queries."""
from __future__ import annotations

import moderngl
import numpy as np

from app.render.frame import FrameMatrices
from app.render.overlay import LightOverlay
from app.render.renderer import Renderer
from app.render.targets import OffscreenTarget
from app.ui.view.gpu_timer import GpuTimer
from app.ui.state.ui_state import UiState


def mesh_radius(mesh, matrices: FrameMatrices) -> float:
    """Half the mesh's box diagonal in eye space (the view is rigid: world size)."""
    half_diagonal = 0.5 * float(np.linalg.norm(np.subtract(mesh.bounds_max, mesh.bounds_min)))
    return half_diagonal * float(np.linalg.norm(matrices.model_view[:3, :3], 2))


class View3D:
    """Owns what the window draws the scene with; `renderer` is the same core
    the render command uses."""

    def __init__(self, ctx: moderngl.Context, clear_colour=(0.16, 0.16, 0.17)):
        self.ctx = ctx
        self.renderer = Renderer(ctx)
        self.overlay = LightOverlay(ctx, self.renderer.programs)
        self.timer = GpuTimer(ctx)
        self.clear_colour = clear_colour
        self._msaa: OffscreenTarget | None = None
        self.software = "llvmpipe" in ctx.info.get("GL_RENDERER", "").lower()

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

    def draw(self, state: UiState, screen: moderngl.Framebuffer, viewport) -> None:
        """Draw the scene (and markers) so that `screen` shows it in `viewport`."""
        samples = state.settings.msaa_samples
        with self.timer.span("scene"):
            if samples:
                target = self._msaa_target(screen.size, samples)
                target.framebuffer.clear(*self.clear_colour, 1.0)
                self.draw_scene(state, state.scene, target.framebuffer, viewport)
                # Resolving blit straight into the window: same size, one pass.
                self.ctx.copy_framebuffer(screen, target.multisampled)
            else:
                self.drop_msaa()
                self.draw_scene(state, state.scene, screen, viewport)

    def draw_scene(self, state: UiState, scene, framebuffer, viewport) -> None:
        """`scene` (the state's, or a compare pane's variant of it) and its light markers."""
        self.renderer.draw(scene, framebuffer, viewport)
        if state.settings.show_light:
            mesh = self.renderer.prepared_mesh(scene.mesh)
            matrices = FrameMatrices.of(scene, mesh, viewport[2], viewport[3])
            self.overlay.draw(scene, matrices, framebuffer, viewport, state.selected_light,
                              mesh_radius(mesh, matrices))
        self.ctx.enable_only(moderngl.NOTHING)

    def release(self) -> None:
        self.drop_msaa()
        self.overlay.release()
        self.renderer.release()
        self.timer.release()
