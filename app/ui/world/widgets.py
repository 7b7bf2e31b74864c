"""The World window's own widgets: its picture (a texture drawn on the
window's draw list over a plain dummy item, so the gizmo can still take
clicks there), orbit and zoom gestures on it, the light gizmo (ImGuizmo),
labels, and a see-through window over the 3D view for the gizmo there."""
from __future__ import annotations

from typing import Protocol

import numpy as np
from imgui_bundle import imgui, imguizmo

from app.render.uniforms import column_major
from app.ui import docking
from app.ui.plots import AnalysisWidgets, ImguiAnalysisWidgets
from app.ui.state.world import MOVE

gizmo = imguizmo.im_guizmo
MIN_PICTURE = 64.0
_OVERLAY_FLAGS = (imgui.WindowFlags_.no_decoration | imgui.WindowFlags_.no_background
                  | imgui.WindowFlags_.no_inputs | imgui.WindowFlags_.no_saved_settings
                  | imgui.WindowFlags_.no_focus_on_appearing | imgui.WindowFlags_.no_bring_to_front_on_focus
                  | imgui.WindowFlags_.no_nav)


class WorldWidgets(AnalysisWidgets, Protocol):
    def begin_world(self, title: str, rect) -> tuple[bool, bool]: ...
    def picture_size(self) -> tuple[int, int]: ...
    def picture(self, label: str, texture: int, size: tuple[int, int]) -> tuple[tuple, tuple, float]: ...
    def gizmo(self, label: str, view: np.ndarray, projection: np.ndarray, rect, matrix: np.ndarray,
              operation: str) -> np.ndarray | None: ...
    def world_label(self, x: float, y: float, text: str, colour) -> None: ...
    def begin_overlay(self, rect) -> None: ...
    def end_overlay(self) -> None: ...


def _matrix16(matrix: np.ndarray):
    return gizmo.Matrix16(column_major(matrix).astype(np.float32).reshape(16).tolist())


def _u32(rgb) -> int:
    return imgui.color_convert_float4_to_u32(imgui.ImVec4(*rgb, 1.0))


class ImguiWorldWidgets(ImguiAnalysisWidgets):
    """The real ones. `gizmo_over[label]`: the pointer was over (or dragging)
    that gizmo in the last frame, so a press there is the gizmo's."""

    def __init__(self):
        super().__init__()
        self.gizmo_over: dict[str, bool] = {}
        self.gizmo_using: dict[str, bool] = {}  # dragging it this frame (it starts in the frame of the click)
        self._over_picture = False
        self._orbiting = False

    def begin_world(self, title, rect):
        """A movable, resizable, closable window, kept inside `area` as every
        floating window (its close button stays on screen); not movable by a
        drag on its picture. Docked at its place first (Feature.dock)."""
        x, y, w, h = rect
        dockable = docking.dockable(title)
        if not (dockable and docking.dock_first_use(title)):
            imgui.set_next_window_pos((x, y), imgui.Cond_.first_use_ever)
            imgui.set_next_window_size((w, h), imgui.Cond_.first_use_ever)
        if not dockable or docking.floating(title):  # a docked one takes its node's size
            self._limit_size()
        flags = imgui.WindowFlags_.no_move if self._over_picture else 0
        visible, still_open = imgui.begin(title, True, flags | imgui.WindowFlags_.no_scrollbar)
        if not (dockable and docking.is_docked()):
            self._keep_inside()
        return visible, bool(still_open)

    def picture_size(self):
        avail = imgui.get_content_region_avail()
        return int(max(MIN_PICTURE, avail.x)), int(max(MIN_PICTURE, avail.y))

    def picture(self, label, texture, size):
        """(screen rect (x, y, w, h), orbit drag (dx, dy) this frame, wheel)."""
        pos = imgui.get_cursor_screen_pos()
        imgui.dummy(size)
        end = (pos.x + size[0], pos.y + size[1])
        # The target's rows are bottom first (GL): flip v.
        imgui.get_window_draw_list().add_image(imgui.ImTextureRef(texture), pos, end, (0.0, 1.0), (1.0, 0.0))
        self._note(label)
        hovered = imgui.is_item_hovered()
        self._over_picture = hovered
        io = imgui.get_io()
        if hovered and imgui.is_mouse_clicked(0) and not self.gizmo_over.get("world"):
            self._orbiting = True
        if not imgui.is_mouse_down(0):
            self._orbiting = False
        drag = (io.mouse_delta.x, io.mouse_delta.y) if self._orbiting else (0.0, 0.0)
        return (pos.x, pos.y, float(size[0]), float(size[1])), drag, io.mouse_wheel if hovered else 0.0

    def gizmo(self, label, view, projection, rect, matrix, operation):
        gizmo.push_id(label)
        gizmo.set_drawlist()
        gizmo.set_rect(*rect)
        handle = _matrix16(matrix)
        op = gizmo.OPERATION.translate if operation == MOVE else gizmo.OPERATION.rotate
        moved = gizmo.manipulate(_matrix16(view), _matrix16(projection), op, gizmo.MODE.world, handle)
        self.gizmo_over[label] = gizmo.is_over() or gizmo.is_using()
        self.gizmo_using[label] = gizmo.is_using()
        gizmo.pop_id()
        if not moved:
            return None
        return np.asarray(handle.values, dtype=np.float64).reshape(4, 4).T

    def world_label(self, x, y, text, colour):
        imgui.get_window_draw_list().add_text((x, y), _u32(colour), text)

    def begin_overlay(self, rect):
        x, y, w, h = rect
        imgui.set_next_window_pos((x, y))
        imgui.set_next_window_size((w, h))
        imgui.begin("##view_gizmo", None, _OVERLAY_FLAGS)

    def end_overlay(self):
        imgui.end()
