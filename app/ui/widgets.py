"""The widgets panels are drawn with, behind one small interface.

Panels call a `Widgets` object, never imgui directly, so a test can hand them
a scripted one that plays a user's edit; `ImguiWidgets` is the real thing.
Every editor returns the value to keep: the input value itself unless the
user changed it this frame. That matters: imgui's widgets work in float32 and
writing their result back every frame would nudge 76.8 to 76.80000305 and
mark the scene as changed while nobody touched it.
"""
from __future__ import annotations

import ctypes
import math
import re
from collections.abc import Callable, Sequence
from typing import Protocol, TypeVar

from imgui_bundle import imgui

from app.ui import docking

ERROR_COLOUR = (1.0, 0.45, 0.4, 1.0)
DIM_COLOUR = (0.65, 0.65, 0.65, 1.0)
KEY_COLUMN = 170.0  # where Help's descriptions start
TOOLTIP_WIDTH = 480.0
POINTED_COLOUR = (1.0, 0.8, 0.25, 1.0)   # the frame round the control a tour step points at


class Widgets(Protocol):
    """What panels may draw. Labels follow imgui ("Text##id" hides "##id")."""
    def header(self, label: str, default_open: bool = True) -> bool: ...
    def text(self, text: str, error: bool = False, dim: bool = False) -> None: ...
    def line(self, text: str, error: bool = False, dim: bool = False) -> None: ...  # one line, never wrapped
    def text_width(self, text: str) -> float: ...
    def avail_width(self) -> float: ...
    def item_clicked(self) -> bool: ...
    def separator(self) -> None: ...
    def key_row(self, key: str, text: str) -> None: ...
    def same_line(self) -> None: ...
    def tooltip(self, text: str) -> None: ...
    def radio(self, label: str, options: Sequence[str], current: str) -> str: ...
    def combo(self, label: str, options: Sequence[str], current: str) -> str: ...
    def slider(self, label: str, value: float, lo: float, hi: float, fmt: str = "%.3f",
               log: bool = False) -> float: ...
    def slider_int(self, label: str, value: int, lo: int, hi: int) -> int: ...
    def drag(self, label: str, value: float, speed: float, lo: float = 0.0, hi: float = 0.0,
             fmt: str = "%.3f") -> float: ...
    def drag3(self, label: str, value, speed: float, fmt: str = "%.3f") -> tuple: ...
    def colour(self, label: str, rgb, hdr: bool = False) -> tuple: ...
    def checkbox(self, label: str, value: bool, enabled: bool = True) -> bool: ...
    def button(self, label: str) -> bool: ...
    def selectable(self, label: str, selected: bool) -> bool: ...
    def double_clicked(self) -> bool: ...            # the selectable just drawn took a double click's 2nd click
    def input_text(self, label: str, text: str) -> str: ...
    def focus_on_appearing(self) -> None: ...      # keyboard to the next field when its window opens
    def submitted(self) -> bool: ...                 # Enter in the last input_text
    def input_int2(self, label: str, value: tuple[int, int]) -> tuple[int, int]: ...
    def committed(self) -> bool: ...
    def active(self) -> bool: ...
    def begin_modal(self, title: str) -> bool: ...
    def close_modal(self) -> None: ...
    def escape_pressed(self) -> bool: ...
    def begin_window(self, title: str) -> tuple[bool, bool]: ...
    def begin_float(self, title: str, rect) -> tuple[bool, bool]: ...
    def end_window(self) -> None: ...
    def begin_menu(self, label: str) -> bool: ...
    def begin_list(self, label: str, rows: int) -> bool: ...
    def end_list(self) -> None: ...
    def end_menu(self) -> None: ...
    def menu_item(self, label: str, shortcut: str = "", enabled: bool = True, selected: bool = False) -> bool: ...
    def end_modal(self) -> None: ...
    def progress(self, fraction: float, text: str) -> None: ...
    def point_at(self, labels) -> None: ...   # frame these widgets (wherever drawn) from the next frame on


S = TypeVar("S")


def float_window(state: S, ui: Widgets, title: str, rect, contents: Callable[[S], S],
                 close: Callable[[S], S]) -> S:
    """A floating window (first placed at `rect`): `contents(state)` drawn
    while it is visible; `close(state)` once its close button is pressed."""
    visible, still_open = ui.begin_float(title, rect)
    if visible:
        state = contents(state)
    ui.end_window()
    return state if still_open else close(state)


COLOUR_FORMAT = "%.3f"  # a colour channel's decimals: what its field shows where it has room, and what is kept
_DECIMALS = re.compile(r"%[-+ #0]*\d*(?:\.(\d+))?[fF]")


def number_text(value: float, digits: int = 4) -> str:
    """A number as a panel shows it: `digits` decimals, inf as inf, and a value
    that shows as zero without its minus sign (-0.0000 only adds width)."""
    if not math.isfinite(value):
        return "nan" if math.isnan(value) else "inf" if value > 0 else "-inf"
    text = f"{value:.{digits}f}"
    return text[1:] if text.startswith("-") and float(text) == 0.0 else text


def shown_value(value: float, fmt: str) -> float:
    """A widget's float32 result as the number it shows, in float64: 48.6, not
    48.599998474121094 (imgui rounds to the format likewise, unless told not to)."""
    match = _DECIMALS.search(fmt)
    if match is None:  # %g, %e: no fixed decimals to round to
        return float(value)
    return round(float(value), int(match.group(1)) if match.group(1) is not None else 6)


def fitting_format(values, width: float, measure: Callable[[str], float]) -> str:
    """The "%.Nf" with the most decimals (COLOUR_FORMAT's at most, one at least) in which
    every one of `values` fits `width` (`measure` gives a string's width); "%.0f" where
    not even one decimal fits. A field narrower than its number cuts it ("0.10(")."""
    most = int(_DECIMALS.search(COLOUR_FORMAT).group(1))
    for decimals in range(most, 0, -1):
        fmt = f"%.{decimals}f"
        # The longest text is the widest in practice (digits share one width): one measure a try.
        if measure(max((fmt % v for v in values), key=len)) <= width:
            return fmt
    return "%.0f"


def wrap_at_spaces(text: str, width: float, measure: Callable[[str], float]) -> str:
    """`text` with its lines broken at spaces only, each as long as fits `width`
    (`measure` gives a string's width). ImGui's own wrapping also breaks after '.',
    ',' and the like, which cut "(OpenGL 1.x)" into "1." and "x)". A word wider than
    `width` is left whole on its line; the line breaks `text` has are kept."""
    lines = []
    for paragraph in text.split("\n"):
        line = None
        for word in paragraph.split(" "):
            longer = word if line is None else f"{line} {word}"
            if line is not None and measure(longer) > width:
                lines.append(line)
                longer = word
            line = longer
        lines.append(line or "")
    return "\n".join(lines)


def _channel_text_width(fields_width: float, spacing: float) -> float:
    """The room for the number in each of three fields sharing `fields_width`."""
    field = (fields_width - 2 * spacing) / 3
    return field - 2 * imgui.get_style().frame_padding.x


def _window_rect() -> tuple[float, float, float, float]:
    pos, size = imgui.get_window_pos(), imgui.get_window_size()
    return pos.x, pos.y, size.x, size.y


def _near(a, b, tolerance: float = 0.5) -> bool:
    return all(abs(p - q) <= tolerance for p, q in zip(a, b))


# -- a slider's value text kept clear of its grab ------------------------------
# ImGui centres the value on the track and draws the grab under it, so at
# mid-range values the grab sits on the text ("10.0" half hidden). After ImGui
# drew the slider, where the two would meet, the centred text is painted over
# with the track's colour, the grab drawn again, and the text put at the end of
# the track away from the grab. The grab's place is ImGui's own
# (SliderBehaviorT, ScaleRatioFromValueT).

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


class ImguiWidgets:
    """Widgets drawn by Dear ImGui in the current window.

    Set `rects` to a dict and every labelled widget records its screen
    rectangle (x0, y0, x1, y1) there: scripted sessions use it to point
    xdotool at a slider without hard-coding the layout.
    """

    def __init__(self):
        self.rects: dict[str, tuple[float, float, float, float]] | None = None
        # Floating windows stay inside this (x, y, w, h); the window sets it each frame.
        self.area: tuple[float, float, float, float] | None = None
        # The 3D view's (x, y, w, h): a window first shown centred is centred on it,
        # clear of the panel column and its edge.
        self.view_rect: tuple[float, float, float, float] | None = None
        self._submitted = False
        self._double_clicked = False
        self.hide_tooltips = False  # the window sets it while a whole-window shot is pending
        self._docked: dict[str, tuple[float, float, float, float] | None] = {}  # title -> where placed
        self._menus: set[str] = set()  # labels of the menu bar's menus
        self._channel_formats: dict[tuple[float, int], str] = {}  # (fields' width, text length) -> format
        self._pointed: frozenset[str] = frozenset()   # labels framed (point_at)
        self._scroll_to: str | None = None

    def _note(self, label: str) -> None:
        if self.rects is None and label not in self._pointed:
            return
        lo, hi = imgui.get_item_rect_min(), imgui.get_item_rect_max()
        if self.rects is not None:
            self.rects[label] = (lo.x, lo.y, hi.x, hi.y)
        if label in self._pointed:   # a tour step's control: framed, and scrolled to once
            imgui.get_foreground_draw_list().add_rect((lo.x - 3.0, lo.y - 3.0), (hi.x + 3.0, hi.y + 3.0),
                                                      imgui.color_convert_float4_to_u32(imgui.ImVec4(*POINTED_COLOUR)),
                                                      3.0, 2.0)
            if label == self._scroll_to:
                imgui.set_scroll_here_y(0.5)
                self._scroll_to = None

    def point_at(self, labels) -> None:
        """Frame the widgets drawn under these labels (a tour step's control)
        and scroll the first into view once; () frames none."""
        labels = frozenset(labels)
        if labels != self._pointed:
            self._pointed, self._scroll_to = labels, (min(labels) if labels else None)

    def header(self, label, default_open=True):
        flags = imgui.TreeNodeFlags_.default_open if default_open else 0
        opened = imgui.collapsing_header(label, flags)
        # A panel header may share its label with a menu ("View"): the menu keeps the label.
        self._note(f"header:{label}" if label in self._menus else label)
        return opened

    def text(self, text, error=False, dim=False):
        """Wrapped at the window's edge (an error's reason is at its end)."""
        colour = ERROR_COLOUR if error else DIM_COLOUR if dim else None
        if colour:
            imgui.push_style_color(imgui.Col_.text, colour)
        imgui.text_wrapped(text)
        if colour:
            imgui.pop_style_color()

    def line(self, text, error=False, dim=False):
        colour = ERROR_COLOUR if error else DIM_COLOUR if dim else None
        imgui.text_colored(colour, text) if colour else imgui.text(text)

    def text_width(self, text):
        return imgui.calc_text_size(text).x

    def avail_width(self):
        return imgui.get_content_region_avail().x

    def item_clicked(self):
        return imgui.is_item_clicked()

    def separator(self):
        imgui.separator()

    def key_row(self, key, text):
        """A key (or gesture) and what it does, the descriptions aligned; a
        description wider than the window can grow (the area) wraps."""
        imgui.text(key)
        imgui.same_line(KEY_COLUMN)
        imgui.push_text_wrap_pos(self._wrap_x())
        imgui.text_unformatted(text)
        imgui.pop_text_wrap_pos()

    def _wrap_x(self) -> float:
        """Where text wraps in the current window (window-local x): at the
        widest the area lets it be, so a window at its natural size never wraps."""
        if self.area is None:
            return 0.0  # the window's own right edge
        style = imgui.get_style()
        return max(KEY_COLUMN + 80.0, self.area[2] - 2.0 * style.window_padding.x - style.scrollbar_size)

    def same_line(self):
        imgui.same_line()

    def tooltip(self, text):
        if imgui.is_item_hovered() and not self.hide_tooltips:
            imgui.begin_tooltip()
            # A long message wraps instead of leaving the screen: at spaces, here; ImGui's
            # wrap (at the same width) is left only for a word wider than the tooltip.
            imgui.push_text_wrap_pos(TOOLTIP_WIDTH)
            width = TOOLTIP_WIDTH - imgui.get_cursor_pos_x()
            imgui.text_unformatted(wrap_at_spaces(text, width, lambda s: imgui.calc_text_size(s).x))
            imgui.pop_text_wrap_pos()
            imgui.end_tooltip()

    def radio(self, label, options, current):
        chosen = current
        imgui.push_id(label)
        for i, option in enumerate(options):
            if i:
                imgui.same_line()
            if imgui.radio_button(option, option == current):
                chosen = option
            self._note(f"{label}:{option}")
        imgui.pop_id()
        return chosen

    def combo(self, label, options, current):
        options = list(options)
        index = options.index(current) if current in options else -1
        changed, index = imgui.combo(label, index, options)
        self._note(label)
        return options[index] if changed and 0 <= index < len(options) else current

    def slider(self, label, value, lo, hi, fmt="%.3f", log=False):
        flags = imgui.SliderFlags_.logarithmic if log else 0
        typed = imgui.internal.temp_input_is_active(imgui.get_id(label))  # ctrl+click: a text field
        frame_width = imgui.calc_item_width()
        changed, new = imgui.slider_float(label, float(value), lo, hi, fmt, flags)
        if not typed:
            keep_text_clear(new, lo, hi, fmt, log, frame_width)
        self._note(label)
        return shown_value(new, fmt) if changed else value

    def slider_int(self, label, value, lo, hi):
        changed, new = imgui.slider_int(label, int(value), lo, hi)
        self._note(label)
        return new if changed else value

    def drag(self, label, value, speed, lo=0.0, hi=0.0, fmt="%.3f"):
        changed, new = imgui.drag_float(label, float(value), speed, lo, hi, fmt)
        self._note(label)
        return shown_value(new, fmt) if changed else value

    def drag3(self, label, value, speed, fmt="%.3f"):
        changed, new = imgui.drag_float3(label, [float(c) for c in value], speed, 0.0, 0.0, fmt)
        self._note(label)
        return tuple(shown_value(c, fmt) for c in new) if changed else tuple(value)

    def colour(self, label, rgb, hdr=False):
        """color_edit3 (three channel fields, the swatch that opens the picker, the label).
        Where the fields are too narrow for three decimals, which color_edit3 always shows
        and then cuts ("0.10(" at 500x400), the fields are drawn as ImGui lays them out but
        with the decimals that fit (without ImGui's right-click options menu). Whatever is
        shown, an edit keeps COLOUR_FORMAT's decimals (and hovering a narrowed field shows them)."""
        values = [float(c) for c in rgb]
        spacing = imgui.get_style().item_inner_spacing.x
        fields_width = max(imgui.calc_item_width() - imgui.get_frame_height() - spacing, 1.0)
        fmt = self._channel_format(values, fields_width, spacing)
        hdr_flag = imgui.ColorEditFlags_.hdr if hdr else 0
        if fmt == COLOUR_FORMAT:  # room for all three decimals: ImGui's own editor, its options menu too
            changed, new = imgui.color_edit3(label, values, imgui.ColorEditFlags_.float | hdr_flag)
            self._note(label)
            return tuple(shown_value(c, COLOUR_FORMAT) for c in new) if changed else tuple(rgb)
        imgui.begin_group()
        imgui.push_id(label)
        imgui.set_next_item_width(fields_width)
        # ColorEdit's own drags: 1/255 a pixel, [0, 1] unless HDR, R/G/B marks; not rounded to fmt
        dragged, new = imgui.drag_float3("##channels", values, 1.0 / 255.0, 0.0, 0.0 if hdr else 1.0, fmt,
                                         imgui.SliderFlags_.color_markers | imgui.SliderFlags_.no_round_to_format)
        # Hovered: the values as a wide field shows them (ImGui formats the float32).
        self.tooltip(", ".join(COLOUR_FORMAT % ctypes.c_float(c).value for c in values))
        imgui.same_line(0.0, spacing)
        flags = imgui.ColorEditFlags_.float | imgui.ColorEditFlags_.no_inputs | hdr_flag
        picked, new = imgui.color_edit3(label, new, flags)
        imgui.pop_id()
        imgui.end_group()
        self._note(label)
        return tuple(shown_value(c, COLOUR_FORMAT) for c in new) if dragged or picked else tuple(rgb)

    def _channel_format(self, values, fields_width: float, spacing: float) -> str:
        """The format three channel fields sharing `fields_width` show `values` in.
        Worked out once per width and text length (the panels draw nine colours
        a frame, and measuring text each time cost about a tenth of a millisecond)."""
        key = (fields_width, max(len(COLOUR_FORMAT % v) for v in values))
        fmt = self._channel_formats.get(key)
        if fmt is None:
            if len(self._channel_formats) > 64:  # widths passed through while the side panel was dragged
                self._channel_formats.clear()
            fmt = self._channel_formats[key] = fitting_format(
                values, _channel_text_width(fields_width, spacing), lambda s: imgui.calc_text_size(s).x)
        return fmt

    def checkbox(self, label, value, enabled=True):
        """A disabled box is drawn greyed and cannot change (it still shows its value)."""
        if not enabled:
            imgui.begin_disabled()
        changed, new = imgui.checkbox(label, value)
        self._note(label)
        if not enabled:
            imgui.end_disabled()
        return new if changed and enabled else value

    def button(self, label):
        clicked = imgui.button(label)
        self._note(label)
        return clicked

    def selectable(self, label, selected):
        clicked, _ = imgui.selectable(label, selected)
        self._note(label)
        left = int(imgui.MouseButton_.left)
        # A selectable answers on release; the count of the clicks in a row outlives the release.
        # Clicks pair up: the 2nd, 4th... of a quick run each end a double click.
        in_a_row = imgui.get_io().mouse_clicked_last_count[left]
        self._double_clicked = clicked and imgui.is_mouse_released(left) and in_a_row >= 2 and in_a_row % 2 == 0
        return clicked

    def double_clicked(self):
        return self._double_clicked

    def input_text(self, label, text):
        # The flag makes imgui answer True for Enter; the text follows every key anyway.
        self._submitted, new = imgui.input_text(label, text, imgui.InputTextFlags_.enter_returns_true)
        self._note(label)
        return new if new != text else text

    def submitted(self):
        return self._submitted

    def focus_on_appearing(self):
        # Only on the window's first frame: later frames leave the focus where the user put it.
        if imgui.is_window_appearing():
            imgui.set_keyboard_focus_here()

    def input_int2(self, label, value):
        changed, new = imgui.input_int2(label, list(value))
        self._note(label)
        return tuple(new) if changed else tuple(value)

    def committed(self):
        return imgui.is_item_deactivated_after_edit()

    def active(self):
        return imgui.is_item_active()

    def begin_modal(self, title):
        # Asking every frame is harmless: imgui keeps an open popup as it is.
        imgui.open_popup(title)
        opened, _ = imgui.begin_popup_modal(title, None, imgui.WindowFlags_.always_auto_resize)
        return opened

    def close_modal(self):
        imgui.close_current_popup()

    def escape_pressed(self):
        """Escape this frame, not taken by a field being edited (there it cancels the edit)."""
        return imgui.is_key_pressed(imgui.Key.escape, False) and not imgui.is_any_item_active()

    def end_modal(self):
        imgui.end_popup()

    def begin_window(self, title):
        """A closable floating window, first shown centred; (visible, still open)."""
        if self.view_rect is None:
            centre = imgui.get_main_viewport().get_center()
        else:
            x, y, w, h = self.view_rect
            centre = (x + w / 2, y + h / 2)
        imgui.set_next_window_pos(centre, imgui.Cond_.appearing, (0.5, 0.5))
        self._limit_size()
        flags = imgui.WindowFlags_.always_auto_resize | imgui.WindowFlags_.no_docking  # a dialog: it floats
        visible, still_open = imgui.begin(title, True, flags)
        self._keep_inside()
        return visible, bool(still_open)

    def begin_float(self, title, rect):
        """A movable, resizable, closable window docked at `rect` (x, y, w, h):
        it follows `rect` as the layout changes until the user moves or
        resizes it, then floats, kept inside `area`; (visible, still open).
        A feature's dockable window (Feature.dock) docks at its place
        instead (app.ui.docking); floated, it is first shown at `rect`."""
        rect = self._fitted(rect)
        if docking.dockable(title):
            return self._begin_dockable(title, rect)
        placed = self._docked.get(title, ())
        if placed == ():
            imgui.set_next_window_pos(rect[:2], imgui.Cond_.always)
            imgui.set_next_window_size(rect[2:], imgui.Cond_.always)
            placed = rect
        if placed is None:  # a docked one is sized by `rect`: a constraint would look like the user's resize
            self._limit_size()
        # No dock place: it floats (the dock space's nodes would fight `rect`).
        visible, still_open = imgui.begin(title, True, imgui.WindowFlags_.no_docking)
        if placed is not None and not _near(_window_rect(), placed) and imgui.is_mouse_down(0):
            placed = None  # the user moved or resized it: it floats from now on
        if placed is not None and rect != placed:
            imgui.set_window_pos(rect[:2])
            imgui.set_window_size(rect[2:])
            placed = rect
        shown = self._keep_inside()
        self._docked[title] = None if placed is None else shown
        return visible, bool(still_open)

    def _begin_dockable(self, title, rect) -> tuple[bool, bool]:
        if not docking.dock_first_use(title):  # floated, it is first shown at `rect`
            imgui.set_next_window_pos(rect[:2], imgui.Cond_.first_use_ever)
            imgui.set_next_window_size(rect[2:], imgui.Cond_.first_use_ever)
        if docking.floating(title):  # a docked one takes its node's size
            self._limit_size()
        visible, still_open = imgui.begin(title, True)
        if not docking.is_docked():  # floated by the user: kept inside the area as any floating window
            self._keep_inside()
        return visible, bool(still_open)

    def _fitted(self, rect) -> tuple[float, float, float, float]:
        """`rect` made no larger than the area and moved inside it."""
        x, y, w, h = (float(v) for v in rect)
        if self.area is None:
            return x, y, w, h
        ax, ay, aw, ah = self.area
        w, h = min(w, aw), min(h, ah)
        return min(max(x, ax), ax + aw - w), min(max(y, ay), ay + ah - h), w, h

    def _limit_size(self) -> None:
        """No floating window larger than the area (it scrolls instead)."""
        if self.area is not None:
            imgui.set_next_window_size_constraints((0.0, 0.0), self.area[2:])

    def _keep_inside(self) -> tuple[float, float, float, float]:
        """Move the current window back inside `area` where it sticks out; its rect."""
        x, y, w, h = _window_rect()
        inside = self._fitted((x, y, w, h))
        if inside[:2] != (x, y):
            imgui.set_window_pos(inside[:2])
        return (*inside[:2], w, h)

    def end_window(self):
        imgui.end()

    def begin_menu(self, label):
        opened = imgui.begin_menu(label)
        self._note(label)
        self._menus.add(label)
        return opened

    def end_menu(self):
        imgui.end_menu()

    def menu_item(self, label, shortcut="", enabled=True, selected=False):
        """`selected` draws a check mark (the current mode)."""
        clicked, _ = imgui.menu_item(label, shortcut, selected, enabled)
        self._note(label)
        return clicked

    def progress(self, fraction, text):
        imgui.progress_bar(fraction, (-1.0, 0.0), text)

    def begin_list(self, label, rows):
        """A scrolling list box `rows` lines tall and as wide as the window."""
        return imgui.begin_list_box(label, (-1.0, rows * imgui.get_text_line_height_with_spacing()))

    def end_list(self):
        imgui.end_list_box()
