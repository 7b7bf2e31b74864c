"""Where the 3D view's pictures go: one pane (single and error views, and the
wipe), or three side by side (compare), in window units and as GL viewports;
and which pixel of which pane the pointer is over."""
from __future__ import annotations

import math
from dataclasses import dataclass

from app.model.lighting import TERMS as TERM_NAMES
from app.ui.state.analysis import COMPARE, COMPARE_MODES, SHADING, SIDE_BY_SIDE, TERMS, VARY, AnalysisState
from app.ui.layout import Layout

PANE_GAP = 4.0           # window units between compare panes
# moderngl-window's pyglet backend reports y = height - y_pyglet, and pyglet's
# y is height - 1 - (X11 row): the reported y is the pixel row + 1.
POINTER_ROW_OFFSET = 1.0


@dataclass(frozen=True)
class Pane:
    """One picture in the 3D view: `rect` (x, y, w, h) in window units, y
    down; `viewport` (left, bottom, w, h) in framebuffer pixels, as GL wants;
    the shading mode it shows (None: the scene's own); `side` 0 or 1 of a
    contrast pair (app.ui.analysis.contrast) or of the VARY panes, None
    otherwise; `term` the terms view's pane (app.model.lighting.TERMS)."""
    rect: tuple[float, float, float, float]
    viewport: tuple[int, int, int, int]
    shading: str | None = None
    side: int | None = None
    term: str | None = None
    refit: bool = False   # the camera stepped back to the pane's aspect (a narrow compare pane)

    @property
    def size(self) -> tuple[int, int]:
        return self.viewport[2], self.viewport[3]


def gl_viewport(layout: Layout, rect) -> tuple[int, int, int, int]:
    """A window-unit rectangle as a GL viewport (rounded as Layout.viewport)."""
    x, y, w, h = rect
    sx, sy = layout.scale
    left, top = round(x * sx), round(y * sy)
    right, bottom = round((x + w) * sx), round((y + h) * sy)
    return left, round(layout.height * sy) - bottom, max(1, right - left), max(1, bottom - top)


def split_rect(rect, count: int, gap: float = PANE_GAP) -> list[tuple[float, float, float, float]]:
    """`count` equal rectangles side by side, `gap` apart."""
    x, y, w, h = rect
    width = max(1.0, (w - gap * (count - 1)) / count)
    return [(x + i * (width + gap), y, width, h) for i in range(count)]


TERMS_STRIP = 0.24     # a picked terms pane leaves this much of the view's height to the four small ones


def square_row(rect, count: int, gap: float = PANE_GAP) -> list[tuple[float, float, float, float]]:
    """`count` equal squares side by side, as large as fit `rect`, centred in it:
    each shows the view's framing (the camera's field of view is vertical)."""
    x, y, w, h = rect
    side = max(1.0, min(h, (w - gap * (count - 1)) / count))
    left = x + (w - (side * count + gap * (count - 1))) / 2
    return [(left + i * (side + gap), y + (h - side) / 2, side, side) for i in range(count)]


def terms_rects(view_rect, picked: str | None) -> list[tuple[str, tuple[float, float, float, float]]]:
    """(term, rect) of the terms view: four squares in a row, or the picked
    one filling the view above a strip of the four small (click one to pick it)."""
    if picked is None:
        return list(zip(TERM_NAMES, square_row(view_rect, len(TERM_NAMES))))
    x, y, w, h = view_rect
    strip = max(1.0, h * TERMS_STRIP)
    big = (x, y, w, max(1.0, h - strip - PANE_GAP))
    small = square_row((x, y + h - strip, w, strip), len(TERM_NAMES))
    return [(picked, big), *zip(TERM_NAMES, small)]


def view_panes(layout: Layout, analysis: AnalysisState) -> list[Pane]:
    """The panes of the current view mode."""
    if analysis.view_mode == TERMS:
        return [Pane(r, gl_viewport(layout, r), term=t) for t, r in terms_rects(layout.view_rect, analysis.terms_pane)]
    if analysis.view_mode == COMPARE and analysis.compare_layout == SIDE_BY_SIDE and analysis.contrast == VARY:
        count = len(analysis.vary_values)
        return [Pane(r, gl_viewport(layout, r), side=i, refit=True)
                for i, r in enumerate(split_rect(layout.view_rect, count))]
    if analysis.view_mode == COMPARE and analysis.compare_layout == SIDE_BY_SIDE and analysis.contrast != SHADING:
        return [Pane(r, gl_viewport(layout, r), side=i, refit=True)
                for i, r in enumerate(split_rect(layout.view_rect, 2))]
    if analysis.view_mode == COMPARE and analysis.compare_layout == SIDE_BY_SIDE:
        rects = split_rect(layout.view_rect, len(COMPARE_MODES))
        return [Pane(r, gl_viewport(layout, r), m, refit=True) for r, m in zip(rects, COMPARE_MODES)]
    return [Pane(layout.view_rect, layout.viewport())]


def pane_pixel(layout: Layout, pane: Pane, x: float, y: float) -> tuple[int, int] | None:
    """The pane's pixel (column, row from its top) under the pointer at window
    position (x, y) as moderngl-window reports it, or None outside the pane."""
    sx, sy = layout.scale
    left, bottom, width, height = pane.viewport
    top = round(layout.height * sy) - bottom - height
    column = math.floor(x * sx) - left
    row = math.floor((y - POINTER_ROW_OFFSET) * sy) - top
    return (column, row) if 0 <= column < width and 0 <= row < height else None


def pixel_at(layout: Layout, analysis: AnalysisState, x: float, y: float):
    """(pane index, pane, pixel) under the pointer, or None (a gap, the panels)."""
    for index, pane in enumerate(view_panes(layout, analysis)):
        pixel = pane_pixel(layout, pane, x, y)
        if pixel is not None:
            return index, pane, pixel
    return None


def pixel_to_window(layout: Layout, pane: Pane, column: float, row: float) -> tuple[float, float]:
    """Inverse of pane_pixel for drawing: a pane pixel position (fractional,
    row from the top) in window units, where imgui draws labels."""
    sx, sy = layout.scale
    left, bottom, _, height = pane.viewport
    top = round(layout.height * sy) - bottom - height
    return (left + column) / sx, (top + row) / sy
