"""The Code view window: the GLSL of the program drawing the current frame
in imgui_color_text_edit's read-only GLSL editor (each #define marked with
its reason), the uniform table below it, and beside them the defines'
reasons and formula (6) at the probed pixel."""
from __future__ import annotations

from imgui_bundle import imgui

from app.render.renderer import Renderer
from app.render.variant import Variant
from app.ui.plots import ImguiAnalysisWidgets
from app.ui.code.editor import CODE_FONT_SIZE, code_font, glsl_editor
from app.ui.code.formula_view import FormulaView
from app.ui.code.listing import Listing, program_listing
from app.ui.code.panels import formula_panel, uniform_table
from app.ui.code.uniform_rows import uniform_rows
from app.ui.state.ui_state import UiState
from app.ui.widgets import float_window
from app.ui.layout import Layout

TITLE = "Code view"
MARGIN = 8.0
DEFINE_NUMBER_COLOUR = imgui.IM_COL32(120, 200, 255, 255)   # the line number of a #define
DEFINE_LINE_COLOUR = imgui.IM_COL32(120, 200, 255, 40)      # behind its text
SOURCE_SHARE = 0.55        # of the left column's height: the source; the rest is the uniform table
LEFT_SHARE = 0.56          # of the window's width: source and uniforms; the rest: reasons and formula


def window_rect(layout: Layout) -> tuple[float, float, float, float]:
    """First placed over the 3D view, most of its size."""
    x, y, w, h = layout.view_rect
    return x + MARGIN, y + MARGIN, max(200.0, w - 2 * MARGIN), max(200.0, h * 0.9 - 2 * MARGIN)


class ImguiCodeWidgets(ImguiAnalysisWidgets):
    """The imgui widgets with the code view's table and formulas."""

    def __init__(self, formulas: FormulaView):
        super().__init__()
        self.formulas = formulas

    def begin_table(self, label, columns):
        """The first columns fit their content every frame (a fixed column that cannot be
        resized is re-fitted by ImGui each frame), so a matrix row is never wrapped or cut;
        the last column stretches over what is left and wraps its text."""
        flags = imgui.TableFlags_.row_bg | imgui.TableFlags_.borders_inner_v
        if not imgui.begin_table(label, len(columns), flags):
            return False
        fitted = imgui.TableColumnFlags_.width_fixed | imgui.TableColumnFlags_.no_resize
        for name in columns[:-1]:
            imgui.table_setup_column(name, fitted)
        imgui.table_setup_column(columns[-1], imgui.TableColumnFlags_.width_stretch)
        imgui.table_headers_row()
        return True

    def matrix(self, label, lines):
        """In the editors' monospaced font, so the numbers stand in columns."""
        imgui.push_font(code_font(), CODE_FONT_SIZE)
        imgui.text_unformatted("\n".join(lines))
        imgui.pop_font()
        self._note(label)

    def next_cell(self):
        imgui.table_next_column()
        imgui.set_next_item_width(-1.0)   # a drag fills its cell

    def end_table(self):
        imgui.end_table()

    def formula(self, latex, text):
        self.formulas.draw(latex, text)


class CodeView:
    """Owns the editor (imgui state that outlives frames) and the formulas' textures."""

    def __init__(self, renderer: Renderer, imgui_renderer):
        self.renderer = renderer
        self.editor = glsl_editor()
        self.editor.set_read_only_enabled(True)
        self.formulas = FormulaView(renderer.ctx, imgui_renderer)
        self.widgets = ImguiCodeWidgets(self.formulas)
        self.listing: Listing | None = None

    def _show(self, listing: Listing) -> None:
        """Put the listing in the editor, once per change (set_text resets the view)."""
        if listing == self.listing:
            return
        self.editor.set_text(listing.text)
        self.editor.clear_markers()
        for line in listing.defines:
            tip = f"{line.key} {line.value}: {line.reason}"
            self.editor.add_marker(line.line, DEFINE_NUMBER_COLOUR, DEFINE_LINE_COLOUR, tip, tip)
        self.listing = listing

    def draw(self, state: UiState, layout: Layout) -> UiState:
        if not state.code.show:
            return state
        return float_window(state, self.widgets, TITLE, window_rect(layout), lambda s: self._contents(s, layout),
                            lambda s: s.with_(code=s.code.with_(show=False)))

    def _contents(self, state: UiState, layout: Layout) -> UiState:
        variant = Variant.of(state.scene)
        self._show(program_listing(variant, self.renderer.lighting_source(variant)))
        lab = self.renderer.lighting_override is not None and self.renderer.frame_program(variant) \
            is not self.renderer.program(variant)
        imgui.text(f"mesh.glsl, the {self.listing.stage.split('_')[0].lower()} stage (where {state.scene.shading} "
                   f"shading lights), with {'the shader lab' if lab else 'the exact'} lighting function")
        width, height = imgui.get_content_region_avail()
        imgui.begin_child("##left", (width * LEFT_SHARE, height))
        imgui.push_font(code_font(), CODE_FONT_SIZE)
        self.editor.render("##glsl", (-1.0, imgui.get_content_region_avail().y * SOURCE_SHARE))
        imgui.pop_font()
        values = self.renderer.frame_uniforms(state.scene, layout.viewport())
        state = uniform_table(state, uniform_rows(values, state.scene), self.widgets)
        imgui.end_child()
        imgui.same_line()
        imgui.begin_child("##right", (0.0, height))
        self._reasons()
        imgui.separator()
        formula_panel(state, self.widgets)
        imgui.end_child()
        return state

    def _reasons(self) -> None:
        imgui.text("Why each #define is on:")
        for line in self.listing.defines:
            imgui.text_colored(imgui.ImVec4(0.47, 0.78, 1.0, 1.0), f"{line.key} {line.value}")
            imgui.indent()
            imgui.text_wrapped(line.reason)
            imgui.unindent()
        if self.formulas.reason:
            imgui.push_style_color(imgui.Col_.text, imgui.get_style_color_vec4(imgui.Col_.text_disabled))
            imgui.text_wrapped(self.formulas.reason)
            imgui.pop_style_color()

    def release(self) -> None:
        self.formulas.release()
