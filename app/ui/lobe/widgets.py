"""The Lobe window's widgets in the real window: implot for the polar plot
(x = I·sin φ, y = I·cos φ; L's tip a draggable point), implot3d for the lobe
over the hemisphere, and the lit sphere as an image the pointer drags on."""
from __future__ import annotations

import numpy as np
from imgui_bundle import imgui, implot, implot3d

from app.ui.plots import ImguiAnalysisWidgets

LIGHT_COLOUR = (1.0, 0.85, 0.3, 1.0)
MIRROR_COLOUR = (0.85, 0.85, 0.85, 1.0)
POLAR_HEIGHT = 300.0


def _vec4(rgba) -> imgui.ImVec4:
    return imgui.ImVec4(*rgba)


def _f64(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64).reshape(-1)


class ImguiLobeWidgets(ImguiAnalysisWidgets):
    def __init__(self):
        super().__init__()
        self._sphere_drag = False
        self.polar_frame = None   # where the polar plot's origin is on screen and its pixels per unit (tests)

    def polar_plot(self, title, curves, arrows, light_tip):
        dragged = None
        length = float(np.hypot(*light_tip)) or 1.0
        flags = implot.Flags_.equal | implot.Flags_.no_menus | implot.Flags_.no_box_select
        if not implot.begin_plot(title, (-1.0, POLAR_HEIGHT), flags):
            return None
        implot.setup_axes("I · sin φ", "I · cos φ")
        implot.setup_axes_limits(-length, length, -0.05 * length, 1.12 * length, implot.Cond_.always)
        implot.setup_legend(implot.Location_.north_east)
        for k, curve in enumerate(curves):
            spec = implot.Spec(line_color=_vec4((*curve.colour, 1.0)), line_weight=2.0)
            implot.plot_line(f"{curve.label}##curve{k}", _f64(curve.x), _f64(curve.y), spec)
        for name, colour in (("L", LIGHT_COLOUR), ("R", MIRROR_COLOUR)):
            xs, ys = arrows[name]
            implot.plot_line(f"##{name}", _f64(xs), _f64(ys), implot.Spec(line_color=_vec4(colour), line_weight=1.5,
                                                                          flags=implot.ItemFlags_.no_legend))
            implot.plot_text(name, float(xs[1]) * 1.04, float(ys[1]) * 1.04)
        origin, unit = implot.plot_to_pixels(0.0, 0.0), implot.plot_to_pixels(1.0, 1.0)
        self.polar_frame = ((origin.x, origin.y), (unit.x - origin.x, unit.y - origin.y))   # pixels of (0,0), per unit
        changed, x, y, *_ = implot.drag_point(0, float(light_tip[0]), float(light_tip[1]), _vec4(LIGHT_COLOUR), 6.0)
        if changed:
            dragged = (float(x), float(y))
        implot.end_plot()
        self._note(title)
        return dragged

    def lobe_3d(self, title, surface, curves):
        size = imgui.get_content_region_avail()
        # The legend is the polar plot's (the same colours); the lobe's shape is what this one shows.
        flags = implot3d.Flags_.no_legend | implot3d.Flags_.equal
        if not implot3d.begin_plot(title, (max(160.0, size.x), max(160.0, min(size.y, 260.0))), flags):
            return
        extent = max([float(np.abs(c.intensity).max()) for c in curves] + [0.05]) * 1.05
        plain = implot3d.AxisFlags_.no_tick_labels
        implot3d.setup_axes("x (towards R)", "y", "N", plain, plain, plain)
        implot3d.setup_box_scale(1.4, 1.4, 1.4)
        implot3d.setup_axes_limits(-extent, extent, -extent, extent, 0.0, extent, implot3d.Cond_.always)
        if surface is not None:
            polar, azimuth = surface.x.shape
            implot3d.plot_surface("##surface", _f64(surface.x), _f64(surface.y), _f64(surface.z),
                                  azimuth, polar)
        for k, curve in enumerate(curves):
            spec = implot3d.Spec(line_color=_vec4((*curve.colour, 1.0)), line_weight=2.0)
            implot3d.plot_line(f"{curve.label}##line{k}", _f64(curve.x), _f64(np.zeros_like(curve.x)),
                               _f64(curve.y), spec)
        implot3d.end_plot()
        self._note(title)

    def sphere(self, label, texture, size):
        """The lit sphere; (u, v) −1…1 from its centre (v up) while the left
        button drags on it (a press on it starts the drag)."""
        pos = imgui.get_cursor_screen_pos()
        imgui.invisible_button(label, (size, size))
        imgui.get_window_draw_list().add_image(imgui.ImTextureRef(texture), pos, (pos.x + size, pos.y + size),
                                               (0.0, 1.0), (1.0, 0.0))
        self._note(label)
        if imgui.is_item_activated():
            self._sphere_drag = True
        if not imgui.is_mouse_down(0):
            self._sphere_drag = False
        if not (self._sphere_drag and imgui.is_item_active()):
            return None
        mouse = imgui.get_io().mouse_pos
        return 2.0 * (mouse.x - pos.x) / size - 1.0, 1.0 - 2.0 * (mouse.y - pos.y) / size
