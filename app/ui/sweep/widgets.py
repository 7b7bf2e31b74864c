"""The Sweep window's own widgets: a grid (an imgui table) and thumbnails
(image buttons of textures the SweepController uploaded)."""
from __future__ import annotations

from typing import Protocol

from imgui_bundle import imgui

from app.ui.plots import AnalysisWidgets, ImguiAnalysisWidgets

PENDING_COLOUR = (0.22, 0.22, 0.24, 1.0)


class SweepWidgets(AnalysisWidgets, Protocol):
    def begin_grid(self, label: str, columns: int) -> bool: ...
    def next_cell(self) -> None: ...
    def end_grid(self) -> None: ...
    def thumbnail(self, label: str, texture: int | None, size: tuple[int, int]) -> bool: ...
    def caption(self, text: str) -> None: ...
    def progress(self, fraction: float, text: str) -> None: ...
    def begin_scroll(self, label: str) -> None: ...   # the sheet's region: sideways here, up and down with the window
    def end_scroll(self) -> None: ...


class ImguiSweepWidgets(ImguiAnalysisWidgets):
    """The real ones."""

    def begin_grid(self, label, columns):
        flags = imgui.TableFlags_.sizing_fixed_fit | imgui.TableFlags_.no_host_extend_x
        return imgui.begin_table(label, columns, flags)

    def begin_scroll(self, label):
        """As tall as the sheet (the window scrolls it up and down, its wheel
        as before), and scrolling sideways itself where the sheet is wider."""
        flags = imgui.ChildFlags_.auto_resize_y | imgui.ChildFlags_.always_auto_resize
        imgui.begin_child(label, (0.0, 0.0), flags, imgui.WindowFlags_.horizontal_scrollbar)

    def end_scroll(self):
        imgui.end_child()

    def next_cell(self):
        imgui.table_next_column()

    def end_grid(self):
        imgui.end_table()

    def thumbnail(self, label, texture, size):
        """The cell's picture as a button; a grey box of the same size until it is rendered."""
        if texture is None:
            imgui.push_style_color(imgui.Col_.button, PENDING_COLOUR)
            imgui.begin_disabled()
            imgui.button(f"...{label}", size)
            imgui.end_disabled()
            imgui.pop_style_color()
            self._note(label)
            return False
        clicked = imgui.image_button(label, imgui.ImTextureRef(texture), size)
        self._note(label)
        return clicked

    def caption(self, text):
        """One line, never wrapped (a grid column is as wide as its widest caption)."""
        imgui.text(text)

    def progress(self, fraction, text):
        imgui.progress_bar(fraction, (-1.0, 0.0), text)
