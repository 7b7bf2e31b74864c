"""One frame of the user interface: the menu bar, the docked panel column,
the status line and the popups, placed by the Layout. imgui only."""
from __future__ import annotations

from dataclasses import replace

from imgui_bundle import imgui

from app.ui.layout import Layout
from app.ui.panels.screenshot import capture_panel
from app.ui.panels.dialogs import confirm_panel, path_dialog_panel
from app.ui.panels.help import help_panel
from app.ui.panels.lights import light_panel
from app.ui.panels.material import material_panel
from app.ui.panels.menu import menu_panel
from app.ui.panels.messages import messages_window
from app.ui.panels.mesh import mesh_panel
from app.ui.panels.model import model_panel
from app.ui.panels.shading import shading_panel
from app.ui.panels.status import status_panel
from app.ui.panels.view import view_panel
from app.ui.plots import ImguiAnalysisWidgets
from app.ui.state import features
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets

# The lecture's controls first; the model's options beyond it after the lights.
SIDE_PANELS = (shading_panel, material_panel, light_panel, model_panel, mesh_panel, view_panel, capture_panel)
LABEL_WIDTH = 110.0
_FIXED = (imgui.WindowFlags_.no_move | imgui.WindowFlags_.no_resize | imgui.WindowFlags_.no_collapse
          | imgui.WindowFlags_.no_saved_settings | imgui.WindowFlags_.no_bring_to_front_on_focus
          | imgui.WindowFlags_.no_docking)


def bar_heights() -> tuple[float, float]:
    """(menu bar, status line) heights for the current font and style."""
    return imgui.get_frame_height(), imgui.get_frame_height() + 2.0


def _fixed_window(name: str, rect, flags: int = 0) -> bool:
    x, y, w, h = rect
    imgui.set_next_window_pos((x, y))
    imgui.set_next_window_size((w, h))
    visible, _ = imgui.begin(name, None, _FIXED | flags)
    return visible


def side_column(state: UiState, ui: Widgets, layout: Layout) -> UiState:
    if _fixed_window("Lighting Explorer", layout.side_rect, imgui.WindowFlags_.no_title_bar):
        imgui.push_item_width(-LABEL_WIDTH)  # editors fill the column, labels keep their room
        for panel in SIDE_PANELS:
            state = panel(state, ui)
        imgui.pop_item_width()
    imgui.end()
    return state


SPLITTER_COLOUR = (0.45, 0.45, 0.5, 1.0)   # 3.4:1 on the panel background
SPLITTER_ACTIVE = (0.75, 0.75, 0.8, 1.0)


def column_splitter(state: UiState, layout: Layout) -> UiState:
    """The panel column's right edge: dragging it sets the column's width
    (kept in the settings, within what Layout allows)."""
    x, y, w, h = layout.splitter_rect
    imgui.push_style_var(imgui.StyleVar_.window_padding, (0.0, 0.0))
    imgui.push_style_var(imgui.StyleVar_.window_min_size, (1.0, 1.0))
    flags = imgui.WindowFlags_.no_title_bar | imgui.WindowFlags_.no_scrollbar | imgui.WindowFlags_.no_background
    if _fixed_window("##column_edge", layout.splitter_rect, flags):
        imgui.invisible_button("##column_edge", (w, h))
        active, hovered = imgui.is_item_active(), imgui.is_item_hovered()
        if active or hovered:
            imgui.set_mouse_cursor(imgui.MouseCursor_.resize_ew)
        colour = imgui.color_convert_float4_to_u32(imgui.ImVec4(*(SPLITTER_ACTIVE if active or hovered
                                                                 else SPLITTER_COLOUR)))
        imgui.get_window_draw_list().add_rect_filled((x + w / 2 - 1.0, y), (x + w / 2 + 1.0, y + h), colour)
        if active and imgui.get_io().mouse_delta.x != 0.0:
            wanted = replace(layout, side_width=imgui.get_io().mouse_pos.x + w / 2).column_width
            state = state.with_(settings=replace(state.settings, side_width=float(round(wanted))))
    imgui.end()
    imgui.pop_style_var(2)
    return state


def status_line(state: UiState, ui: Widgets, layout: Layout) -> UiState:
    flags = imgui.WindowFlags_.no_title_bar | imgui.WindowFlags_.no_scrollbar
    if _fixed_window("##status", layout.status_rect, flags):
        state = status_panel(state, ui)
    imgui.end()
    return state


def draw_ui(state: UiState, layout: Layout, ui: Widgets | None = None) -> UiState:
    """Every panel, in an imgui frame the caller has begun."""
    ui = ui or ImguiAnalysisWidgets()
    if imgui.begin_main_menu_bar():
        state = menu_panel(state, ui)
        imgui.end_main_menu_bar()
    state = side_column(state, ui, layout)
    state = column_splitter(state, layout)
    state = status_line(state, ui, layout)
    for feature in features.registered():   # the Analysis window and labels, and each new window
        if feature.window:
            state = feature.window(state, ui, layout)
    state = help_panel(state, ui)
    state = messages_window(state, ui, layout)
    state = path_dialog_panel(state, ui)
    return confirm_panel(state, ui)
