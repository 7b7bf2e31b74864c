"""The order a mesh's vertices and triangles are sent to the GPU in.

Mesa's llvmpipe shades vertices on one CPU thread, caching the shaded ones for
a short stretch of the index buffer; a file's (or the icosphere's) triangle
order can defeat that cache completely: every corner shaded anew, three times
per triangle. `cache_order` reorders the triangles for a 16-entry FIFO vertex
cache (meshoptimizer's fast variant: the same frame as its LRU-model
optimiser, in half the time) and the vertices in the order the triangles
first use them, which halves the frame of a 328k-triangle mesh. Every triangle keeps its own
corners in their order (winding, the flat shader's face normal, interpolation
all unchanged): the picture is the same, since the depth test keeps the
nearest fragment whichever triangle comes first. Only fragments of two
triangles at exactly the same depth (coincident faces) could resolve
differently; the z-buffer then keeps the first drawn.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# 16-bit indices up to this vertex count: 0xFFFF stays free, the fixed
# primitive-restart index of a 16-bit index buffer.
MAX_SHORT_INDEX_VERTICES = 0xFFFF
CACHE_SIZE = 16  # vertices the FIFO model holds
_UNUSED = np.uint32(0xFFFFFFFF)  # meshoptimizer's remap entry for a vertex no triangle uses


@dataclass(frozen=True)
class DrawOrder:
    """indices: flat triangle indices into the reordered vertices, uint16
    where every index fits, else uint32. vertices: (V,) the mesh vertex each
    GPU vertex is, so that GPU attributes are ``mesh_attribute[vertices]``."""
    indices: np.ndarray
    vertices: np.ndarray | None  # None: the mesh's own vertex order

    @property
    def element_size(self) -> int:
        return self.indices.dtype.itemsize

    def gpu_attribute(self, values: np.ndarray) -> np.ndarray:
        """A per-vertex float64 attribute as float32 in this order."""
        if self.vertices is not None:
            values = values[self.vertices]
        return np.ascontiguousarray(values, dtype=np.float32)


def index_dtype(vertex_count: int) -> type:
    return np.uint16 if vertex_count <= MAX_SHORT_INDEX_VERTICES else np.uint32


def file_order(faces: np.ndarray, vertex_count: int) -> DrawOrder:
    """The mesh as it is: its triangle and vertex order."""
    indices = np.ascontiguousarray(faces, dtype=index_dtype(vertex_count)).reshape(-1)
    return DrawOrder(indices, None)


def cache_order(faces: np.ndarray, vertex_count: int) -> DrawOrder:
    """Triangles reordered for the post-transform vertex cache, vertices in
    the order the triangles first use them (see the module docstring)."""
    import meshoptimizer  # only here: file_order needs none of it

    flat = np.ascontiguousarray(faces, dtype=np.uint32).reshape(-1)
    optimised = np.empty_like(flat)
    meshoptimizer.optimize_vertex_cache_fifo(optimised, flat, flat.shape[0], vertex_count, CACHE_SIZE)
    new_index = np.empty(vertex_count, np.uint32)
    used = meshoptimizer.optimize_vertex_fetch_remap(new_index, optimised, flat.shape[0], vertex_count)
    kept = np.flatnonzero(new_index != _UNUSED)  # prepare() leaves none unused; others may
    vertices = np.empty(used, np.int64)
    vertices[new_index[kept]] = kept
    return DrawOrder(new_index[optimised].astype(index_dtype(used)), vertices)
