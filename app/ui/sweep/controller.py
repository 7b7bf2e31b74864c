"""The GL and process side of the Sweep window: runs the plan the panel
started on app.sweep's worker processes (spawned: none inherits the
window's GL context), polls them each frame without blocking, uploads each
finished cell as a texture for the grid, and writes the sheet on request."""
from __future__ import annotations

import os
from dataclasses import replace

import moderngl
import numpy as np

from app.render.context import ContextError
from app.scene.errors import SceneError
from app.sweep.plan import cells
from app.sweep.sheet import write_sheet
from app.sweep.workers import SweepRun, default_jobs
from app.ui.state.actions import asks_first, describe
from app.ui.state.ui_state import Request, UiState
from app.ui.sweep.panel import sweep_window
from app.ui.state.sweep import CANCEL, SAVE_SHEET, START
from app.ui.sweep.widgets import ImguiSweepWidgets
from app.ui.layout import Layout

MAX_JOBS = 4  # more workers than this only compete with the window for the cores


def with_png_suffix(path: str) -> str:
    return path if path.lower().endswith(".png") else path + ".png"


class SweepController:
    """One per window. `frame(state, layout)` once per frame, inside the imgui
    frame: the Sweep window drawn, then its commands carried out."""

    def __init__(self, ctx: moderngl.Context, imgui_renderer, jobs: int | None = None):
        self.ctx, self.imgui_renderer = ctx, imgui_renderer
        self.jobs = jobs or min(MAX_JOBS, default_jobs())
        self.run: SweepRun | None = None
        self.images: dict[tuple[int, int], np.ndarray] = {}
        self.textures: dict[tuple[int, int], moderngl.Texture] = {}
        self.widgets = ImguiSweepWidgets()

    def frame(self, state: UiState, layout: Layout) -> UiState:
        self.widgets.area = layout.float_area  # its window stays between menu bar and status line
        state = sweep_window(state, self.widgets, layout)
        setup = state.sweep
        if setup.command == START:
            state = self._start(state)
        elif setup.command == CANCEL:
            self._stop()
            state = state.with_(sweep=setup.with_(command=None, running=False)).report("Sweep cancelled")
        if self.run is not None:
            state = self._poll(state)
        return self._save_requests(state)

    # -- rendering ------------------------------------------------------------

    def _start(self, state: UiState) -> UiState:
        self._stop()
        self._forget_textures()
        setup = state.sweep.with_(command=None, finished=0, thumbnails=())
        try:
            self.run = SweepRun(setup.plan, self.jobs)
        except (SceneError, ContextError, OSError) as exc:
            return state.with_(sweep=setup.with_(running=False, error=str(exc)))
        return state.with_(sweep=setup.with_(running=True, error=""))

    def _poll(self, state: UiState) -> UiState:
        setup = state.sweep
        try:
            finished = self.run.poll()
        except (SceneError, ContextError) as exc:  # a worker's one-line error: the run is over
            self._stop()
            return state.with_(sweep=setup.with_(running=False, error=str(exc))).report(str(exc), True)
        for cell, image in finished:
            self._show(cell.index, image)
        thumbnails = tuple(sorted((index, texture.glo) for index, texture in self.textures.items()))
        running = not self.run.done
        setup = setup.with_(finished=len(self.images), thumbnails=thumbnails, running=running)
        if not running:
            self.run = None
            state = state.report(f"Sweep done: {len(self.images)} cells")
        return state.with_(sweep=setup)

    def _show(self, index: tuple[int, int], image: np.ndarray) -> None:
        """Keep the picture for the sheet and upload it for the grid (rows top first, as imgui samples)."""
        self.images[index] = image
        height, width = image.shape[:2]
        texture = self.ctx.texture((width, height), 3, np.ascontiguousarray(image).tobytes())
        texture.filter = moderngl.LINEAR, moderngl.LINEAR
        self.imgui_renderer.register_texture(texture)
        self.textures[index] = texture

    def _stop(self) -> None:
        """Cancel without waiting: the workers end after the cell they hold."""
        if self.run is not None:
            self.run.cancel()
            self.run = None

    def _forget_textures(self) -> None:
        for texture in self.textures.values():
            self.imgui_renderer.forget_texture(texture)
            texture.release()
        self.textures, self.images = {}, {}

    # -- the sheet ------------------------------------------------------------

    def _save_requests(self, state: UiState) -> UiState:
        """Carry out the SAVE_SHEET requests (the other kinds stay queued)."""
        mine = [r for r in state.requests if r.kind == SAVE_SHEET]
        if not mine:
            return state
        state = state.with_(requests=tuple(r for r in state.requests if r.kind != SAVE_SHEET))
        for request in mine:
            state = self._save(state, replace(request, path=with_png_suffix(os.path.abspath(request.path))))
        return state

    def _save(self, state: UiState, request: Request) -> UiState:
        plan = state.sweep.plan
        if plan is None or not state.sweep.complete:
            return state.report("The sweep is not finished: nothing to save", True)
        pending = asks_first(state, request, "sweep sheet")
        if pending:
            return pending
        try:
            write_sheet(request.path, plan, cells(plan), self.images)
        except (OSError, SceneError) as exc:  # SceneError: not enough memory to compose it
            return state.report(describe(exc), True)
        return state.report(f"Saved sheet {request.path}")

    def release(self) -> None:
        if self.run is not None:
            self.run.close()
            self.run = None
        self._forget_textures()
