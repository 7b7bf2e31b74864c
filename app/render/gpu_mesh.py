"""A prepared mesh on the GPU: positions, normals and indices, uploaded once."""
from __future__ import annotations

import moderngl
import numpy as np

from app.mesh.model import PreparedMesh


class GpuMesh:
    """Separate position and normal buffers, so a variant that reads no normals
    (flat) binds only positions."""

    def __init__(self, ctx: moderngl.Context, mesh: PreparedMesh):
        self.mesh = mesh
        self.positions = ctx.buffer(np.ascontiguousarray(mesh.positions, dtype=np.float32))
        self.normals = ctx.buffer(np.ascontiguousarray(mesh.normals, dtype=np.float32))
        self.indices = ctx.buffer(np.ascontiguousarray(mesh.faces, dtype=np.uint32))
        self._arrays: dict[int, moderngl.VertexArray] = {}

    def vertex_array(self, ctx: moderngl.Context, program: moderngl.Program) -> moderngl.VertexArray:
        """The VAO binding this mesh to `program` (made once per program)."""
        vao = self._arrays.get(program.glo)
        if vao is None:
            content = [(self.positions, "3f", "in_position")]
            if "in_normal" in program:
                content.append((self.normals, "3f", "in_normal"))
            vao = ctx.vertex_array(program, content, self.indices, index_element_size=4)
            self._arrays[program.glo] = vao
        return vao

    def release(self) -> None:
        for vao in self._arrays.values():
            vao.release()
        for buffer in (self.positions, self.normals, self.indices):
            buffer.release()
