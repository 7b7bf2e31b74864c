"""Closest points on a mesh near a known vertex, vectorised in float64.

Levels of detail measure how far each vertex of one mesh lies from the other
mesh's surface, and what normal that surface has there. A full search over
millions of triangles is out of reach in numpy; the triangles around a vertex
known to be near (the one a vertex was collapsed into, or a collapsed
vertex's nearest survivor) hold the closest point in all but odd cases, and
a point found there is an upper bound on the true distance.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Rings:
    """Each vertex's incident triangles, as CSR: triangles[start[v]:start[v+1]]."""
    start: np.ndarray
    triangles: np.ndarray

    @classmethod
    def of(cls, faces: np.ndarray, vertex_count: int) -> "Rings":
        corners = faces.reshape(-1)
        order = np.argsort(corners, kind="stable")
        counts = np.bincount(corners, minlength=vertex_count)
        start = np.concatenate([[0], np.cumsum(counts)])
        return cls(start, order // 3)


WALK_STEPS = 4  # rings visited beyond the first: enough for a survivor a few rings away


def closest_on_rings(points: np.ndarray, near: np.ndarray, positions: np.ndarray, normals: np.ndarray,
                     faces: np.ndarray, rings: Rings) -> tuple[np.ndarray, np.ndarray]:
    """For each point, the closest point found on the triangles around vertex
    near[i] of the mesh, walking on to the ring of the found point's nearest
    corner while that finds a closer one: (distance (P,), interpolated unit
    normal (P, 3))."""
    best = np.full(points.shape[0], np.inf)
    best_normal = np.zeros_like(points)
    near = np.asarray(near, np.int64).copy()
    todo = np.arange(points.shape[0])
    for _ in range(1 + WALK_STEPS):
        improved, next_near = _search_rings(points, todo, near, positions, normals, faces, rings, best, best_normal)
        moved = improved & (next_near != near[todo])
        near[todo] = next_near
        todo = todo[moved]
        if todo.size == 0:
            break
    length = np.linalg.norm(best_normal, axis=1, keepdims=True)
    return best, np.divide(best_normal, length, out=np.zeros_like(best_normal), where=length > 0)


def _search_rings(points, todo, near, positions, normals, faces, rings, best, best_normal):
    """One ring per point in `todo`; updates best and best_normal in place.
    (whether each point found a closer point, the corner nearest to it)."""
    start = rings.start[near[todo]]
    degree = rings.start[near[todo] + 1] - start
    improved = np.zeros(todo.size, bool)
    next_near = near[todo].copy()
    for k in range(int(degree.max(initial=0))):
        sub = np.flatnonzero(degree > k)
        who = todo[sub]
        tri = faces[rings.triangles[start[sub] + k]]
        weights = _closest_weights(points[who], positions[tri[:, 0]], positions[tri[:, 1]], positions[tri[:, 2]])
        on = np.einsum("pk,pkj->pj", weights, positions[tri])
        distance = np.linalg.norm(points[who] - on, axis=1)
        better = distance < best[who] * (1 - 1e-12)
        chosen = who[better]
        best[chosen] = distance[better]
        best_normal[chosen] = np.einsum("pk,pkj->pj", weights[better], normals[tri[better]])
        improved[sub[better]] = True
        next_near[sub[better]] = tri[better, np.argmax(weights[better], axis=1)]
    return improved, next_near


def _closest_weights(p, a, b, c) -> np.ndarray:
    """Barycentric weights (P, 3) of the closest point to p on triangle abc
    (Ericson, Real-Time Collision Detection 5.1.5, one region at a time)."""
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = _dot(ab, ap), _dot(ac, ap)
    bp = p - b
    d3, d4 = _dot(ab, bp), _dot(ac, bp)
    cp = p - c
    d5, d6 = _dot(ab, cp), _dot(ac, cp)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = va + vb + vc
        v, w = vb / denom, vc / denom  # inside the face
        weights = np.stack([1 - v - w, v, w], axis=1)
        t_ab = d1 / (d1 - d3)
        t_ac = d2 / (d2 - d6)
        t_bc = (d4 - d3) / ((d4 - d3) + (d5 - d6))
    regions = [  # later entries win: vertex regions last, as Ericson tests them first
        ((vc <= 0) & (d1 >= 0) & (d3 <= 0), np.stack([1 - t_ab, t_ab, 0 * t_ab], 1)),
        ((vb <= 0) & (d2 >= 0) & (d6 <= 0), np.stack([1 - t_ac, 0 * t_ac, t_ac], 1)),
        ((va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0), np.stack([0 * t_bc, 1 - t_bc, t_bc], 1)),
        ((d1 <= 0) & (d2 <= 0), _corner(p.shape[0], 0)),
        ((d3 >= 0) & (d4 <= d3), _corner(p.shape[0], 1)),
        ((d6 >= 0) & (d5 <= d6), _corner(p.shape[0], 2)),
    ]
    for mask, value in regions:
        weights[mask] = value[mask]
    # A degenerate triangle (zero area) leaves NaN: its first corner instead.
    bad = ~np.isfinite(weights).all(axis=1)
    weights[bad] = _corner(int(bad.sum()), 0)
    return weights


def _corner(count: int, k: int) -> np.ndarray:
    out = np.zeros((count, 3))
    out[:, k] = 1.0
    return out


def _dot(x, y) -> np.ndarray:
    return np.einsum("ij,ij->i", x, y)
