"""The Lecture figures window in the real window: each figure drawn once
(one a frame, so the window stays responsive) by app.lecture.gallery's own
render_figure on the window's GL context, shown as a texture, and written
from the same pixels when a folder is chosen (WRITE_FIGURES)."""
from __future__ import annotations

import moderngl
import numpy as np
from imgui_bundle import imgui

from app.export.folder import replace_files
from app.lecture.gallery import FIGURES, MARKDOWN, Figure, figure_scene, figures_markdown, render_figure
from app.ui.state.actions import describe
from app.render.headless import HeadlessRenderer
from app.scene.png import png_bytes
from app.ui.figures.panel import figures_state, figures_window
from app.ui.figures.state import WRITE_FIGURES
from app.ui.layout import Layout
from app.ui.plots import ImguiAnalysisWidgets
from app.ui.state.ui_state import UiState
from app.ui.view.draw import View3D


class ImguiFiguresWidgets(ImguiAnalysisWidgets):
    def image(self, texture, size):
        imgui.image(imgui.ImTextureRef(texture), size)


class FiguresController:
    def __init__(self, view: View3D, imgui_renderer):
        self.view, self.ctx, self.imgui_renderer = view, view.ctx, imgui_renderer
        self.widgets = ImguiFiguresWidgets()
        self.pictures: dict[str, np.ndarray] = {}          # name -> H×W×3, as `figures` writes it
        self.textures: dict[str, moderngl.Texture] = {}
        self._drew_this_frame = False

    def _renderer_for(self, width: int, height: int) -> HeadlessRenderer:
        return HeadlessRenderer(width, height, ctx=self.ctx)

    def _draw(self, figure: Figure) -> np.ndarray:
        """The figure as `lighting-explorer figures` draws it (gallery.render_figure)."""
        made = []

        def renderer_for(width: int, height: int) -> HeadlessRenderer:
            made.append(self._renderer_for(width, height))
            return made[-1]
        try:
            return render_figure(renderer_for, figure)
        finally:
            for renderer in made:
                renderer.close()
            self.ctx.enable_only(moderngl.NOTHING)

    def picture(self, figure: Figure):
        """(texture, size) of the figure, drawn at most one new one a frame."""
        if figure.name not in self.pictures:
            if self._drew_this_frame:
                return None
            self._drew_this_frame = True
            self.pictures[figure.name] = self._draw(figure)
        if figure.name not in self.textures:
            image = self.pictures[figure.name]
            texture = self.ctx.texture((image.shape[1], image.shape[0]), 3, np.ascontiguousarray(image[::-1]).tobytes())
            texture.filter = moderngl.LINEAR, moderngl.LINEAR
            self.imgui_renderer.register_texture(texture)
            self.textures[figure.name] = texture
        image = self.pictures[figure.name]
        return self.textures[figure.name].glo, (image.shape[1], image.shape[0])

    def files(self) -> dict[str, bytes | str]:
        """What `figures --out` writes: each PNG with its scene embedded, and figures.md."""
        files: dict[str, bytes | str] = {}
        for figure in FIGURES:
            if figure.name not in self.pictures:
                self.pictures[figure.name] = self._draw(figure)
            files[f"{figure.name}.png"] = png_bytes(self.pictures[figure.name], figure_scene(figure.name))
        files[MARKDOWN] = figures_markdown()
        return files

    def _write_requests(self, state: UiState) -> UiState:
        mine = [r for r in state.requests if r.kind == WRITE_FIGURES and r.confirmed]
        if not mine:
            return state
        state = state.with_(requests=tuple(r for r in state.requests if r not in mine))
        for request in mine:
            try:
                files = self.files()
                replace_files(request.path, files, tuple(files))
                state = state.report(f"Lecture figures: {len(files)} files in {request.path}")
            except OSError as exc:
                state = state.report(describe(exc), True)
        return state

    def frame(self, state: UiState, layout: Layout) -> UiState:
        self._drew_this_frame = False
        self.widgets.area = layout.float_area
        state = self._write_requests(state)
        return figures_window(state, self.widgets, layout, self.picture)

    def release(self) -> None:
        for texture in self.textures.values():
            self.imgui_renderer.forget_texture(texture)
            texture.release()
        self.textures.clear()
