"""Draw Dear ImGui's draw data with moderngl, honouring ImGui 1.92's texture protocol.

moderngl-window 3.1.1's bundled ``integrations/imgui_bundle.py`` still calls
``io.fonts.get_tex_data_as_rgba32()``, which imgui-bundle removed in 1.92
(moderngl-window issue #222). Since 1.92 the *renderer* owns textures: it sets
``BackendFlags_.renderer_has_textures`` and, every frame, walks
``imgui.get_platform_io().textures`` creating, updating and destroying the GPU
copy of each ``ImTextureData`` (the font atlas grows and changes at run time).
This module ports imgui-bundle's ``python_backends/opengl_base_backend.py`` and
``opengl_backend_programmable.py`` from PyOpenGL to moderngl.

Tested with moderngl 5.13.0, moderngl-window 3.1.1, imgui-bundle 1.93.0.
"""

import ctypes

import moderngl
import numpy as np
from imgui_bundle import imgui

_VERTEX_SHADER = """
#version 330
uniform mat4 projection;  // ImGui display coordinates -> clip space
in vec2 in_position;
in vec2 in_uv;
in vec4 in_color;
out vec2 uv;
out vec4 color;
void main() {
    uv = in_uv;
    color = in_color;
    gl_Position = projection * vec4(in_position, 0.0, 1.0);
}
"""

_FRAGMENT_SHADER = """
#version 330
uniform sampler2D atlas;
in vec2 uv;
in vec4 color;
out vec4 frag_color;
void main() {
    frag_color = color * texture(atlas, uv);
}
"""

_Status = imgui.ImTextureStatus


def orthographic_projection(display_pos, display_size) -> tuple[float, ...]:
    """Column-major matrix mapping the ImGui display rectangle to clip space (y down)."""
    left, top = display_pos.x, display_pos.y
    right, bottom = left + display_size.x, top + display_size.y
    return (
        2.0 / (right - left), 0.0, 0.0, 0.0,
        0.0, 2.0 / (top - bottom), 0.0, 0.0,
        0.0, 0.0, -1.0, 0.0,
        (right + left) / (left - right), (top + bottom) / (bottom - top), 0.0, 1.0,
    )


def intersect(box, clip):
    """The overlap of two GL boxes (x, y, w, h), None when empty; `clip` None: `box`."""
    if box is None or clip is None:
        return box
    x0, y0 = max(box[0], clip[0]), max(box[1], clip[1])
    x1, y1 = min(box[0] + box[2], clip[0] + clip[2]), min(box[1] + box[3], clip[1] + clip[3])
    return (x0, y0, x1 - x0, y1 - y0) if x1 > x0 and y1 > y0 else None


_VERTEX = np.dtype([("pos", "<f4", 2), ("uv", "<f4", 2), ("col", "<u4")])


def list_arrays(draw_list) -> tuple[np.ndarray, np.ndarray]:
    """A draw list's vertices (pos, uv, col) and indices as numpy views of ImGui's memory."""
    vtx, idx = draw_list.vtx_buffer, draw_list.idx_buffer
    vertices = np.frombuffer(_native_bytes(vtx.data_address(), vtx.size() * imgui.VERTEX_SIZE), _VERTEX)
    index_type = np.uint16 if imgui.INDEX_SIZE == 2 else np.uint32
    return vertices, np.frombuffer(_native_bytes(idx.data_address(), idx.size() * imgui.INDEX_SIZE), index_type)


def points_box(low, high, draw_data, fb_height: int):
    """GL box (x, y, w, h) of the pixels whose centres can lie between the
    display points `low` and `high`: [floor, ceil) in framebuffer pixels."""
    offset, scale = draw_data.display_pos, draw_data.framebuffer_scale
    x0, y0 = np.floor((np.asarray(low) - (offset.x, offset.y)) * (scale.x, scale.y)).astype(int)
    x1, y1 = np.ceil((np.asarray(high) - (offset.x, offset.y)) * (scale.x, scale.y)).astype(int)
    if x1 <= x0 or y1 <= y0:
        return None
    return int(x0), int(fb_height - y1), int(x1 - x0), int(y1 - y0)


def drawn_box(draw_list, cmd, draw_data, fb_height: int):
    """GL box of the pixels the command's triangles can cover."""
    if cmd.elem_count == 0:
        return None
    vertices, indices = list_arrays(draw_list)
    points = vertices["pos"][indices[cmd.idx_offset:cmd.idx_offset + cmd.elem_count]]
    return points_box(points.min(axis=0), points.max(axis=0), draw_data, fb_height)


def triangles_touch(draw_list, cmd, draw_data, fb_height: int, box) -> bool:
    """Whether a triangle of the command can cover a pixel of `box` (GL):
    each triangle's own box, not the command's, so that the dock space's
    splitters around the 3D view (one command) do not count as over it."""
    if cmd.elem_count == 0:
        return False
    vertices, indices = list_arrays(draw_list)
    points = vertices["pos"][indices[cmd.idx_offset:cmd.idx_offset + cmd.elem_count]].reshape(-1, 3, 2)
    offset, scale = draw_data.display_pos, draw_data.framebuffer_scale
    low = np.floor((points.min(axis=1) - (offset.x, offset.y)) * (scale.x, scale.y))
    high = np.ceil((points.max(axis=1) - (offset.x, offset.y)) * (scale.x, scale.y))
    x, y, w, h = box   # GL: y up from the bottom; the points' y is down from the top
    top, bottom = fb_height - (y + h), fb_height - y
    hit = (low[:, 0] < x + w) & (high[:, 0] > x) & (low[:, 1] < bottom) & (high[:, 1] > top) \
        & (high[:, 0] > low[:, 0]) & (high[:, 1] > low[:, 1])
    return bool(hit.any())


def _native_bytes(address: int, size: int) -> ctypes.Array:
    """View ``size`` bytes of ImGui-owned memory without copying."""
    return (ctypes.c_byte * size).from_address(address)


class ImguiRenderer:
    """Renders ``imgui.ImDrawData`` into a moderngl framebuffer.

    The current ImGui context must exist before construction. Textures are keyed
    by their GL name (``texture.glo``), which is also the ``ImTextureID`` ImGui
    stores: ``register_texture`` lets panels show own textures via ``imgui.image``.
    """

    def __init__(self, ctx: moderngl.Context):
        if imgui.get_current_context() is None:
            raise RuntimeError("Create the ImGui context (imgui.create_context()) first")
        self.ctx = ctx
        self._textures: dict[int, moderngl.Texture] = {}
        self._own: set[int] = set()  # the ids of ImGui's own textures (the font atlas); the rest are registered
        self._program = ctx.program(vertex_shader=_VERTEX_SHADER, fragment_shader=_FRAGMENT_SHADER)
        self._program["atlas"].value = 0
        self._vertices = ctx.buffer(reserve=imgui.VERTEX_SIZE * 4096, dynamic=True)
        self._indices = ctx.buffer(reserve=imgui.INDEX_SIZE * 8192, dynamic=True)
        self._vao = ctx.vertex_array(
            self._program,
            [(self._vertices, "2f 2f 4f1", "in_position", "in_uv", "in_color")],
            index_buffer=self._indices,
            index_element_size=imgui.INDEX_SIZE,
        )
        self._announce_texture_support()

    def _announce_texture_support(self) -> None:
        """Tell ImGui this renderer creates and updates its textures itself."""
        imgui.get_io().backend_flags |= imgui.BackendFlags_.renderer_has_textures
        platform_io = imgui.get_platform_io()
        max_size = self.ctx.info["GL_MAX_TEXTURE_SIZE"]
        platform_io.renderer_texture_max_width = max_size
        platform_io.renderer_texture_max_height = max_size

    # -- textures -------------------------------------------------------------

    def register_texture(self, texture: moderngl.Texture) -> int:
        """Make a moderngl texture drawable by ``imgui.image``; returns its ImTextureID."""
        self._textures[texture.glo] = texture
        return texture.glo

    def forget_texture(self, texture: moderngl.Texture) -> None:
        """Undo ``register_texture`` (before the caller releases the texture)."""
        self._textures.pop(texture.glo, None)

    def update_textures(self) -> None:
        """Apply every pending create/update/destroy request ImGui has queued."""
        for tex in imgui.get_platform_io().textures:
            if tex.status == _Status.want_create:
                self._create_texture(tex)
            elif tex.status == _Status.want_updates:
                self._update_texture(tex)
            elif tex.status == _Status.want_destroy:
                self._destroy_texture(tex)

    @staticmethod
    def _pixels(tex: imgui.ImTextureData) -> np.ndarray:
        """The texture's CPU pixels as a (height, width, 4) uint8 view."""
        if tex.format != imgui.ImTextureFormat.rgba32:
            raise ValueError(f"Unsupported ImGui texture format {tex.format}")
        return tex.get_pixels_array().reshape(tex.height, tex.width, 4)

    def _create_texture(self, tex: imgui.ImTextureData) -> None:
        # Bilinear filtering is required: ImGui bakes anti-aliased lines into the atlas.
        texture = self.ctx.texture((tex.width, tex.height), 4, self._pixels(tex).tobytes())
        texture.filter = moderngl.LINEAR, moderngl.LINEAR
        texture.repeat_x = texture.repeat_y = False
        tex.set_tex_id(self.register_texture(texture))
        self._own.add(texture.glo)
        tex.set_status(_Status.ok)

    def _update_texture(self, tex: imgui.ImTextureData) -> None:
        # ImGui only writes regions it has never sampled, so sub-rectangle uploads are safe.
        texture, pixels = self._textures[tex.tex_id], self._pixels(tex)
        for r in tex.updates:
            block = np.ascontiguousarray(pixels[r.y : r.y + r.h, r.x : r.x + r.w])
            texture.write(block, viewport=(r.x, r.y, r.w, r.h))
        tex.set_status(_Status.ok)

    def _destroy_texture(self, tex: imgui.ImTextureData) -> None:
        texture = self._textures.pop(tex.tex_id, None)
        self._own.discard(tex.tex_id)
        if texture is not None:
            texture.release()
        tex.set_tex_id(0)
        tex.set_status(_Status.destroyed)

    # -- drawing --------------------------------------------------------------

    def render(self, draw_data: imgui.ImDrawData, framebuffer: moderngl.Framebuffer | None = None,
               clip_to: tuple[int, int, int, int] | None = None) -> None:
        """Draw ``draw_data`` over ``framebuffer`` (default: the bound one);
        with ``clip_to`` (x, y, w, h; GL pixels) only what falls inside it.

        Blending on, depth test and face culling off, fill mode, a scissor per
        command. Afterwards the enable flags, the bound framebuffer, its
        viewport and scissor, and wireframe mode are as they were. Blend
        function and equation are left at moderngl's defaults
        (SRC_ALPHA, ONE_MINUS_SRC_ALPHA; FUNC_ADD), which ImGui needs.
        """
        self.update_textures()
        scale = draw_data.framebuffer_scale
        fb_width = int(draw_data.display_size.x * scale.x)
        fb_height = int(draw_data.display_size.y * scale.y)
        if fb_width <= 0 or fb_height <= 0:
            return
        target = framebuffer or self.ctx.fbo
        saved = target.viewport, self._scissor_of(target), self.ctx.wireframe
        # The scope restores the enable flags and the previously bound framebuffer on exit.
        with self.ctx.scope(target, enable_only=moderngl.BLEND):
            try:
                self._set_draw_state(target, draw_data, fb_width, fb_height)
                for draw_list in draw_data.cmd_lists:
                    self._draw_list(draw_list, draw_data, fb_height, clip_to)
            finally:
                target.viewport, target.scissor, self.ctx.wireframe = saved

    def touches(self, draw_data: imgui.ImDrawData, box) -> bool:
        """Whether any command of `draw_data` draws a pixel inside `box` (x, y, w, h; GL pixels)."""
        fb_height = int(draw_data.display_size.y * draw_data.framebuffer_scale.y)
        for draw_list in draw_data.cmd_lists:
            for cmd in draw_list.cmd_buffer:
                scissor = intersect(self._scissor_box(cmd.clip_rect, draw_data, fb_height), box)
                # A window's first command is clipped to the whole display: its triangles tell.
                if scissor is not None and triangles_touch(draw_list, cmd, draw_data, fb_height, scissor):
                    return True
        return False

    def picture_boxes(self, draw_data: imgui.ImDrawData) -> list[tuple[int, int, int, int]]:
        """GL boxes of the commands that sample a registered texture (the World
        view's, the Sweep window's, the lab's heat map, the formula): their
        pixels can change while the draw data stays byte for byte the same."""
        fb_height = int(draw_data.display_size.y * draw_data.framebuffer_scale.y)
        boxes = []
        for draw_list in draw_data.cmd_lists:
            for cmd in draw_list.cmd_buffer:
                if cmd.get_tex_id() in self._own or cmd.elem_count == 0:
                    continue
                box = intersect(drawn_box(draw_list, cmd, draw_data, fb_height),
                                self._scissor_box(cmd.clip_rect, draw_data, fb_height))
                boxes += [box] if box is not None else []
        return boxes

    @staticmethod
    def _scissor_of(framebuffer: moderngl.Framebuffer):
        """The framebuffer's scissor box, or None when the scissor test is off.

        moderngl reports a disabled scissor as the full framebuffer; restoring
        that tuple would switch the test on with a box that a resize makes stale.
        """
        box = framebuffer.scissor
        return None if box == (0, 0, *framebuffer.size) else box

    def _set_draw_state(self, target, draw_data, fb_width: int, fb_height: int) -> None:
        self.ctx.wireframe = False
        self.ctx.blend_equation = moderngl.FUNC_ADD
        self.ctx.blend_func = moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA
        target.viewport = (0, 0, fb_width, fb_height)
        projection = orthographic_projection(draw_data.display_pos, draw_data.display_size)
        self._program["projection"].write(np.array(projection, dtype="f4"))

    def _upload(self, buffer: moderngl.Buffer, data: ctypes.Array) -> None:
        """Write ``data`` at the start of ``buffer``, growing the buffer if needed."""
        if ctypes.sizeof(data) > buffer.size:
            buffer.orphan(2 * ctypes.sizeof(data))
        buffer.write(data)

    def _draw_list(self, draw_list: imgui.ImDrawList, draw_data: imgui.ImDrawData, fb_height: int,
                   clip_to=None) -> None:
        commands = []
        for cmd in draw_list.cmd_buffer:
            scissor = intersect(self._scissor_box(cmd.clip_rect, draw_data, fb_height), clip_to)
            if clip_to is not None and scissor is not None:
                scissor = intersect(drawn_box(draw_list, cmd, draw_data, fb_height), scissor)
            if scissor is not None:
                commands.append((scissor, cmd.get_tex_id(), cmd.elem_count, cmd.idx_offset))
        if not commands:  # nothing of this list shows: not even uploaded
            return
        vtx, idx = draw_list.vtx_buffer, draw_list.idx_buffer
        self._upload(self._vertices, _native_bytes(vtx.data_address(), vtx.size() * imgui.VERTEX_SIZE))
        self._upload(self._indices, _native_bytes(idx.data_address(), idx.size() * imgui.INDEX_SIZE))
        bound = None
        for scissor, texture, count, first in commands:
            self.ctx.scissor = scissor
            if texture != bound:  # almost every command samples the font atlas
                self._textures[texture].use(0)
                bound = texture
            # vtx_offset stays 0: this renderer does not set RendererHasVtxOffset.
            self._vao.render(moderngl.TRIANGLES, vertices=count, first=first)

    @staticmethod
    def _scissor_box(clip_rect, draw_data, fb_height: int):
        """GL scissor (x, y, w, h) with y up for an ImGui clip rect, or None when empty."""
        offset, scale = draw_data.display_pos, draw_data.framebuffer_scale
        x0, y0 = (clip_rect.x - offset.x) * scale.x, (clip_rect.y - offset.y) * scale.y
        x1, y1 = (clip_rect.z - offset.x) * scale.x, (clip_rect.w - offset.y) * scale.y
        if x1 <= x0 or y1 <= y0:
            return None
        return int(x0), int(fb_height - y1), int(x1 - x0), int(y1 - y0)

    # -- teardown -------------------------------------------------------------

    def release(self) -> None:
        """Release GL objects and hand ImGui's textures back as destroyed."""
        for tex in imgui.get_platform_io().textures:
            if tex.status != _Status.destroyed:
                self._destroy_texture(tex)
        imgui.get_io().backend_flags &= ~imgui.BackendFlags_.renderer_has_textures
        for obj in (self._vao, self._vertices, self._indices, self._program):
            obj.release()
