"""The Shader lab window: the lighting function in imgui_color_text_edit's
editable GLSL editor, compiled as the user types (app.ui.lab.host), the
compiler's messages marked at their lines, and the heat map of the edited
picture against the exact one."""
from __future__ import annotations

import time

from imgui_bundle import imgui
from imgui_bundle.imgui_color_text_edit import TextEditor

from app.accuracy.heat_map import full_scale, legend_ticks
from app.render.lab import CompileMessage
from app.ui.plots import ImguiAnalysisWidgets
from app.ui.code.editor import CODE_FONT_SIZE, code_font, glsl_editor
from app.ui.lab.host import LabHost
from app.ui.lab.panels import lab_error, lab_messages, lab_toolbar
from app.ui.state.lab import edited
from app.ui.state.ui_state import UiState
from app.ui.widgets import float_window
from app.ui.layout import Layout

TITLE = "Shader lab"
MARGIN = 8.0
WIDTH = 620.0
ERROR_COLOUR = imgui.IM_COL32(255, 90, 90, 255)       # line number of a line with an error
ERROR_LINE = imgui.IM_COL32(255, 90, 90, 60)          # behind its text
WARNING_COLOUR = imgui.IM_COL32(240, 200, 90, 255)
WARNING_LINE = imgui.IM_COL32(240, 200, 90, 50)
EDITOR_SHARE = 0.5    # of the window's height below the toolbar


def window_rect(layout: Layout) -> tuple[float, float, float, float]:
    """First placed along the 3D view's right edge."""
    x, y, w, h = layout.view_rect
    width = min(WIDTH, max(200.0, w - 2 * MARGIN))
    return x + w - width - MARGIN, y + MARGIN, width, max(200.0, h - 2 * MARGIN)


class LabWindow:
    """Owns the editor; the editor's text is the lab state's `text`."""

    def __init__(self, host: LabHost):
        self.host = host
        self.editor = glsl_editor()
        self.editor.set_tab_size(4)
        self.editor.set_insert_spaces_on_tabs(True)
        # The editor's paired-glyph completion types over a closing bracket
        # only straight after its opener: "for(;;){}" came out "for(;;){})".
        # Without it what is typed is what the text holds.
        self.editor.set_complete_paired_glyphs(False)
        self.widgets = ImguiAnalysisWidgets()
        self.revision: int | None = None      # of the text last put in the editor from the state
        self.undo_index: int | None = None    # the editor's, when its text was last read
        self.marked: tuple[CompileMessage, ...] | None = None
        self.editor_rect: tuple[float, float, float, float] | None = None   # for scripted sessions

    def _sync_in(self, state: UiState) -> None:
        """Text from outside the editor (first opening, Load, Reset) goes in."""
        if self.revision == state.lab.revision:
            return
        self.editor.set_text(state.lab.current_text)
        self.revision, self.undo_index = state.lab.revision, self.editor.get_undo_index()

    def _read_back(self, state: UiState) -> UiState:
        """The user's edits come out (read only when the editor's undo index moved)."""
        index = self.editor.get_undo_index()
        if index == self.undo_index:
            return state
        self.undo_index = index
        lab = edited(state.lab, self.editor.get_text(), time.monotonic())
        return state if lab == state.lab else state.with_(lab=lab)

    def _mark(self, messages: tuple[CompileMessage, ...]) -> None:
        if messages == self.marked:
            return
        self.editor.clear_markers()
        for message in messages:
            if message.line is not None and 1 <= message.line <= self.editor.get_line_count():
                number, line = (ERROR_COLOUR, ERROR_LINE) if message.error else (WARNING_COLOUR, WARNING_LINE)
                self.editor.add_marker(message.line - 1, number, line, message.text, message.text)
        self.marked = messages

    def draw(self, state: UiState, layout: Layout) -> UiState:
        if not state.lab.show:
            return state
        return float_window(state, self.widgets, TITLE, window_rect(layout), self._contents,
                            lambda s: s.with_(lab=s.lab.with_(show=False)))

    def _contents(self, state: UiState) -> UiState:
        ui = self.widgets
        state = lab_toolbar(state, ui)
        self._sync_in(state)
        self._mark(state.lab.messages or self.host.variant_messages)
        height = imgui.get_content_region_avail().y
        top = imgui.get_cursor_screen_pos()
        imgui.push_font(code_font(), CODE_FONT_SIZE)
        self.editor.render("##lighting", (-1.0, height * EDITOR_SHARE))
        imgui.pop_font()
        bottom = imgui.get_item_rect_max()
        self.editor_rect = (top.x, top.y, bottom.x, bottom.y)
        state = self._read_back(state)
        jump = lab_messages(state, ui, self.host.variant_messages)
        if jump is not None:   # a message clicked: show its line
            self.editor.scroll_to_line(jump - 1)
            self.editor.set_cursor(TextEditor.DocPos(jump - 1, 0))
        lab_error(state, ui)
        self._heat_map(state)
        return state

    def _heat_map(self, state: UiState) -> None:
        texture = self.host.heat_texture()
        if texture is None or state.lab.error is None:
            return
        width = min(imgui.get_content_region_avail().x, float(texture.width))
        height = width * texture.height / texture.width
        # GL's row 0 is the bottom: flip v so the picture stands upright.
        imgui.image(imgui.ImTextureRef(texture.glo), (width, height), (0.0, 1.0), (1.0, 0.0))
        scale = full_scale(state.analysis.error_scale, state.lab.error)
        ticks = "  ".join(str(t) for t in legend_ticks(scale))
        imgui.text_disabled(f"heat map, dark 0 to bright {scale} levels (ticks {ticks}; View: error scale)")
