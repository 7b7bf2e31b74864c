"""The order a mesh's vertices and triangles are sent to the GPU in.

Mesa's llvmpipe shades vertices on one CPU thread, caching the shaded ones for
a short stretch of the index buffer; a file's (or the icosphere's) triangle
order can defeat that cache completely: every corner shaded anew, three times
per triangle. `cache_order` reorders the triangles so that neighbours follow
each other, and the vertices in the order the triangles first use them, which
halves the frame of a 328k-triangle mesh. Two ways, the first available:

- meshoptimizer (the optional extra `lighting-explorer[fast]`, built from
  source): its FIFO optimiser for a 16-entry cache (the same frame as its
  LRU-model optimiser, in half the time);
- numpy alone (`curve_order`): the vertices along a Morton (Z-order) curve,
  each triangle drawn at its first corner on it. On icosphere:6, vertex
  shader runs per triangle for a 16-entry FIFO cache: 3.0 in the file's
  order, 0.79 along the curve, 0.62 with meshoptimizer
  (tests/render/test_draw_order.py measures them).

Every triangle keeps its own corners in their order (winding, the flat
shader's face normal, interpolation all unchanged): the picture is the same,
since the depth test keeps the nearest fragment whichever triangle comes
first. Only fragments of two triangles at exactly the same depth could
resolve differently; the z-buffer then keeps the first drawn. That happens
at coincident faces, and on a silhouette where a front and a back face meet
(an open mesh drawn two-sided): there a pixel by the shared edge may go to
either. Measured on the teapot, 3 views at 6 viewport offsets, 900x756:
meshoptimizer's order changed no pixel against the file's, the curve order
8 (of 12 million), each on the silhouette.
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


def cache_order(faces: np.ndarray, positions: np.ndarray) -> DrawOrder:
    """Triangles reordered for the post-transform vertex cache, vertices in
    the order the triangles first use them: meshoptimizer's order where it is
    installed, else the curve order (see the module docstring)."""
    try:
        import meshoptimizer  # noqa: F401  (only here: file_order needs none of it)
    except ImportError:
        return curve_order(faces, positions)
    return meshoptimizer_order(faces, positions.shape[0])


def meshoptimizer_order(faces: np.ndarray, vertex_count: int) -> DrawOrder:
    """meshoptimizer's FIFO vertex-cache order and its first-use vertex remap."""
    import meshoptimizer

    flat = np.ascontiguousarray(faces, dtype=np.uint32).reshape(-1)
    optimised = np.empty_like(flat)
    meshoptimizer.optimize_vertex_cache_fifo(optimised, flat, flat.shape[0], vertex_count, CACHE_SIZE)
    new_index = np.empty(vertex_count, np.uint32)
    used = meshoptimizer.optimize_vertex_fetch_remap(new_index, optimised, flat.shape[0], vertex_count)
    kept = np.flatnonzero(new_index != _UNUSED)  # prepare() leaves none unused; others may
    vertices = np.empty(used, np.int64)
    vertices[new_index[kept]] = kept
    return DrawOrder(new_index[optimised].astype(index_dtype(used)), vertices)


def curve_order(faces: np.ndarray, positions: np.ndarray) -> DrawOrder:
    """The vertices along a Morton curve through their positions, each
    triangle drawn at its first corner on that curve (a fan around each
    vertex in turn: near in space, near in the buffer, so they share shaded
    corners; a fan keeps its triangles in the file's order), then the
    vertices renumbered in first-use order. numpy only."""
    faces = np.asarray(faces, dtype=np.int64)
    rank = np.empty(positions.shape[0], np.int64)
    rank[np.argsort(morton_keys(positions), kind="stable")] = np.arange(positions.shape[0])
    ordered = faces[np.argsort(rank[faces].min(axis=1), kind="stable")].reshape(-1)
    used, first = np.unique(ordered, return_index=True)
    vertices = used[np.argsort(first, kind="stable")]  # each used vertex, in the order first met
    new_index = np.empty(positions.shape[0], np.int64)
    new_index[vertices] = np.arange(vertices.shape[0])
    return DrawOrder(new_index[ordered].astype(index_dtype(vertices.shape[0])), vertices)


MORTON_BITS = 10  # per axis: a 1024³ grid


def morton_keys(points: np.ndarray) -> np.ndarray:
    """Each point's Morton code: its grid cell's x, y, z bits interleaved, on
    one grid (the same step on every axis) over the points' bounding box."""
    low = points.min(axis=0)
    span = float((points.max(axis=0) - low).max()) or 1.0
    cells = np.minimum((points - low) * ((1 << MORTON_BITS) / span), (1 << MORTON_BITS) - 1).astype(np.uint64)
    return _spread(cells[:, 0]) | _spread(cells[:, 1]) << np.uint64(1) | _spread(cells[:, 2]) << np.uint64(2)


def _spread(bits: np.ndarray) -> np.ndarray:
    """The low 10 bits of each value, two zero bits put after each."""
    spread = np.zeros_like(bits)
    for bit in range(MORTON_BITS):
        spread |= ((bits >> np.uint64(bit)) & np.uint64(1)) << np.uint64(3 * bit)
    return spread
