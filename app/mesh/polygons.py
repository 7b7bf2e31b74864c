"""Polygons to triangles that exactly cover them.

A convex polygon is a fan from its first corner (what the OBJ spec and every
reader expect), and so is any polygon that corner sees whole (no fan
triangle turns over). Other concave ones are ear-clipped in their best-fit
plane: a fan from a corner that cannot see the whole polygon would add
triangles outside it and cover part of it twice.

A clearly non-planar polygon (the shared polygonfaces.obj lifts one corner
of a square by half its side) has no exact cover at all: its projection onto
the best-fit plane folds over itself. It is split as a fan, the reading of
the tools that write such files and of every common reader.
"""
from __future__ import annotations

import numpy as np

from .vectors import cross, dot, length

# Fan triangles turned this little against the polygon's normal (relative to
# their size) are rounding, not concavity: nearly collinear corners stay a fan.
_TURN_TOLERANCE = 1e-12
# A corner farther than this from the polygon's plane (relative to the
# polygon's size) makes the polygon non-planar.
_PLANAR_TOLERANCE = 1e-3


def triangulate(positions: np.ndarray, corner_vertex: np.ndarray, sizes: np.ndarray) -> np.ndarray:
    """Triangles of polygons given corner by corner, faces in file order.

    positions: (V, 3); corner_vertex: (C,) the vertex of every corner,
    polygons concatenated; sizes: (F,) corners per polygon (each >= 3).
    Returns (sum(sizes - 2), 3) int64 indices into the corners, keeping each
    polygon's orientation.
    """
    if np.all(sizes == 3):
        return np.arange(3 * sizes.shape[0], dtype=np.int64).reshape(-1, 3)
    first_corner = np.cumsum(sizes) - sizes
    first_triangle = np.cumsum(sizes - 2) - (sizes - 2)
    triangles = np.empty((int((sizes - 2).sum()), 3), np.int64)
    for size in np.unique(sizes):
        polygons = np.flatnonzero(sizes == size)
        # A step of polygons at a time: the corners' points and the fans'
        # normals are (m, k, 3) float64 each, many times the file's bytes.
        step = max(1, _CHUNK_CORNERS // int(size))
        for start in range(0, polygons.shape[0], step):
            some = polygons[start:start + step]
            corners = first_corner[some, None] + np.arange(size)
            rows = first_triangle[some, None] + np.arange(size - 2)
            triangles[rows] = _triangulate_same_size(positions, corner_vertex, corners)
    return triangles


# Corners triangulated per step (see triangulate).
_CHUNK_CORNERS = 1 << 14


def _triangulate_same_size(positions: np.ndarray, corner_vertex: np.ndarray,
                           corners: np.ndarray) -> np.ndarray:
    """(m, k-2, 3) triangles for m polygons of k corners each."""
    size = corners.shape[1]
    fans = np.stack([
        np.repeat(corners[:, :1], size - 2, axis=1), corners[:, 1:-1], corners[:, 2:],
    ], axis=-1)
    if size == 3:
        return fans
    polygons = positions[corner_vertex[corners]]
    for m in np.flatnonzero(~_fan_is_exact(polygons)):
        order = ear_clip(polygons[m])
        fans[m] = corners[m][order]
    return fans


def newell_normal(polygons: np.ndarray) -> np.ndarray:
    """(m, 3) normals of (m, k, 3) polygons, twice their vector area (Newell).

    It is the sum of the fan triangles' normals, whatever the polygon's shape.
    """
    return _fan_normals(polygons).sum(axis=1)


def _fan_normals(polygons: np.ndarray) -> np.ndarray:
    """(m, k-2, 3) normals (twice the area) of the triangles fanning from corner 0."""
    spokes = polygons[:, 1:] - polygons[:, :1]
    return cross(spokes[:, :-1], spokes[:, 1:])


def _fan_is_exact(polygons: np.ndarray) -> np.ndarray:
    """Whether the fan from corner 0 covers each polygon exactly.

    It does when no fan triangle turns against the polygon's normal (the
    polygon is convex, or star-shaped around corner 0), and, by convention,
    for clearly non-planar polygons, which nothing covers exactly.
    """
    fan = _fan_normals(polygons)
    normal = fan.sum(axis=1)
    normal_length = length(normal)
    agree = dot(fan, normal[:, None, :])
    against = agree < -_TURN_TOLERANCE * length(fan) * normal_length[:, None]
    return ~np.any(against, axis=1) | ~_is_planar(polygons, normal, normal_length)


def _is_planar(polygons: np.ndarray, normal: np.ndarray, normal_length: np.ndarray) -> np.ndarray:
    """Whether each polygon's corners lie close to the plane through corner 0."""
    spokes = polygons[:, 1:] - polygons[:, :1]
    unit = np.divide(normal, normal_length[:, None], out=np.zeros_like(normal),
                     where=normal_length[:, None] > 0)
    height = np.abs(dot(spokes, unit[:, None, :])).max(axis=1)
    size = length(spokes).max(axis=1)
    return height <= _PLANAR_TOLERANCE * size


def ear_clip(polygon: np.ndarray) -> np.ndarray:
    """(k-2, 3) corner indices covering one simple polygon (k, 3) exactly."""
    flat = _plane_coordinates(polygon)
    remaining = list(range(polygon.shape[0]))
    triangles = []
    while len(remaining) > 3:
        at = _find_ear(flat, remaining)
        count = len(remaining)
        triangles.append((remaining[at - 1], remaining[at], remaining[(at + 1) % count]))
        del remaining[at]
    triangles.append(tuple(remaining))
    return np.array(triangles, np.int64)


def _plane_coordinates(polygon: np.ndarray) -> np.ndarray:
    """2D coordinates in the best-fit plane, counter-clockwise seen from its normal."""
    normal = newell_normal(polygon[None])[0]
    size = float(length(normal))
    normal = normal / size if size > 0 else np.array([0.0, 0.0, 1.0])
    helper = np.eye(3)[np.argmin(np.abs(normal))]
    u = np.cross(helper, normal)
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    centred = polygon - polygon.mean(axis=0)
    return np.stack([centred @ u, centred @ v], axis=1)


def _cross2(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Twice the signed area of triangle abc (positive: counter-clockwise)."""
    return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - \
           (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])


def _find_ear(flat: np.ndarray, remaining: list[int]) -> int:
    """Position in ``remaining`` of a corner whose triangle holds no other corner."""
    ring = flat[remaining]
    prev, nxt = np.roll(ring, 1, axis=0), np.roll(ring, -1, axis=0)
    turn = _cross2(prev, ring, nxt)
    reflex = ring[turn <= 0]
    for at in np.flatnonzero(turn > 0):
        if not _holds_any(prev[at], ring[at], nxt[at], reflex):
            return int(at)
    # Only degenerate or self-touching rings get here: clip the least bad corner.
    return int(np.argmax(turn))


def _holds_any(a, b, c, points: np.ndarray) -> bool:
    """Whether any point lies in or on the counter-clockwise triangle abc."""
    if points.shape[0] == 0:
        return False
    inside = (_cross2(a, b, points) >= 0) & (_cross2(b, c, points) >= 0) & \
             (_cross2(c, a, points) >= 0)
    # A corner repeated at the same place as a, b or c does not block the ear.
    shared = np.zeros(points.shape[0], bool)
    for corner in (a, b, c):
        shared |= np.all(points == corner, axis=1)
    return bool(np.any(inside & ~shared))
