"""The look: a font with the Greek letters the model is written in (α, δ, θ)
and the degree sign, dark colours, opaque docked panels."""
from __future__ import annotations

import logging
from importlib import resources

from imgui_bundle import imgui

log = logging.getLogger(__name__)
FONT_SIZE = 15.0


def font_path() -> str | None:
    """Roboto, shipped inside imgui-bundle (ImGui's own font is ASCII only)."""
    path = resources.files("imgui_bundle").joinpath("assets/fonts/Roboto/Roboto-Regular.ttf")
    return str(path) if path.is_file() else None


def apply_style() -> None:
    """Call once, with the window's ImGui context current, before the first frame."""
    imgui.style_colors_dark()
    style = imgui.get_style()
    style.window_rounding = 0.0     # docked panels meet the window edges
    style.frame_rounding = 3.0
    style.set_color_(imgui.Col_.window_bg, imgui.ImVec4(0.11, 0.11, 0.12, 1.0))
    path = font_path()
    if path is None:
        log.warning("Roboto not found in imgui_bundle; Greek letters will show as '?'")
        return
    imgui.get_io().fonts.add_font_from_file_ttf(path, FONT_SIZE)
