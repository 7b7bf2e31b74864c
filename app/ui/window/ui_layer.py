"""The panels as a cached picture: ImGui's draw data is rasterised into a
window-sized texture only when it differs from the last frame's, and that
picture is copied into the window when the window's buffer lost it.

Under llvmpipe rasterising the panels costs more than the teapot's frame
(big blended quads and text, all in software); while the camera orbits or
nothing happens they are byte for byte the same, so a copy shows them.

What is copied is the window outside the 3D view (the menu bar, the panel
column, the status line: opaque, so the same over any background). What
ImGui draws over the view (labels, popups, the Analysis window) is drawn
again each frame straight over the view's picture, clipped to the view, so
its blending sees the scene it covers exactly as without the cache.
Where a panel shows a picture of its own (a registered texture: the World
view, the Sweep thumbnails, the lab's heat map, the formula), that picture
may change while the draw data does not: its box is rasterised every frame.
Where the window keeps its buffer between frames (app.ui.window.present),
only what changed is written into it.
"""
from __future__ import annotations

import functools

import moderngl
import numpy as np
from imgui_bundle import imgui

from app.ui.view.blit import Blitter
from app.ui.view.window_order import WindowOrder
from app.ui.window.imgui_renderer import ImguiRenderer, intersect, list_arrays, points_box

_PENDING = (imgui.ImTextureStatus.want_create, imgui.ImTextureStatus.want_updates,
            imgui.ImTextureStatus.want_destroy)


def textures_pending() -> bool:
    """ImGui asked for a texture to be made, changed or dropped (the font atlas grew)."""
    return any(tex.status in _PENDING for tex in imgui.get_platform_io().textures)


class ListCopy:
    """One draw list as it was: copies of its vertices and indices, its
    commands, and (made only when compared with a list that differs) the
    stream of its triangles in drawing order: each row the bytes of three
    vertices (position, uv, colour) and of its command's clip rectangle and
    texture; `positions` the corners, (triangles, 3, 2)."""

    def __init__(self, draw_list):
        vertices, indices = list_arrays(draw_list)
        self.vertices, self.indices = vertices.copy(), indices.copy()
        self.commands = tuple((c.clip_rect.x, c.clip_rect.y, c.clip_rect.z, c.clip_rect.w, c.get_tex_id(),
                               c.elem_count, c.idx_offset) for c in draw_list.cmd_buffer)

    def same_as(self, other: "ListCopy") -> bool:
        return (self.commands == other.commands and self.vertices.tobytes() == other.vertices.tobytes()
                and self.indices.tobytes() == other.indices.tobytes())

    @functools.cached_property
    def rows(self) -> np.ndarray:
        parts = []
        for x0, y0, x1, y1, texture, count, first in self.commands:
            triangles = self.indices[first:first + count // 3 * 3].reshape(-1, 3)
            state = np.frombuffer(np.array([x0, y0, x1, y1], "<f4").tobytes()
                                  + np.array([texture], "<u8").tobytes(), np.uint8)
            corners = self.vertices[triangles].view(np.uint8).reshape(len(triangles), -1)
            parts.append(np.hstack([corners, np.broadcast_to(state, (len(triangles), len(state)))]))
        return np.vstack(parts) if parts else np.zeros((0, 3 * imgui.VERTEX_SIZE + 24), np.uint8)

    @functools.cached_property
    def positions(self) -> np.ndarray:
        triangles = [self.indices[first:first + count // 3 * 3].reshape(-1, 3)
                     for _, _, _, _, _, count, first in self.commands]
        if not triangles:
            return np.zeros((0, 3, 2), np.float32)
        return self.vertices["pos"][np.concatenate(triangles)]


def copy_draw_data(draw_data: imgui.ImDrawData) -> tuple[tuple, list[ListCopy]]:
    """What a rasterisation of `draw_data` depends on, kept to compare with
    the next frame's: the display rectangle and scale, and each list's triangles."""
    pos, size, scale = draw_data.display_pos, draw_data.display_size, draw_data.framebuffer_scale
    header = (pos.x, pos.y, size.x, size.y, scale.x, scale.y, len(draw_data.cmd_lists))
    return header, [ListCopy(draw_list) for draw_list in draw_data.cmd_lists]


def framebuffer_size(draw_data: imgui.ImDrawData) -> tuple[int, int]:
    """The window's framebuffer in pixels, as ImGui draws for it this frame."""
    size, scale = draw_data.display_size, draw_data.framebuffer_scale
    return round(size.x * scale.x), round(size.y * scale.y)


def identical(old, new) -> bool:
    """Two copies of draw data are byte for byte the same (the same picture,
    and the same answers about what their commands cover)."""
    (old_header, old_lists), (new_header, new_lists) = old, new
    return old_header == new_header and all(map(ListCopy.same_as, old_lists, new_lists))


def _same_rows(a: np.ndarray, b: np.ndarray) -> int:
    """How many leading rows of a and b are equal."""
    count = min(len(a), len(b))
    differ = np.flatnonzero((a[:count] != b[:count]).any(axis=1))
    return int(differ[0]) if len(differ) else count


def _changed_points(old: ListCopy, new: ListCopy) -> np.ndarray | None:
    """Corners of the triangles that differ between two versions of a list
    (old and new), or None. The streams share a head and a tail: a pixel
    that only those cover sees the same triangles in the same order."""
    if old.same_as(new):  # the usual case: a byte comparison, no triangle stream made
        return None
    head = _same_rows(old.rows, new.rows)
    if head == len(old.rows) == len(new.rows):
        return None
    tail = _same_rows(old.rows[head:][::-1], new.rows[head:][::-1])
    changed = [old.positions[head:len(old.rows) - tail], new.positions[head:len(new.rows) - tail]]
    return np.concatenate(changed).reshape(-1, 2)


def damage(old, new, draw_data: imgui.ImDrawData):
    """GL boxes (x, y, w, h), one per changed draw list, holding every pixel
    that can differ between the pictures of two copies of draw data; [] when
    none can; "all" when the display itself changed."""
    (old_header, old_lists), (new_header, new_lists) = old, new
    if old_header != new_header:
        return "all"
    fb_height = int(draw_data.display_size.y * draw_data.framebuffer_scale.y)
    boxes = []
    for points in map(_changed_points, old_lists, new_lists):
        if points is not None and len(points):
            box = points_box(points.min(axis=0), points.max(axis=0), draw_data, fb_height)
            boxes += [box] if box is not None else []
    return boxes


def outside(viewport, size) -> list[tuple[int, int, int, int]]:
    """The window (`size`, GL pixels) less the `viewport` rectangle, as up to four boxes."""
    left, bottom, width, height = viewport
    total_w, total_h = size
    top, right = bottom + height, left + width
    boxes = [(0, 0, total_w, bottom), (0, top, total_w, total_h - top),
             (0, bottom, left, height), (right, bottom, total_w - right, height)]
    return [box for box in boxes if box[2] > 0 and box[3] > 0]


class UiLayer:
    """The panels' picture and when to make it again."""

    def __init__(self, renderer: ImguiRenderer, blitter: Blitter, background=(0.0, 0.0, 0.0),
                 window_order: WindowOrder | None = None):
        self.renderer, self.blitter, self.ctx = renderer, blitter, renderer.ctx
        self.window_order = window_order if window_order is not None and window_order.available else None
        self.background = background
        self._texture: moderngl.Texture | None = None
        self._framebuffer: moderngl.Framebuffer | None = None
        self._copy = None  # the draw data last rasterised (copy_draw_data)
        # What the commands of that draw data show, worked out once for it
        # (a frame whose draw data is byte for byte the same, as while the
        # camera orbits, reuses it): the boxes of its pictures, and whether
        # it draws into a given view box.
        self._pictures = None
        self._touches: dict[tuple, bool] = {}
        self.over_view = False  # ImGui drew over the 3D view last frame: the view needs its picture again
        # Last frame's draw data equalled the one before, with no picture of a
        # panel's own and nothing over the view (app.ui.window.still_panels).
        self.unchanged = False
        self.raster_count = 0  # for tests and the benchmark: times the panels were rasterised

    @property
    def picture(self) -> moderngl.Framebuffer | None:
        """The panels' picture (None before the first frame through the layer)."""
        return self._framebuffer

    def _target(self, size) -> moderngl.Framebuffer:
        if self._framebuffer is None or self._framebuffer.size != tuple(size):
            self.release()
            if self.window_order is not None:  # stored as the window is: its boxes copy in as memcpys
                self._framebuffer = self.window_order.framebuffer(size, depth=False)
                self._texture = self._framebuffer.color_attachments[0]
            else:
                self._texture = self.ctx.texture(tuple(size), 4)
                self._framebuffer = self.ctx.framebuffer([self._texture])
        return self._framebuffer

    def present(self, draw_data: imgui.ImDrawData, screen: moderngl.Framebuffer, view_viewport,
                kept: bool) -> bool:
        """Show the panels in `screen` around the view (whose picture is
        there already), then what ImGui draws over the view. With `kept` (the
        screen still holds the last frame: app.ui.window.present) only what
        changed is written. True when the panels were rasterised anew."""
        size = framebuffer_size(draw_data)  # screen.size is the window's size when the context was made
        target = self._target(size)
        boxes, same = self._rasterise(draw_data, target)
        view = tuple(view_viewport)
        over_view = self._touches.get(view)
        if over_view is None:
            over_view = self._touches[view] = self.renderer.touches(draw_data, view)
        for part in outside(view, size):
            for box in ([part] if not kept or boxes == "all" else [intersect(part, b) for b in boxes]):
                if box is not None:
                    self.blitter.copy(target, box, screen, box[:2])
        if over_view:
            self.renderer.render(draw_data, screen, clip_to=view)
        self.over_view = over_view
        self.unchanged = same and not boxes and not over_view
        return bool(boxes)

    def _rasterise(self, draw_data: imgui.ImDrawData, target: moderngl.Framebuffer):
        """Bring the picture up to `draw_data`; the boxes rasterised again ("all",
        or a list) and whether the draw data was the last frame's."""
        pending = textures_pending()
        self.renderer.update_textures()  # before reading texture ids: a new one has none yet
        copy = copy_draw_data(draw_data)
        same = not pending and self._copy is not None and identical(self._copy, copy)
        if same:
            boxes = []
        else:  # other draw data: what its commands show is worked out again
            boxes = "all" if pending or self._copy is None else damage(self._copy, copy, draw_data)
            self._pictures, self._touches = None, {}
        if boxes != "all":  # a texture's picture may have changed under the same draw data
            if self._pictures is None:
                self._pictures = self.renderer.picture_boxes(draw_data)
            boxes = boxes + self._pictures
        if boxes == "all":
            target.clear(*self.background, 1.0)
            self.renderer.render(draw_data, target)
        else:
            for box in boxes:  # only where something changed: clear it, draw every command clipped to it
                self.ctx.scissor = box
                target.clear(*self.background, 1.0)
                self.ctx.scissor = None
                self.renderer.render(draw_data, target, clip_to=box)
        if boxes:
            self._copy, self.raster_count = copy, self.raster_count + 1
        elif not same:  # no pixel can differ: the picture is this draw data's too (and so are the answers above)
            self._copy = copy
        return boxes, same

    def forget(self) -> None:
        """Rasterise at the next frame whatever the draw data (tests: the uncached picture)."""
        self._copy, self._pictures, self._touches = None, None, {}

    def release(self) -> None:
        for obj in (self._framebuffer, self._texture):
            if obj is not None:
                obj.release()
        self._framebuffer = self._texture = None
        self._copy, self._pictures, self._touches = None, None, {}
