"""The look: a font with the Greek letters the model is written in (α, δ, θ)
and the degree sign, dark colours, opaque docked panels, and controls whose
edges, marks and grabs stand out from what is behind them by WCAG's 3:1 for
control boundaries (4.5:1 for text), as `CONTRASTS` lists and a test checks."""
from __future__ import annotations

import logging
from importlib import resources

from imgui_bundle import imgui

log = logging.getLogger(__name__)
FONT_SIZE = 15.0
WINDOW_BG = (0.11, 0.11, 0.12, 1.0)
# Opaque colours (a translucent one would depend on what is under it).
COLOURS = {
    "window_bg": WINDOW_BG,
    "frame_bg": (0.19, 0.19, 0.21, 1.0),           # checkbox, slider track, field
    "border": (0.62, 0.62, 0.68, 1.0),             # every control's outline (frame_border_size 1)
    "slider_grab": (0.40, 0.64, 0.98, 1.0),
    "slider_grab_active": (0.55, 0.75, 1.0, 1.0),
    "check_mark": (0.45, 0.70, 1.0, 1.0),
    "scrollbar_bg": (0.08, 0.08, 0.09, 1.0),
    "scrollbar_grab": (0.42, 0.42, 0.46, 1.0),
    "separator": (0.40, 0.40, 0.45, 1.0),
    "button": (0.20, 0.36, 0.60, 1.0),
}
# (what, against what, the least ratio): control boundaries 3:1, text 4.5:1.
# An outline is one pixel wide: it is held to text's 4.5:1, against the panel
# and against the control's own fill, so an unchecked box reads as a box.
CONTRASTS = (
    ("border", "window_bg", 4.5), ("border", "frame_bg", 4.5), ("check_mark", "frame_bg", 3.0),
    ("slider_grab", "frame_bg", 3.0),
    ("scrollbar_grab", "scrollbar_bg", 3.0), ("text", "frame_bg", 4.5), ("text", "button", 4.5),
    ("text_disabled", "window_bg", 4.5),
)


def relative_luminance(rgb) -> float:
    """WCAG 2's relative luminance of an sRGB colour (components 0..1)."""
    linear = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in rgb[:3]]
    return 0.2126 * linear[0] + 0.7152 * linear[1] + 0.0722 * linear[2]


def contrast_ratio(a, b) -> float:
    """WCAG's contrast ratio (1 to 21) between two opaque colours."""
    la, lb = sorted((relative_luminance(a), relative_luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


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
    style.frame_border_size = 1.0   # an unchecked box or an empty track still shows its edge
    for name, rgba in COLOURS.items():
        style.set_color_(getattr(imgui.Col_, name), imgui.ImVec4(*rgba))
    path = font_path()
    if path is None:
        log.warning("Roboto not found in imgui_bundle; Greek letters will show as '?'")
        return
    imgui.get_io().fonts.add_font_from_file_ttf(path, FONT_SIZE)
