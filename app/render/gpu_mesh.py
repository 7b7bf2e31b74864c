"""A prepared mesh on the GPU: positions, normals and indices."""
from __future__ import annotations

import moderngl

from app.mesh.model import PreparedMesh
from app.render.draw_order import DrawOrder, cache_order, file_order

# Reordering for the vertex cache costs about 0.2 s for 1.3M triangles and
# saves about 70 ms a frame: a mesh drawn once (`render` of one image) keeps
# the file's order, one drawn again is reordered before that second draw.
REORDER_AT_DRAW = 2


class GpuMesh:
    """Separate position and normal buffers, so a variant that reads no normals
    (flat) binds only positions. The CPU-side mesh is never reordered: only
    the GPU copy's vertex and triangle order change (see draw_order)."""

    def __init__(self, ctx: moderngl.Context, mesh: PreparedMesh):
        self.ctx, self.mesh = ctx, mesh
        self.auto_reorder = True  # benchmarks turn it off to time one layout
        self.draw_count = 0
        self._arrays: dict[int, moderngl.VertexArray] = {}
        self._buffers: tuple[moderngl.Buffer, ...] = ()
        self._levels: dict = {}  # app.mesh.levels.Level -> its GpuMesh
        self.relayout(file_order(mesh.faces, mesh.positions.shape[0]))

    def relayout(self, order: DrawOrder) -> None:
        """Upload the mesh anew in `order` (the VAOs are remade as needed)."""
        self._release_buffers()
        self.order = order
        self.positions = self.ctx.buffer(order.gpu_attribute(self.mesh.positions))
        self.normals = self.ctx.buffer(order.gpu_attribute(self.mesh.normals))
        self.indices = self.ctx.buffer(order.indices)
        self._buffers = (self.positions, self.normals, self.indices)

    def draw(self, program: moderngl.Program) -> None:
        """Draw every triangle with `program` (its uniforms already set)."""
        self.draw_count += 1
        if self.auto_reorder and self.draw_count == REORDER_AT_DRAW:
            self.relayout(cache_order(self.mesh.faces, self.mesh.positions))
        self.vertex_array(program).render(moderngl.TRIANGLES)

    def level(self, level) -> "GpuMesh":
        """A level of detail of this mesh on the GPU, uploaded on first use in
        the vertex-cache order at once (a level is there to be drawn often)."""
        held = self._levels.get(level)
        if held is None:
            held = self._levels[level] = GpuMesh(self.ctx, level.mesh)
            held.relayout(cache_order(level.mesh.faces, level.mesh.positions))
            held.auto_reorder = False
        return held

    def vertex_array(self, program: moderngl.Program) -> moderngl.VertexArray:
        """The VAO binding this mesh to `program` (made once per program and layout)."""
        vao = self._arrays.get(program.glo)
        if vao is None:
            content = [(self.positions, "3f", "in_position")]
            if "in_normal" in program:
                content.append((self.normals, "3f", "in_normal"))
            vao = self.ctx.vertex_array(program, content, self.indices,
                                        index_element_size=self.order.element_size)
            self._arrays[program.glo] = vao
        return vao

    def _release_buffers(self) -> None:
        for vao in self._arrays.values():
            vao.release()
        self._arrays.clear()
        for buffer in self._buffers:
            buffer.release()
        self._buffers = ()

    def release(self) -> None:
        self._release_buffers()
        for held in self._levels.values():
            held.release()
        self._levels.clear()
