"""A slider's value text kept clear of its grab. ImGui centres the value on
the track and draws the grab under it, so at mid-range values the grab sits
on the text ("10.0" half hidden). After ImGui drew the slider, where the two
would meet, the centred text is painted over with the track's colour, the
grab drawn again, and the text put at the end of the track away from the
grab. The grab's place is ImGui's own (SliderBehaviorT, ScaleRatioFromValueT)."""
from __future__ import annotations

import math
import re

from imgui_bundle import imgui

GRAB_PADDING = 2.0      # ImGui's, between the frame and the grab
_PRECISION = re.compile(r"%[-+ #0]*\d*\.(\d+)")


def grab_ratio(value: float, lo: float, hi: float, fmt: str, log: bool) -> float:
    """Where the grab sits, 0 at lo to 1 at hi (ranges from lo >= 0, as the panels' are)."""
    if hi == lo:
        return 0.0
    v = min(max(value, min(lo, hi)), max(lo, hi))
    if not log:
        return (v - lo) / (hi - lo)
    match = _PRECISION.search(fmt)
    epsilon = 0.1 ** (int(match.group(1)) if match else 3)
    lo_fudged, hi_fudged = max(lo, epsilon), max(hi, epsilon)
    if v <= lo_fudged:
        return 0.0
    if v >= hi_fudged:
        return 1.0
    return math.log(v / lo_fudged) / math.log(hi_fudged / lo_fudged)


def grab_span(frame_x0: float, frame_x1: float, ratio: float, grab_size: float) -> tuple[float, float]:
    """The grab's left and right edges on a float slider's frame."""
    track = frame_x1 - frame_x0 - 2 * GRAB_PADDING
    size = min(grab_size, track)
    centre = frame_x0 + GRAB_PADDING + size / 2 + ratio * (track - size)
    return centre - size / 2, centre + size / 2


def text_x(frame_x0: float, frame_x1: float, grab: tuple[float, float], width: float, pad: float) -> float | None:
    """Where the value text starts: None (ImGui's centred place) when it is
    clear of the grab, else at the end of the track away from the grab."""
    centred = (frame_x0 + frame_x1 - width) / 2
    if centred + width <= grab[0] or centred >= grab[1]:
        return None
    if grab[0] - frame_x0 > frame_x1 - grab[1]:
        return frame_x0 + pad   # the grab on the right: the text at the left end
    return frame_x1 - pad - width


def keep_text_clear(value: float, lo: float, hi: float, fmt: str, log: bool, frame_width: float) -> None:
    """Call right after imgui.slider_float drew the item (not while it is typed into)."""
    try:
        text = fmt % value
    except (TypeError, ValueError):
        return
    style = imgui.get_style()
    x0, y0 = imgui.get_item_rect_min()
    _, y1 = imgui.get_item_rect_max()
    x1 = x0 + frame_width
    grab = grab_span(x0, x1, grab_ratio(value, lo, hi, fmt, log), style.grab_min_size)
    width = imgui.calc_text_size(text).x
    start = text_x(x0, x1, grab, width, style.frame_padding.x)
    if start is None:
        return
    active, hovered = imgui.is_item_active(), imgui.is_item_hovered()
    back = imgui.Col_.frame_bg_active if active else imgui.Col_.frame_bg_hovered if hovered else imgui.Col_.frame_bg
    grab_colour = imgui.Col_.slider_grab_active if active else imgui.Col_.slider_grab
    draw = imgui.get_window_draw_list()
    centred = (x0 + x1 - width) / 2
    border = style.frame_border_size
    draw.add_rect_filled((max(x0 + border, centred - 1), y0 + border), (min(x1 - border, centred + width + 1), y1 - border),
                         imgui.get_color_u32(back))
    draw.add_rect_filled((grab[0], y0 + GRAB_PADDING), (grab[1], y1 - GRAB_PADDING), imgui.get_color_u32(grab_colour),
                         style.grab_rounding)
    text_y = y0 + (y1 - y0 - imgui.get_text_line_height()) / 2
    draw.add_text((start, text_y), imgui.get_color_u32(imgui.Col_.text), text)
