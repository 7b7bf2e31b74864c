"""Curved point-normal (PN) triangles (Vlachos, Peters, Boyd and Mitchell
2001), evaluated on a finer lattice: each triangle becomes `segments`**2.

A triangle's cubic Bézier patch has its corners at the vertices and its edge
control points on the tangent planes of the vertex normals, so the surface
bulges toward what the normals describe; its normals are the paper's
quadratic patch. Midpoint subdivision with interpolated normals would only
reproduce Phong shading; this moves toward the smooth surface.

Shared edges stay shared: every point on an edge is computed once, from the
edge's two positions and normals taken in one canonical order, and used by
every face on it, so a watertight mesh stays watertight bit for bit. Where
the faces on an edge disagree about its normals (a hard edge, a normal seam)
the edge is kept straight on all of them instead, which no crack can open.
"""
from __future__ import annotations

import numpy as np

from .model import MeshData
from .normals import unit_normals
from .vectors import dot
from .weld import weld_exact

# Coordinates beyond this range are rescaled by a power of two (exact) so
# that squared edge lengths neither overflow nor underflow.
_PLAIN_RANGE = (1e-100, 1e100)


def pn_refine(data: MeshData, segments: int) -> MeshData:
    """The PN surface of `data`, each triangle split into segments**2."""
    if segments < 1:
        raise ValueError(f"segments must be at least 1, got {segments}")
    scale = _power_of_two_scale(data.positions)
    positions, normals, faces = data.positions * scale, data.normals, data.faces
    ids = data.position_ids if data.position_ids is not None else weld_exact(data.positions)[0]
    edges = _Edges(positions, normals, faces, ids)
    lattice = _Lattice(segments)
    edge_points, edge_normals = edges.samples(lattice.edge_t)
    inner_points, inner_normals = _face_interiors(positions, normals, faces, edges, lattice)
    out_positions = np.concatenate([positions, edge_points, inner_points]) / scale
    out_positions[:positions.shape[0]] = data.positions   # the corners exactly as given
    out_normals = np.concatenate([normals, edge_normals, inner_normals])
    out_faces = lattice.triangles(faces, edges, positions.shape[0])
    return MeshData(out_positions, out_normals, out_faces, data.normals_from_file,
                    f"{data.name} (PN x{segments * segments})")


def _power_of_two_scale(positions: np.ndarray) -> float:
    largest = float(np.abs(positions).max()) if positions.size else 0.0
    if largest and not _PLAIN_RANGE[0] < largest < _PLAIN_RANGE[1]:
        return float(np.ldexp(1.0, -int(np.frexp(largest)[1])))
    return 1.0


class _Edges:
    """The mesh's edges twice over: by vertex pair (what a face's corners
    share: normals along the edge) and by position pair (what faces meeting
    at a seam share: positions along the edge, curved only where smooth)."""

    def __init__(self, positions, normals, faces, ids):
        count = int(ids.max()) + 1 if ids.size else 0
        start, end = faces, np.roll(faces, -1, axis=1)            # face edge e runs corner e -> e+1
        low, high = np.minimum(start, end), np.maximum(start, end)
        vertex_key = low * np.int64(positions.shape[0]) + high
        unique_key, self.of_face_edge = np.unique(vertex_key.reshape(-1), return_inverse=True)
        self.of_face_edge = self.of_face_edge.reshape(faces.shape)
        self.face_runs_low_to_high = start < end                  # along the vertex edge's own order
        self.low = unique_key // positions.shape[0]
        self.high = unique_key % positions.shape[0]
        self.count = unique_key.shape[0]
        # The same edge by position, in order of position id.
        self.flipped = ids[self.low] > ids[self.high]             # vertex order against position order
        first = np.where(self.flipped, self.high, self.low)
        second = np.where(self.flipped, self.low, self.high)
        place_key = ids[first].astype(np.int64) * max(count, 1) + ids[second]
        self.place_first, self.place, self.place_count = _unique_with_first(place_key)
        self._place_curves(positions, normals, first, second)
        self.low_normals, self.high_normals = normals[self.low], normals[self.high]
        self.mid_normal = _mid_normals(positions, normals, self.low, self.high)

    def _place_curves(self, positions, normals, first, second):
        """Per position edge: its cubic's inner control points (thirds where straight)."""
        n0, n1 = normals[first], normals[second]
        representative = self.place_first                          # one vertex edge per position edge
        smooth = np.ones(self.place_count, bool)
        disagree = np.any(n0 != n0[representative][self.place], axis=1) | \
            np.any(n1 != n1[representative][self.place], axis=1)
        smooth[self.place[disagree]] = False
        p0, p1 = positions[first[representative]], positions[second[representative]]
        n0, n1 = n0[representative], n1[representative]
        d = p1 - p0
        w0 = np.where(smooth, dot(d, n0), 0.0)[:, None]
        w1 = np.where(smooth, -dot(d, n1), 0.0)[:, None]
        self.curve = np.stack([p0, (2 * p0 + p1 - w0 * n0) / 3, (2 * p1 + p0 - w1 * n1) / 3, p1], axis=1)

    def samples(self, t: np.ndarray):
        """Positions and unit normals at parameters t (0 < t < 1) of every vertex edge, low to high."""
        along_place = np.einsum("sk,gkc->gsc", _cubic_basis(t), self.curve)
        points = along_place[self.place]
        points[self.flipped] = points[self.flipped, ::-1]
        basis = _quadratic_basis(t)
        ends = np.stack([self.low_normals, self.mid_normal, self.high_normals], axis=1)
        normals = np.einsum("sk,ekc->esc", basis, ends)
        return points.reshape(-1, 3), unit_normals(normals.reshape(-1, 3))

    def face_control_points(self, face_edge: int):
        """(near the edge's start, near its end) control points of every face's edge `face_edge`."""
        edge = self.of_face_edge[:, face_edge]
        place_along = self.face_runs_low_to_high[:, face_edge] != self.flipped[edge]
        curve = self.curve[self.place[edge]]
        near_start = np.where(place_along[:, None], curve[:, 1], curve[:, 2])
        near_end = np.where(place_along[:, None], curve[:, 2], curve[:, 1])
        return near_start, near_end


def _unique_with_first(key: np.ndarray):
    unique_key, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    return first, inverse, unique_key.shape[0]


def _mid_normals(positions, normals, low, high) -> np.ndarray:
    """The quadratic normal patch's edge coefficient: n0 + n1 reflected in the
    plane across the edge, so an inflected edge gets a middle normal (unit or 0)."""
    d = positions[high] - positions[low]
    total = normals[low] + normals[high]
    length2 = dot(d, d)
    v = np.divide(2.0 * dot(d, total), length2, out=np.zeros_like(length2), where=length2 > 0)
    return unit_normals(total - v[:, None] * d)


def _cubic_basis(t: np.ndarray) -> np.ndarray:
    s = 1.0 - t
    return np.stack([s ** 3, 3 * s * s * t, 3 * s * t * t, t ** 3], axis=-1)


def _quadratic_basis(t: np.ndarray) -> np.ndarray:
    s = 1.0 - t
    return np.stack([s * s, 2 * s * t, t * t], axis=-1)


class _Lattice:
    """Points (j, k) of a triangle split `n` ways, weights (n-j-k, j, k)/n for
    corners (A, B, C); A = (0, 0), B = (1, 0), C = (0, 1) runs counter-clockwise."""

    def __init__(self, n: int):
        self.n = n
        j, k = np.array([(j, k) for k in range(n + 1) for j in range(n + 1 - k)]).T
        self.j, self.k, self.i = j, k, n - j - k
        self.index = {(int(a), int(b)): m for m, (a, b) in enumerate(zip(j, k))}
        self.edge_t = np.arange(1, n) / n
        self.inner = np.flatnonzero((self.i > 0) & (j > 0) & (k > 0))

    def inner_weights(self) -> np.ndarray:
        """(inner points, 3) barycentric weights of A, B, C."""
        return np.stack([self.i, self.j, self.k], axis=1)[self.inner] / self.n

    def small_triangles(self) -> np.ndarray:
        """(n**2, 3) lattice indices, counter-clockwise like (A, B, C)."""
        up = [(self.index[j, k], self.index[j + 1, k], self.index[j, k + 1])
              for k in range(self.n) for j in range(self.n - k)]
        down = [(self.index[j + 1, k], self.index[j + 1, k + 1], self.index[j, k + 1])
                for k in range(self.n - 1) for j in range(self.n - 1 - k)]
        return np.array(up + down, np.int64).reshape(-1, 3)

    def edge_points(self, face_edge: int) -> np.ndarray:
        """Lattice indices on face edge AB, BC or CA (0, 1, 2), from its start to its end."""
        steps = range(1, self.n)
        along = {0: [(s, 0) for s in steps], 1: [(self.n - s, s) for s in steps],
                 2: [(0, self.n - s) for s in steps]}[face_edge]
        return np.array([self.index[p] for p in along], np.int64)

    def triangles(self, faces: np.ndarray, edges: _Edges, corner_count: int) -> np.ndarray:
        """The refined faces, indexing [corners, edge points, inner points]."""
        n, face_count = self.n, faces.shape[0]
        ids = np.empty((face_count, len(self.j)), np.int64)
        for corner, point in enumerate((self.index[0, 0], self.index[n, 0], self.index[0, n])):
            ids[:, point] = faces[:, corner]
        step = np.arange(n - 1)
        for face_edge in range(3):
            runs = edges.face_runs_low_to_high[:, face_edge][:, None]
            sample = np.where(runs, step, n - 2 - step)           # samples are stored low to high
            first = corner_count + edges.of_face_edge[:, face_edge][:, None] * (n - 1)
            ids[:, self.edge_points(face_edge)] = first + sample
        inner_first = corner_count + edges.count * (n - 1)
        ids[:, self.inner] = inner_first + np.arange(face_count)[:, None] * len(self.inner) + \
            np.arange(len(self.inner))
        return np.take_along_axis(ids, np.broadcast_to(self.small_triangles().reshape(1, -1),
                                                        (face_count, 3 * n * n)), axis=1).reshape(-1, 3)


def _face_interiors(positions, normals, faces, edges: _Edges, lattice: _Lattice):
    """Positions and unit normals of every face's inner lattice points."""
    if len(lattice.inner) == 0:
        return np.zeros((0, 3)), np.zeros((0, 3))
    corners = positions[faces]                                    # (F, 3, 3)
    near = [edges.face_control_points(e) for e in range(3)]
    # Ten control points: A, B, C, then AB near A, AB near B, BC near B, BC near C, CA near C, CA near A.
    edge_points = [p for pair in near for p in pair]
    mean_edge = sum(edge_points) / 6.0
    centre = mean_edge + (mean_edge - corners.mean(axis=1)) / 2.0
    control = np.stack([corners[:, 0], corners[:, 1], corners[:, 2], *edge_points, centre], axis=1)
    a, b, c = lattice.inner_weights().T
    cubic = np.stack([a ** 3, b ** 3, c ** 3, 3 * a * a * b, 3 * a * b * b, 3 * b * b * c,
                      3 * b * c * c, 3 * c * c * a, 3 * c * a * a, 6 * a * b * c], axis=1)
    points = np.einsum("lk,fkc->flc", cubic, control)
    middles = edges.mid_normal[edges.of_face_edge]                # (F, 3 edges, 3)
    normal_control = np.concatenate([normals[faces], middles], axis=1)
    quadratic = np.stack([a * a, b * b, c * c, 2 * a * b, 2 * b * c, 2 * c * a], axis=1)
    inner_normals = np.einsum("lk,fkc->flc", quadratic, normal_control)
    return points.reshape(-1, 3), unit_normals(inner_normals.reshape(-1, 3))
