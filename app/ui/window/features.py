"""The composition root: every feature of app/ui, registered with the base
(app.ui.state.features) in the order their View-menu items and windows
appear. The only module that imports every feature; no feature imports it.
A new feature adds its one Feature(...) here."""
from __future__ import annotations

from app.ui.analysis.commands import analysis_menu_items, run_analysis_command
from app.ui.analysis.window import TITLE as ANALYSIS, analysis_windows
from app.ui.code.commands import code_menu_items
from app.ui.code.window import TITLE as CODE_VIEW
from app.ui.lab.window import TITLE as SHADER_LAB
from app.ui.lab.files import LAB_HANDLERS
from app.ui.state.features import Feature, register
from app.ui.state.sweep import SAVE_SHEET
from app.ui.state.ui_state import FRAME_MESH, RESET_CAMERA
from app.ui.sweep.panel import TITLE as SWEEP, sweep_menu_item
from app.ui.figures.panel import TITLE as FIGURES_WINDOW, figures_feature_state, figures_help_item, write_requested
from app.ui.figures.state import WRITE_FIGURES
from app.ui.lobe.panel import TITLE as LOBE, lobe_feature_state, lobe_menu_item
from app.ui.tour.panel import TITLE as TOUR, tour_feature_state, tour_help_item, tour_window
from app.ui.tour.steps import left
from app.ui.view.camera import recamera
from app.ui.world.panel import TITLE as WORLD_VIEW, world_menu_item


def _hand_to_sweep_window(state, request, host):
    """The sheet's pictures are the Sweep window's (app.ui.sweep.controller): its next frame writes it."""
    return state.with_(requests=(*state.requests, request))


FEATURES = (
    Feature("view", handlers={RESET_CAMERA: recamera, FRAME_MESH: recamera}),
    Feature("analysis", commands={"view_mode": run_analysis_command, "probe_tool": run_analysis_command},
            menu=analysis_menu_items, menu_separator=True, window=analysis_windows, dock={ANALYSIS: "right"}),
    Feature("world", menu=world_menu_item, menu_separator=True, dock={WORLD_VIEW: "right"}),
    Feature("lobe", state=lobe_feature_state, menu=lobe_menu_item,   # its window: app.ui.lobe.controller
            dock={LOBE: "right"}),
    Feature("sweep", handlers={SAVE_SHEET: _hand_to_sweep_window}, menu=sweep_menu_item, dock={SWEEP: "bottom"}),
    Feature("code", menu=code_menu_items, dock={CODE_VIEW: "bottom"}),      # the Code view and Shader lab items
    Feature("lab", handlers=LAB_HANDLERS, dock={SHADER_LAB: "bottom"}),
    Feature("figures", state=figures_feature_state, handlers={WRITE_FIGURES: write_requested},
            help_menu=figures_help_item, dock={FIGURES_WINDOW: "right"}),   # its window: app.ui.figures.controller
    Feature("tour", state=tour_feature_state, window=tour_window, help_menu=tour_help_item, dock={TOUR: "right"},
            leave=left),
)
register(*FEATURES)
