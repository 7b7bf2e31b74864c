"""The Help window (F1) in the real window: first shown centred on the 3D
view, clear of the panel column and its draggable edge, and at 500x400 its
descriptions wrap inside it instead of running past its right edge."""
from __future__ import annotations

from ui_support import close_explorer, frames, open_explorer, window_test, xvfb_display  # noqa: F401


def overlaps(a, b) -> bool:
    (ax, ay, aw, ah), (bx, by, bw, bh) = a, b
    return ax < bx + bw and bx < ax + aw and ay < by + bh and by < ay + ah


@window_test
def test_help_opens_on_the_view_and_wraps_in_a_small_window(tmp):
    from imgui_bundle import imgui
    from test_ui_window_user import inside, window_rect

    config = open_explorer(show_help=True)
    try:
        frames(config, 3)
        help_rect, layout = window_rect("Help"), config.layout
        assert inside(help_rect, layout.view_rect), (help_rect, layout.view_rect)
        assert not overlaps(help_rect, layout.splitter_rect), "Help covers the column's edge"
        x, y, w, h = help_rect
        vx, vy, vw, vh = layout.view_rect
        assert abs((x + w / 2) - (vx + vw / 2)) < 0.05 * vw, (help_rect, layout.view_rect)  # about centred on the view
    finally:
        close_explorer(config)

    config = open_explorer(size=(500, 400), show_help=True)
    try:
        frames(config, 3)
        help_rect = window_rect("Help")
        assert inside(help_rect, config.layout.float_area)
        window = imgui.internal.find_window_by_name("Help")
        # What the window holds is no wider than the window: nothing is cut at its right edge.
        assert window.content_size.x <= window.size.x, (window.content_size.x, window.size.x)
    finally:
        close_explorer(config)
