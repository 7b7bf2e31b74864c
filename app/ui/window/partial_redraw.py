"""Software GL's partial redraw: which box of the window a frame must write.
Under a kept window buffer (app.ui.window.present) a frame that leaves ImGui
out (app.ui.window.still_panels) writes only the boxes where the last
picture's drawing and this one's lie; outside them both hold the background.
Boxes are app.render.screen_box's, in view pixels; None means anywhere."""
from __future__ import annotations

from app.render.screen_box import EMPTY, union


class PartialRedraw:
    """What each box holds, kept from frame to frame by ExplorerWindow."""

    def __init__(self):
        self.view_only = False      # this frame draws the view alone: only its box goes on screen
        self.picture_box = None     # where the view's picture holds more than the background
        self.window_box = None      # where the window's copy of it does
        self.damage = None          # where this frame writes the window (EMPTY: nowhere)

    def window_holds_anything(self) -> None:
        """The window's view was written whole (the first frame) or ImGui drew over it."""
        self.window_box = None

    def picture_drawn(self, box) -> None:
        """The picture was drawn again, its drawing inside `box`."""
        self.picture_box = box

    def must_show(self, drawn: bool, kept: bool, imgui_over_view: bool) -> bool:
        """Whether the picture goes into the window this frame (then `damage`
        is where): into a kept buffer only when the picture changed, or when
        ImGui drew over it last frame."""
        self.damage = EMPTY
        if not (drawn or not kept or imgui_over_view):
            return False
        # In a frame without ImGui only the boxes of the last picture's
        # drawing and this one's can differ: the rest is background in both.
        # (Such a frame has a kept buffer, and follows a built frame that
        # drew nothing over the view: ExplorerWindow._panels_may_wait, StillPanels.built.)
        self.damage = union(self.window_box, self.picture_box) if self.view_only else None
        return True

    def shown(self) -> None:
        """The picture is in the window now."""
        self.window_box = self.picture_box

    def shown_box(self, viewport: tuple) -> tuple:
        """The window's box (GL pixels) a frame without ImGui wrote into."""
        x, y, w, h = viewport
        if self.damage is None:
            return viewport
        bx, by, bw, bh = self.damage
        return (x + bx, y + by, bw, bh)
