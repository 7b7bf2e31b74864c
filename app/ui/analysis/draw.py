"""Drawing the 3D view for the speed-against-error tools: one picture, the
three shading modes side by side (or a wipe between two), the error heat
map; the probed point's vectors over whichever pane holds it. Fills in what
the panels read (state.analysis.probe and .error): the probe from the
float64 model, the error numbers from the GPU pictures, both only when the
scene, the probed pixel or the size changed."""
from __future__ import annotations

from dataclasses import replace

import moderngl

from app.accuracy.heat_map import full_scale
from app.model.probe import probe_pixel
from app.model.transforms import projection_matrix
from app.render.error_map import ErrorMap
from app.render.probe_overlay import ProbeOverlay
from app.render.wipe import Wipe, split_column
from app.ui.analysis.contrast import pair_of
from app.ui.state.analysis import COMPARE, ERROR, TERMS, WIPE, AnalysisState, ProbeTarget
from app.ui.view.camera import refit
from app.ui.layout import Layout
from app.ui.view.panes import Pane, view_panes
from app.ui.state.ui_state import UiState
from app.ui.view.draw import View3D


def shifted(viewport, origin) -> tuple[int, int, int, int]:
    """A window viewport in a framebuffer whose (0, 0) is the window's
    `origin` (the 3D view's own target starts at the view's corner)."""
    left, bottom, width, height = viewport
    return left - origin[0], bottom - origin[1], width, height


def pane_scene(scene, pane: Pane, view_size: tuple[int, int]):
    """What one pane shows: its shading mode (None: the scene's), the camera
    stepped back so the view's framing fits the pane's own aspect (a third or
    a half of the view is narrow). A pane that keeps the view's framing (the
    single view, the terms view's squares) is the scene itself."""
    if pane.shading is None and not pane.refit:
        return scene
    (view_w, view_h), (w, h) = view_size, pane.size
    camera = refit(scene.camera, view_w / view_h, w / h)
    return scene.with_(shading=pane.shading or scene.shading, camera=camera)


def resized_target(target: ProbeTarget, pane: Pane) -> ProbeTarget:
    """The probed pixel kept at the same place in a pane that changed size."""
    if target.size == pane.size:
        return target
    (x, y), (w, h), (nw, nh) = target.pixel, target.size, pane.size
    return ProbeTarget(target.pane, (min(nw - 1, x * nw // w), min(nh - 1, y * nh // h)), pane.size)


class AnalysisView:
    """Draws through the window's View3D (its renderer, programs and meshes)."""

    def __init__(self, view: View3D, background: bool = False):
        self.view, self.ctx = view, view.ctx
        # Made when first needed: their programs are not compiled before the first frame.
        self._background = background   # the error map's references built off this thread
        self._error_map: ErrorMap | None = None
        self._wipe: Wipe | None = None
        self._probe_overlay: ProbeOverlay | None = None
        self._probe_key, self._probe = None, None
        self._view_size = (1, 1)  # the whole 3D view's, set each draw
        self._stand_in = False      # the last draw showed the scene for a reference still being built
        self.probe_count = 0        # for tests: probes only when something changed

    @property
    def error_map(self) -> ErrorMap:
        self._error_map = self._error_map or ErrorMap(self.view.renderer, self._background)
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
        analysis, self._stand_in = state.analysis, False
        panes = [replace(pane, viewport=shifted(pane.viewport, origin)) for pane in view_panes(layout, analysis)]
        self._view_size = tuple(layout.viewport()[2:])
        if analysis.view_mode in (COMPARE, TERMS, ERROR):
            if view_target:
                state = self._draw_analysis(state, screen, panes, shifted(layout.viewport(), origin))
            else:
                with self.view.timer.span("scene"):
                    state = self._draw_analysis(state, screen, panes, layout.viewport())
        elif view_target:
            self.view.draw_scene(state, state.scene, screen, panes[0].viewport)
        else:
            self.view.draw(state, screen, panes[0].viewport, layout.buffer_size)
        state = self._probe_panes(state, panes)
        self._draw_probe(state, screen, panes)
        self.ctx.enable_only(moderngl.NOTHING)
        return state

    def awaiting_reference(self) -> bool:
        """The last draw showed the scene in place of an error map whose
        reference mesh is still being built (False once it is done: a cached
        picture keyed on this is drawn again then)."""
        return self._stand_in and self._error_map is not None and self._error_map.references.building()

    def _draw_analysis(self, state: UiState, screen, panes: list[Pane], view_viewport) -> UiState:
        if state.analysis.view_mode == COMPARE:
            return self._draw_compare(state, screen, panes, view_viewport)
        if state.analysis.view_mode == TERMS:
            return self._draw_terms(state, screen, panes, view_viewport)
        return self._draw_error(state, screen, panes[0])

    # -- view modes -----------------------------------------------------------

    def _draw_compare(self, state: UiState, screen, panes: list[Pane], layout_viewport) -> UiState:
        analysis = state.analysis
        pair = pair_of(state.scene, analysis)
        if pair is not None:   # correct | this mistake, lecture | this option
            return self._draw_pair(state, screen, panes, layout_viewport, pair)
        if analysis.compare_layout == WIPE:
            self.wipe.draw(state.scene, analysis.wipe_modes, analysis.wipe_split, screen, panes[0].viewport)
            return state
        # No finish per pane: the panes are timed together, as the whole
        # frame's wall time (or the 3D pass's timer query) in the status line.
        self._clear_view(screen, layout_viewport)
        for pane in panes:
            self._draw_scene(state, pane_scene(state.scene, pane, self._view_size), screen, pane.viewport)
        return state

    def _draw_pair(self, state: UiState, screen, panes: list[Pane], layout_viewport, pair) -> UiState:
        """The two scenes of a contrast pair: a wipe, or two panes (timed
        together with the frame, as the compare panes are)."""
        analysis, scenes = state.analysis, (pair[0][1], pair[1][1])
        if analysis.compare_layout == WIPE:
            self.wipe.draw_scenes(scenes, analysis.wipe_split, screen, panes[0].viewport)
            return state
        self._clear_view(screen, layout_viewport)
        for pane in panes:
            self._draw_scene(state, pane_scene(pair[pane.side][1], pane, self._view_size), screen, pane.viewport)
        return state

    def _draw_terms(self, state: UiState, screen, panes: list[Pane], layout_viewport) -> UiState:
        """ambient | diffuse | specular | sum, each its own program variant and
        exactly what `render --terms` writes at the pane's size (no light
        markers: the textbook figure has none); a picked pane first, large."""
        self._clear_view(screen, layout_viewport)
        renderer = self.view.renderer
        if len(panes) > 4:   # the picked pane, then the four small ones
            renderer.draw(state.scene, screen, panes[0].viewport, panes[0].term)
        renderer.draw_terms(state.scene, screen, tuple(pane.viewport for pane in panes[-4:]))
        self.ctx.enable_only(moderngl.NOTHING)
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
        pair = pair_of(state.scene, state.analysis)
        if pair is None:
            stats = self.error_map.update(state.scene, pane.size)
        else:   # |this mistake - correct| or |this option - lecture|
            stats = self.error_map.update_pair(pair[1][1], pair[0][1], pane.size)
        if stats is None:   # the reference mesh is being built: the scene meanwhile
            self.view.draw_scene(state, state.scene, screen, pane.viewport)
            self._stand_in = True
        else:
            self.error_map.draw(screen, pane.viewport, full_scale(state.analysis.error_scale, stats))
        if stats == state.analysis.error:
            return state
        return state.with_(analysis=state.analysis.with_(error=stats))

    # -- the probe ------------------------------------------------------------

    def _probe_panes(self, state: UiState, panes: list[Pane]) -> UiState:
        """A contrast pane probes its own scene (analysis.probed says which), a
        contrast wipe the side of the divider the pixel is on; any other pane
        the scene itself."""
        at, pair = state.analysis.probe_at, pair_of(state.scene, state.analysis)
        side = panes[at.pane].side if at is not None and at.pane < len(panes) else None
        if pair is not None and at is not None and side is None and state.analysis.view_mode == COMPARE:
            side = int(at.pixel[0] >= split_column(state.analysis.wipe_split, at.size[0]))   # the wipe
        if pair is None or side is None:
            probed = self._update_probe(state, panes)
            analysis = probed.analysis
            return probed if analysis.probed is None else probed.with_(analysis=analysis.with_(probed=None))
        scene = pair[side][1]
        analysis = self._update_probe(state.with_(scene=scene), panes).analysis
        return state.with_(analysis=analysis if analysis.probed is scene else analysis.with_(probed=scene))

    def _update_probe(self, state: UiState, panes: list[Pane]) -> UiState:
        analysis: AnalysisState = state.analysis
        target = analysis.probe_at
        if target is None or target.pane >= len(panes):
            return state if target is None and analysis.probe is None else state.with_(analysis=analysis.cleared_probe())
        target = resized_target(target, panes[target.pane])
        # The pane's camera (its pixel is in that picture), the scene's own shading.
        scene = state.scene.with_(camera=pane_scene(state.scene, panes[target.pane], self._view_size).camera)
        key = (scene, target)
        if key != self._probe_key:
            mesh = self.view.renderer.prepared_mesh(scene.mesh)
            self._probe = probe_pixel(scene, mesh, *target.size, *target.pixel)
            self._probe_key, self.probe_count = key, self.probe_count + 1
        if target == analysis.probe_at and self._probe is analysis.probe:
            return state
        return state.with_(analysis=analysis.with_(probe_at=target, probe=self._probe))

    def _draw_probe(self, state: UiState, screen, panes: list[Pane]) -> None:
        analysis = state.analysis
        if analysis.probe is None or analysis.probe_at is None:
            return
        pane = panes[analysis.probe_at.pane]
        projection = projection_matrix(pane_scene(state.scene, pane, self._view_size).camera, *pane.size)
        self.probe_overlay.draw(analysis.probe, projection, screen, pane.viewport)

    def release(self) -> None:
        for part in (self._error_map, self._wipe, self._probe_overlay):
            if part is not None:
                part.release()
