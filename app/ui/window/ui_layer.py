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
Where the window keeps its buffer between frames (app.ui.window.present),
only what changed is written into it.
"""
from __future__ import annotations

import ctypes
import struct

import moderngl
from imgui_bundle import imgui

from app.ui.view.blit import Blitter
from app.ui.window.imgui_renderer import ImguiRenderer

_PENDING = (imgui.ImTextureStatus.want_create, imgui.ImTextureStatus.want_updates,
            imgui.ImTextureStatus.want_destroy)


def textures_pending() -> bool:
    """ImGui asked for a texture to be made, changed or dropped (the font atlas grew)."""
    return any(tex.status in _PENDING for tex in imgui.get_platform_io().textures)


def draw_signature(draw_data: imgui.ImDrawData) -> bytes:
    """Everything a rasterisation of `draw_data` depends on: the display
    rectangle and scale, each list's vertex and index bytes and each
    command's clip rectangle, texture and index range. Equal signatures
    (with no texture pending) give equal pictures. Kept whole rather than
    hashed: comparing ~100 kB is as fast as hashing it and cannot collide."""
    pos, size, scale = draw_data.display_pos, draw_data.display_size, draw_data.framebuffer_scale
    parts = [struct.pack("6f", pos.x, pos.y, size.x, size.y, scale.x, scale.y)]
    for draw_list in draw_data.cmd_lists:
        vtx, idx = draw_list.vtx_buffer, draw_list.idx_buffer
        parts.append(struct.pack("2q", vtx.size(), idx.size()))
        parts.append(ctypes.string_at(vtx.data_address(), vtx.size() * imgui.VERTEX_SIZE))
        parts.append(ctypes.string_at(idx.data_address(), idx.size() * imgui.INDEX_SIZE))
        for cmd in draw_list.cmd_buffer:
            clip = cmd.clip_rect
            parts.append(struct.pack("4f3Q", clip.x, clip.y, clip.z, clip.w, cmd.get_tex_id(),
                                     cmd.elem_count, cmd.idx_offset))
    return b"".join(parts)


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

    def __init__(self, renderer: ImguiRenderer, blitter: Blitter, background=(0.0, 0.0, 0.0)):
        self.renderer, self.blitter, self.ctx = renderer, blitter, renderer.ctx
        self.background = background
        self._texture: moderngl.Texture | None = None
        self._framebuffer: moderngl.Framebuffer | None = None
        self._signature: bytes | None = None
        self._over_view = False  # ImGui drew over the 3D view last frame
        self.raster_count = 0  # for tests and the benchmark: times the panels were rasterised

    def _target(self, size) -> moderngl.Framebuffer:
        if self._framebuffer is None or self._framebuffer.size != tuple(size):
            self.release()
            self._texture = self.ctx.texture(tuple(size), 4)
            self._framebuffer = self.ctx.framebuffer([self._texture])
        return self._framebuffer

    def present(self, draw_data: imgui.ImDrawData, screen: moderngl.Framebuffer, view_viewport,
                show_view, view_changed: bool, kept: bool) -> bool:
        """Compose the frame in `screen`: the view's picture (`show_view()`)
        and the panels around it, then what ImGui draws over the view. With
        `kept` (the screen still holds the last frame: app.ui.window.present)
        only what changed is written. True when the panels were rasterised anew."""
        target = self._target(screen.size)
        pending = textures_pending()
        self.renderer.update_textures()  # before reading texture ids: a new one has none yet
        signature = draw_signature(draw_data)
        fresh = pending or signature != self._signature
        if fresh:
            target.clear(*self.background, 1.0)
            self.renderer.render(draw_data, target)
            self._signature, self.raster_count = signature, self.raster_count + 1
        view = tuple(view_viewport)
        over_view = self.renderer.touches(draw_data, view)
        if not kept or view_changed or over_view or self._over_view:
            show_view()  # what was drawn over the view last frame goes too
        if not kept or fresh:
            for box in outside(view, screen.size):
                self.blitter.copy(target, box, screen, box[:2])
        if over_view:
            self.renderer.render(draw_data, screen, clip_to=view)
        self._over_view = over_view
        return fresh

    def forget(self) -> None:
        """Rasterise at the next frame whatever the draw data (tests: the uncached picture)."""
        self._signature = None

    def release(self) -> None:
        for obj in (self._framebuffer, self._texture):
            if obj is not None:
                obj.release()
        self._framebuffer = self._texture = None
        self._signature = None
