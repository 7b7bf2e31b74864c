"""Where things sit in the window: the menu bar on top, the panel column
docked on the left (as wide as the user dragged its right edge, within limits
that keep the 3D view usable), the status line at the bottom, and the 3D view
in the rectangle left over (the Renderer's viewport), so panels never cover
the picture. The rectangle right of the column is ImGui's dock space
(`dock_rect`, app.ui.docking): the tool windows dock beside or below the
view there, and the view is its central node (`view`, once the frame's dock
space is laid out). Floating windows are kept inside `float_area`."""
from __future__ import annotations

from dataclasses import dataclass

SIDE_WIDTH = 380.0  # window units; wide enough for a labelled 3-vector drag
MIN_SIDE_WIDTH = 180.0  # labels and editors still side by side
MIN_VIEW_WIDTH = 240.0  # the 3D view keeps at least this much, and
VIEW_SHARE = 0.4        # at least this share of the window's width
SPLITTER_WIDTH = 6.0    # the column's right edge, dragged to resize it


@dataclass(frozen=True)
class Layout:
    """Window units (y down, as ImGui and the mouse events use) and the
    framebuffer scale that turns them into pixels."""
    width: float
    height: float
    menu_height: float
    status_height: float
    scale: tuple[float, float] = (1.0, 1.0)
    side_width: float = SIDE_WIDTH  # as the user wants it; `column_width` is what fits
    view: tuple[float, float, float, float] | None = None  # the dock space's central node; None: all of it

    @property
    def column_width(self) -> float:
        """The panel column's width, splitter included: the user's width
        unless the 3D view would get less than its minimum."""
        room = self.width - max(MIN_VIEW_WIDTH, VIEW_SHARE * self.width)
        floor = min(MIN_SIDE_WIDTH, self.width - 1.0)
        return max(floor, min(self.side_width, room))

    @property
    def side_rect(self) -> tuple[float, float, float, float]:
        """(x, y, w, h) of the panel column (left of the splitter)."""
        return (0.0, self.menu_height, max(1.0, self.column_width - SPLITTER_WIDTH),
                self.height - self.menu_height - self.status_height)

    @property
    def splitter_rect(self) -> tuple[float, float, float, float]:
        x, y, w, h = self.side_rect
        return x + w, y, SPLITTER_WIDTH, h

    @property
    def float_area(self) -> tuple[float, float, float, float]:
        """Where floating windows are kept: between the menu bar and the status line."""
        return 0.0, self.menu_height, self.width, max(1.0, self.height - self.menu_height - self.status_height)

    @property
    def status_rect(self) -> tuple[float, float, float, float]:
        return 0.0, self.height - self.status_height, self.width, self.status_height

    @property
    def dock_rect(self) -> tuple[float, float, float, float]:
        """(x, y, w, h) of the dock space: what the column and the bars leave; at least 1x1."""
        side = self.column_width
        height = max(1.0, self.height - self.menu_height - self.status_height)
        return side, self.menu_height, max(1.0, self.width - side), height

    @property
    def view_rect(self) -> tuple[float, float, float, float]:
        """(x, y, w, h) of the 3D view, window units, y down; at least 1x1:
        the dock space's central node (the whole dock space until it is known)."""
        if self.view is None:
            return self.dock_rect
        x, y, w, h = self.view
        return x, y, max(1.0, w), max(1.0, h)

    @property
    def buffer_size(self) -> tuple[int, int]:
        """The window's framebuffer in pixels. Not the window framebuffer's
        own `size`: moderngl reads that once, when the context is made."""
        sx, sy = self.scale
        return round(self.width * sx), round(self.height * sy)

    def viewport(self) -> tuple[int, int, int, int]:
        """The 3D view as a GL viewport: framebuffer pixels, origin bottom left."""
        x, y, w, h = self.view_rect
        sx, sy = self.scale
        left, top = round(x * sx), round(y * sy)
        right, bottom = round((x + w) * sx), round((y + h) * sy)
        framebuffer_height = round(self.height * sy)
        return left, framebuffer_height - bottom, max(1, right - left), max(1, bottom - top)

    def in_view(self, x: float, y: float) -> bool:
        vx, vy, vw, vh = self.view_rect
        return vx <= x < vx + vw and vy <= y < vy + vh
