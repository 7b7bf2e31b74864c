"""Drawing the 3D view for the speed-against-error tools: one picture, the
three shading modes side by side (or a wipe between two), the error heat
map; the probed point's vectors over whichever pane holds it. Fills in what
the panels read (state.analysis.probe and .error): the probe from the
float64 model, the error numbers from the GPU pictures, both only when the
scene, the probed pixel or the size changed."""
from __future__ import annotations

from dataclasses import replace

import moderngl

from app.analysis.error_stats import full_scale
from app.model.probe import probe_pixel
from app.model.transforms import projection_matrix
from app.render.error_map import ErrorMap
from app.render.probe_overlay import ProbeOverlay
from app.render.wipe import Wipe
from app.ui.analysis.state import COMPARE, ERROR, WIPE, AnalysisState, ProbeTarget
from app.ui.window.layout import Layout
from app.ui.view.panes import Pane, view_panes
from app.ui.state.ui_state import UiState
from app.ui.view.draw import View3D


def shifted(viewport, origin) -> tuple[int, int, int, int]:
    """A window viewport in a framebuffer whose (0, 0) is the window's
    `origin` (the 3D view's own target starts at the view's corner)."""
    left, bottom, width, height = viewport
    return left - origin[0], bottom - origin[1], width, height


def resized_target(target: ProbeTarget, pane: Pane) -> ProbeTarget:
    """The probed pixel kept at the same place in a pane that changed size."""
    if target.size == pane.size:
        return target
    (x, y), (w, h), (nw, nh) = target.pixel, target.size, pane.size
    return ProbeTarget(target.pane, (min(nw - 1, x * nw // w), min(nh - 1, y * nh // h)), pane.size)


class AnalysisView:
    """Draws through the window's View3D (its renderer, programs and meshes)."""

    def __init__(self, view: View3D):
        self.view, self.ctx = view, view.ctx
        # Made when first needed: their programs are not compiled before the first frame.
        self._error_map: ErrorMap | None = None
        self._wipe: Wipe | None = None
        self._probe_overlay: ProbeOverlay | None = None
        self._probe_key, self._probe = None, None
        self.probe_count = 0        # for tests: probes only when something changed

    @property
    def error_map(self) -> ErrorMap:
        self._error_map = self._error_map or ErrorMap(self.view.renderer)
        return self._error_map

    @property
    def wipe(self) -> Wipe:
        self._wipe = self._wipe or Wipe(self.view.renderer)
        return self._wipe

    @property
    def probe_overlay(self) -> ProbeOverlay:
        self._probe_overlay = self._probe_overlay or ProbeOverlay(self.ctx, self.view.renderer.programs)
        return self._probe_overlay

    def draw(self, state: UiState, screen: moderngl.Framebuffer, layout: Layout, origin=(0, 0),
             view_target: bool = False) -> UiState:
        """Draw the current view mode into `screen`; the state with fresh probe and error numbers.
        `view_target`: `screen` is the 3D view's own target (its (0, 0) at the
        window's `origin`, multisampled as the settings ask), timed by the caller."""
        analysis = state.analysis
        panes = [replace(pane, viewport=shifted(pane.viewport, origin)) for pane in view_panes(layout, analysis)]
        if analysis.view_mode in (COMPARE, ERROR):
            if view_target:
                state = self._draw_analysis(state, screen, panes, shifted(layout.viewport(), origin))
            else:
                with self.view.timer.span("scene"):
                    state = self._draw_analysis(state, screen, panes, layout.viewport())
        elif view_target:
            self.view.draw_scene(state, state.scene, screen, panes[0].viewport)
        else:
            self.view.draw(state, screen, panes[0].viewport)
        state = self._update_probe(state, panes)
        self._draw_probe(state, screen, panes)
        self.ctx.enable_only(moderngl.NOTHING)
        return state

    def _draw_analysis(self, state: UiState, screen, panes: list[Pane], view_viewport) -> UiState:
        if state.analysis.view_mode == COMPARE:
            return self._draw_compare(state, screen, panes, view_viewport)
        return self._draw_error(state, screen, panes[0])

    # -- view modes -----------------------------------------------------------

    def _draw_compare(self, state: UiState, screen, panes: list[Pane], layout_viewport) -> UiState:
        analysis = state.analysis
        if analysis.compare_layout == WIPE:
            self.wipe.draw(state.scene, analysis.wipe_modes, analysis.wipe_split, screen, panes[0].viewport)
            return state
        # No finish per pane: the panes are timed together, as the whole
        # frame's wall time (or the 3D pass's timer query) in the status line.
        self._clear_view(screen, layout_viewport)
        for pane in panes:
            self._draw_scene(state, state.scene.with_(shading=pane.shading), screen, pane.viewport)
        return state

    def _clear_view(self, screen, viewport) -> None:
        """The gaps between panes: the window is not cleared as a whole."""
        self.ctx.scissor = viewport
        screen.use()
        screen.viewport = viewport
        screen.clear(*self.view.clear_colour, 1.0)
        self.ctx.scissor = None

    def _draw_scene(self, state: UiState, scene, screen, viewport) -> None:
        """One pane as the single view draws it (no MSAA: panes share the screen)."""
        self.view.draw_scene(state, scene, screen, viewport)

    def _draw_error(self, state: UiState, screen, pane: Pane) -> UiState:
        stats = self.error_map.update(state.scene, pane.size)
        self.error_map.draw(screen, pane.viewport, full_scale(state.analysis.error_scale, stats))
        if stats == state.analysis.error:
            return state
        return state.with_(analysis=state.analysis.with_(error=stats))

    # -- the probe ------------------------------------------------------------

    def _update_probe(self, state: UiState, panes: list[Pane]) -> UiState:
        analysis: AnalysisState = state.analysis
        target = analysis.probe_at
        if target is None or target.pane >= len(panes):
            return state if target is None and analysis.probe is None else state.with_(analysis=analysis.cleared_probe())
        target = resized_target(target, panes[target.pane])
        key = (state.scene, target)
        if key != self._probe_key:
            mesh = self.view.renderer.prepared_mesh(state.scene.mesh)
            self._probe = probe_pixel(state.scene, mesh, *target.size, *target.pixel)
            self._probe_key, self.probe_count = key, self.probe_count + 1
        if target == analysis.probe_at and self._probe is analysis.probe:
            return state
        return state.with_(analysis=analysis.with_(probe_at=target, probe=self._probe))

    def _draw_probe(self, state: UiState, screen, panes: list[Pane]) -> None:
        analysis = state.analysis
        if analysis.probe is None or analysis.probe_at is None:
            return
        pane = panes[analysis.probe_at.pane]
        projection = projection_matrix(state.scene.camera, *pane.size)
        self.probe_overlay.draw(analysis.probe, projection, screen, pane.viewport)

    def release(self) -> None:
        for part in (self._error_map, self._wipe, self._probe_overlay):
            if part is not None:
                part.release()
