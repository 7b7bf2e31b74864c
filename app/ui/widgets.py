"""The widgets panels are drawn with, behind one small interface.

Panels call a `Widgets` object, never imgui directly, so a test can hand them
a scripted one that plays a user's edit; `ImguiWidgets` is the real thing.
Every editor returns the value to keep: the input value itself unless the
user changed it this frame. That matters: imgui's widgets work in float32 and
writing their result back every frame would nudge 76.8 to 76.80000305 and
mark the scene as changed while nobody touched it.
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from imgui_bundle import imgui

ERROR_COLOUR = (1.0, 0.45, 0.4, 1.0)
DIM_COLOUR = (0.65, 0.65, 0.65, 1.0)
KEY_COLUMN = 170.0  # where Help's descriptions start


class Widgets(Protocol):
    """What panels may draw. Labels follow imgui ("Text##id" hides "##id")."""
    def header(self, label: str, default_open: bool = True) -> bool: ...
    def text(self, text: str, error: bool = False, dim: bool = False) -> None: ...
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
    def input_text(self, label: str, text: str) -> str: ...
    def input_int2(self, label: str, value: tuple[int, int]) -> tuple[int, int]: ...
    def committed(self) -> bool: ...
    def active(self) -> bool: ...
    def begin_modal(self, title: str) -> bool: ...
    def close_modal(self) -> None: ...
    def begin_window(self, title: str) -> tuple[bool, bool]: ...
    def end_window(self) -> None: ...
    def begin_menu(self, label: str) -> bool: ...
    def begin_list(self, label: str, rows: int) -> bool: ...
    def end_list(self) -> None: ...
    def end_menu(self) -> None: ...
    def menu_item(self, label: str, shortcut: str = "", enabled: bool = True) -> bool: ...
    def end_modal(self) -> None: ...
    def progress(self, fraction: float, text: str) -> None: ...


class ImguiWidgets:
    """Widgets drawn by Dear ImGui in the current window.

    Set `rects` to a dict and every labelled widget records its screen
    rectangle (x0, y0, x1, y1) there: scripted sessions use it to point
    xdotool at a slider without hard-coding the layout.
    """

    def __init__(self):
        self.rects: dict[str, tuple[float, float, float, float]] | None = None

    def _note(self, label: str) -> None:
        if self.rects is not None:
            lo, hi = imgui.get_item_rect_min(), imgui.get_item_rect_max()
            self.rects[label] = (lo.x, lo.y, hi.x, hi.y)

    def header(self, label, default_open=True):
        flags = imgui.TreeNodeFlags_.default_open if default_open else 0
        return imgui.collapsing_header(label, flags)

    def text(self, text, error=False, dim=False):
        if error or dim:
            imgui.text_colored(ERROR_COLOUR if error else DIM_COLOUR, text)
        else:
            imgui.text_wrapped(text)

    def separator(self):
        imgui.separator()

    def key_row(self, key, text):
        """A key (or gesture) and what it does, the descriptions aligned."""
        imgui.text(key)
        imgui.same_line(KEY_COLUMN)
        imgui.text(text)

    def same_line(self):
        imgui.same_line()

    def tooltip(self, text):
        if imgui.is_item_hovered():
            imgui.set_tooltip(text)

    def radio(self, label, options, current):
        chosen = current
        imgui.push_id(label)
        for i, option in enumerate(options):
            if i:
                imgui.same_line()
            if imgui.radio_button(option, option == current):
                chosen = option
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
        changed, new = imgui.slider_float(label, float(value), lo, hi, fmt, flags)
        self._note(label)
        return new if changed else value

    def slider_int(self, label, value, lo, hi):
        changed, new = imgui.slider_int(label, int(value), lo, hi)
        self._note(label)
        return new if changed else value

    def drag(self, label, value, speed, lo=0.0, hi=0.0, fmt="%.3f"):
        changed, new = imgui.drag_float(label, float(value), speed, lo, hi, fmt)
        self._note(label)
        return new if changed else value

    def drag3(self, label, value, speed, fmt="%.3f"):
        changed, new = imgui.drag_float3(label, [float(c) for c in value], speed, 0.0, 0.0, fmt)
        self._note(label)
        return tuple(new) if changed else tuple(value)

    def colour(self, label, rgb, hdr=False):
        flags = imgui.ColorEditFlags_.float | (imgui.ColorEditFlags_.hdr if hdr else 0)
        changed, new = imgui.color_edit3(label, [float(c) for c in rgb], flags)
        self._note(label)
        return tuple(new) if changed else tuple(rgb)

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
        return clicked

    def input_text(self, label, text):
        changed, new = imgui.input_text(label, text)
        self._note(label)
        return new if changed else text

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

    def end_modal(self):
        imgui.end_popup()

    def begin_window(self, title):
        """A closable floating window, first shown centred; (visible, still open)."""
        centre = imgui.get_main_viewport().get_center()
        imgui.set_next_window_pos(centre, imgui.Cond_.appearing, (0.5, 0.5))
        visible, still_open = imgui.begin(title, True, imgui.WindowFlags_.always_auto_resize)
        return visible, bool(still_open)

    def end_window(self):
        imgui.end()

    def begin_menu(self, label):
        opened = imgui.begin_menu(label)
        self._note(label)
        return opened

    def end_menu(self):
        imgui.end_menu()

    def menu_item(self, label, shortcut="", enabled=True):
        clicked, _ = imgui.menu_item(label, shortcut, False, enabled)
        self._note(label)
        return clicked

    def progress(self, fraction, text):
        imgui.progress_bar(fraction, (-1.0, 0.0), text)

    def begin_list(self, label, rows):
        """A scrolling list box `rows` lines tall and as wide as the window."""
        return imgui.begin_list_box(label, (-1.0, rows * imgui.get_text_line_height_with_spacing()))

    def end_list(self):
        imgui.end_list_box()
