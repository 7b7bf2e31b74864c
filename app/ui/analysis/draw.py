"""Drawing the 3D view for the speed-against-error tools: one picture, the
three shading modes side by side (or a wipe between two), the error heat
map; the probed point's vectors over whichever pane holds it. Fills in what
the panels read (state.analysis.probe and .error): the probe from the
float64 model, the error numbers from the GPU pictures, both only when the
scene, the probed pixel or the size changed."""
from __future__ import annotations

import time
from collections import deque

import moderngl

from app.analysis.error_stats import full_scale
from app.model.probe import probe_pixel
from app.model.transforms import projection_matrix
from app.render.error_map import ErrorMap
from app.render.probe_overlay import ProbeOverlay
from app.render.wipe import Wipe, split_column
from app.ui.analysis.contrast import pair_of
from app.ui.analysis.state import COMPARE, COMPARE_MODES, ERROR, WIPE, AnalysisState, ProbeTarget
from app.ui.view.camera import refit
from app.ui.window.layout import Layout
from app.ui.view.panes import Pane, view_panes
from app.ui.state.ui_state import UiState
from app.ui.view.draw import View3D


AVERAGE_FRAMES = 20


class PaneClock:
    """Wall-clock milliseconds per compare pane, the GL finished before and
    after each (timer queries miss llvmpipe's worker threads), averaged."""

    def __init__(self, ctx: moderngl.Context, names):
        self.ctx = ctx
        self.history = {name: deque(maxlen=AVERAGE_FRAMES) for name in names}

    def time(self, name: str, draw) -> None:
        self.ctx.finish()
        start = time.perf_counter()
        draw()
        self.ctx.finish()
        self.history.setdefault(name, deque(maxlen=AVERAGE_FRAMES)).append((time.perf_counter() - start) * 1e3)

    def timings(self) -> tuple[tuple[str, float], ...]:
        return tuple((name, sum(h) / len(h)) for name, h in self.history.items() if h)


def pane_scene(scene, pane: Pane, view_size: tuple[int, int]):
    """What one pane shows: its shading mode, the camera stepped back so the
    view's framing fits the pane's own aspect (a third of the view is narrow)."""
    if pane.shading is None:
        return scene
    (view_w, view_h), (w, h) = view_size, pane.size
    return scene.with_(shading=pane.shading, camera=refit(scene.camera, view_w / view_h, w / h))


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
        self.error_map = ErrorMap(view.renderer, background)   # background: references built off this thread
        self.wipe = Wipe(view.renderer)
        self.probe_overlay = ProbeOverlay(view.ctx, view.renderer.programs)
        self.pane_clock = PaneClock(view.ctx, COMPARE_MODES)
        self.pair_clock = PaneClock(view.ctx, ())   # a contrast pair's two panes, by their labels
        self._probe_key, self._probe = None, None
        self._view_size = (1, 1)  # the whole 3D view's, set each draw
        self.probe_count = 0        # for tests: probes only when something changed

    def draw(self, state: UiState, screen: moderngl.Framebuffer, layout: Layout) -> UiState:
        """Draw the current view mode into `screen`; the state with fresh probe and error numbers."""
        analysis = state.analysis
        panes = view_panes(layout, analysis)
        self._view_size = tuple(layout.viewport()[2:])
        if analysis.view_mode in (COMPARE, ERROR):
            with self.view.timer.span("scene"):
                state = (self._draw_compare(state, screen, panes, layout.viewport()) if analysis.view_mode == COMPARE
                         else self._draw_error(state, screen, panes[0]))
        else:
            self.view.draw(state, screen, panes[0].viewport)
        state = self._probe_panes(state, panes)
        self._draw_probe(state, screen, panes)
        self.ctx.enable_only(moderngl.NOTHING)
        return state

    # -- view modes -----------------------------------------------------------

    def _draw_compare(self, state: UiState, screen, panes: list[Pane], layout_viewport) -> UiState:
        analysis = state.analysis
        pair = pair_of(state.scene, analysis)
        if pair is not None:   # correct | this mistake, lecture | this option
            return self._draw_pair(state, screen, panes, layout_viewport, pair)
        if analysis.compare_layout == WIPE:
            self.wipe.draw(state.scene, analysis.wipe_modes, analysis.wipe_split, screen, panes[0].viewport)
            return state
        self._clear_view(screen, layout_viewport)
        for pane in panes:
            scene = pane_scene(state.scene, pane, self._view_size)
            self.pane_clock.time(pane.shading, lambda: self._draw_scene(state, scene, screen, pane.viewport))
        timings = self.pane_clock.timings()
        return state if timings == analysis.pane_ms else state.with_(analysis=analysis.with_(pane_ms=timings))

    def _draw_pair(self, state: UiState, screen, panes: list[Pane], layout_viewport, pair) -> UiState:
        """The two scenes of a contrast pair: a wipe, or two panes each timed."""
        analysis, scenes = state.analysis, (pair[0][1], pair[1][1])
        if analysis.compare_layout == WIPE:
            self.wipe.draw_scenes(scenes, analysis.wipe_split, screen, panes[0].viewport)
            return state
        self._clear_view(screen, layout_viewport)
        for pane in panes:
            name, scene = pair[pane.side]
            self.pair_clock.time(name, lambda: self._draw_scene(state, scene, screen, pane.viewport))
        timings = tuple(t for t in self.pair_clock.timings() if t[0] in (pair[0][0], pair[1][0]))
        return state if timings == analysis.pane_ms else state.with_(analysis=analysis.with_(pane_ms=timings))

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
        self.error_map.release()
        self.wipe.release()
        self.probe_overlay.release()
