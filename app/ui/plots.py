"""The real window's plotting and view-overlay widgets: implot for the live
curves, imgui draw lists for labels and the error legend over the 3D view.
The only module that calls implot; panels reach it through the
AnalysisWidgets interface, so tests can hand them a scripted one."""
from __future__ import annotations

from typing import Protocol

import numpy as np
from imgui_bundle import imgui, implot, implot3d

from app.model.curves import Curve
from app.ui.widgets import ImguiWidgets, Widgets

PLOT_HEIGHT = 125.0
CURVE_COLOUR = (0.45, 0.75, 1.0, 1.0)
MARK_COLOUR = (1.0, 0.8, 0.25, 1.0)
SHADOW = (0.0, 0.0, 0.0, 0.65)
_PLOT_FLAGS = implot.Flags_.no_legend | implot.Flags_.no_menus | implot.Flags_.no_box_select


class AnalysisWidgets(Widgets, Protocol):
    """Widgets plus what the analysis panels draw: plots and view overlays
    (positions in window units, y down)."""
    def plot(self, title: str, curve: Curve, x_label: str, y_label: str,
             mark: tuple[float, float] | None = None, y_max: float = 1.05) -> None: ...
    def label(self, x: float, y: float, text: str, colour=(1.0, 1.0, 1.0)) -> None: ...
    def colour_bar(self, rect, colours: np.ndarray, ticks: list[tuple[float, str]], caption: str) -> None: ...
    def frame(self, rect, colour=(1.0, 1.0, 1.0)) -> None: ...   # a pane's outline over the view


def _u32(rgba) -> int:
    return imgui.color_convert_float4_to_u32(imgui.ImVec4(*rgba))


class PlotContext:
    """The implot and implot3d contexts, made after the imgui one and destroyed before it."""

    def __init__(self):
        self.context = implot.create_context()
        self.context_3d = implot3d.create_context()

    def release(self) -> None:
        if self.context_3d is not None:
            implot3d.destroy_context(self.context_3d)
            self.context_3d = None
        if self.context is not None:
            implot.destroy_context(self.context)
            self.context = None


class ImguiAnalysisWidgets(ImguiWidgets):
    """ImguiWidgets with implot plots and overlays on imgui's background draw
    list (over the 3D view, under any window)."""

    def plot(self, title, curve, x_label, y_label, mark=None, y_max=1.05):
        if not implot.begin_plot(title, (-1.0, PLOT_HEIGHT), _PLOT_FLAGS):
            return
        implot.setup_axes(x_label, y_label)
        x = np.ascontiguousarray(curve.x, dtype=np.float64)
        y = np.ascontiguousarray(curve.y, dtype=np.float64)
        implot.setup_axes_limits(float(x[0]), float(x[-1]), 0.0, float(y_max), implot.Cond_.always)
        implot.plot_line("curve", x, y, implot.Spec(line_color=imgui.ImVec4(*CURVE_COLOUR), line_weight=2.0))
        if mark is not None:
            mx = min(max(mark[0], float(x[0])), float(x[-1]))
            colour = imgui.ImVec4(*MARK_COLOUR)
            implot.plot_inf_lines("probe", np.array([mx]), implot.Spec(line_color=colour))
            implot.plot_scatter("probe point", np.array([mx]), np.array([float(mark[1])]),
                                implot.Spec(marker=implot.Marker_.circle, marker_size=5.0,
                                            marker_fill_color=colour, marker_line_color=colour))
        implot.end_plot()
        self._note(title)

    def label(self, x, y, text, colour=(1.0, 1.0, 1.0)):
        draw = imgui.get_background_draw_list()
        size = imgui.calc_text_size(text)
        draw.add_rect_filled((x - 3.0, y - 1.0), (x + size.x + 3.0, y + size.y + 1.0), _u32(SHADOW), 3.0)
        draw.add_text((x, y), _u32((*colour, 1.0)), text)

    def frame(self, rect, colour=(1.0, 1.0, 1.0)):
        x, y, w, h = rect
        imgui.get_background_draw_list().add_rect((x - 1.0, y - 1.0), (x + w + 1.0, y + h + 1.0),
                                                  _u32((*colour, 1.0)), 0.0, 2.0)

    def colour_bar(self, rect, colours, ticks, caption):
        """A horizontal gradient of `colours` in rect (x, y, w, h), tick labels
        under it at fractions of its width, `caption` above."""
        draw = imgui.get_background_draw_list()
        x, y, w, h = rect
        line = imgui.get_text_line_height()
        right = x + max(w, imgui.calc_text_size(caption).x)
        draw.add_rect_filled((x - 6.0, y - line - 6.0), (right + 6.0, y + h + line + 6.0), _u32(SHADOW), 4.0)
        draw.add_text((x, y - line - 3.0), _u32((1.0, 1.0, 1.0, 1.0)), caption)
        step = w / len(colours)
        for i, rgb in enumerate(colours):
            left = x + i * step
            draw.add_rect_filled((left, y), (left + step + 0.5, y + h), _u32((*(np.asarray(rgb) / 255.0), 1.0)))
        for fraction, text in ticks:
            width = imgui.calc_text_size(text).x
            tx = min(max(x + fraction * w - width / 2.0, x - 4.0), x + w - width + 4.0)
            draw.add_text((tx, y + h + 2.0), _u32((0.9, 0.9, 0.9, 1.0)), text)
