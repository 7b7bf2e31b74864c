"""Where on screen a drawing can leave pixels: boxes bounding what a frame
draws, from the frustum and the shapes' bounds (no pixel read).

Used to send less than the whole 3D view while the camera is dragged: every
pixel outside the boxes of this frame's and the last frame's drawings is the
background in both (app.ui.window.app, app.ui.view.draw), and the light
markers' draws that cannot reach the view are skipped (app.render.overlay).
Boxes are (x, y, width, height) in pixels of the view, GL's y up, with a
margin for the rasteriser (a line or an edge pixel whose centre is outside
the exact bound, MSAA's resolve); None stands for "anywhere".
"""
from __future__ import annotations

import functools
import math

import numpy as np

MARGIN_PX = 2
_BEHIND = 1e-9   # a corner whose clip w is not above this is at or behind the eye


def _clip_planes(projection: np.ndarray) -> tuple[tuple[float, float, float, float, float], ...]:
    """The six clip planes of `projection` (eye -> clip): (a, b, c, d, |(a, b, c)|),
    a·x + b·y + c·z + d >= 0 inside."""
    return _planes_of(projection.tobytes())


@functools.lru_cache(maxsize=8)  # one projection per view size and lens: an orbit keeps it
def _planes_of(projection: bytes) -> tuple[tuple[float, float, float, float, float], ...]:
    rows = np.frombuffer(projection, dtype=np.float64).reshape(4, 4).tolist()
    planes = []
    for i in range(3):
        for sign in (1.0, -1.0):
            a, b, c, d = (rows[3][k] + sign * rows[i][k] for k in range(4))
            planes.append((a, b, c, d, math.hypot(a, b, c)))
    return tuple(planes)


def ball_outside(projection: np.ndarray, centre, radius: float) -> bool:
    """The ball (eye space) lies wholly outside one of the view's clip planes:
    nothing in it can reach a pixel (a 1e-9 relative margin keeps rounding
    on the side of drawing). Plain floats: it runs per marker per frame."""
    x, y, z = (float(c) for c in centre)
    reach = radius * (1.0 + 1e-9) + 1e-12
    return any(a * x + b * y + c * z + d < -reach * norm for a, b, c, d, norm in _clip_planes(projection))


def projected_box(clip_from: np.ndarray, corners: np.ndarray, size: tuple[int, int]):
    """The pixel box of `corners` (n x 3) through `clip_from` (4x4, to clip
    space) in a view of `size`, with the margin, clipped to the view; None
    when a corner is at or behind the eye (its projection is unbounded)."""
    rows = clip_from[(0, 1, 3), :]  # z is not needed: the box is 2D
    x, y, w = rows[:, :3] @ corners.T + rows[:, 3:]  # each a contiguous row: fast reductions
    if not (w.min() > _BEHIND and math.isfinite(w.max())):  # (NaN compares False)
        return None
    x, y = x / w, y / w
    x_min, y_min, x_max, y_max = float(x.min()), float(y.min()), float(x.max()), float(y.max())
    if not all(map(math.isfinite, (x_min, y_min, x_max, y_max))):
        return None
    width, height = size
    x0 = max(0, math.floor((x_min + 1.0) / 2.0 * width) - MARGIN_PX)
    y0 = max(0, math.floor((y_min + 1.0) / 2.0 * height) - MARGIN_PX)
    x1 = min(width, math.ceil((x_max + 1.0) / 2.0 * width) + MARGIN_PX)
    y1 = min(height, math.ceil((y_max + 1.0) / 2.0 * height) + MARGIN_PX)
    return (x0, y0, max(0, x1 - x0), max(0, y1 - y0))


ENCLOSING_CELLS = 12  # per axis: the teapot's box is then about half its corner box's, from ~500 points


def enclosing_points(positions: np.ndarray, bounds=None, cells: int = ENCLOSING_CELLS) -> np.ndarray:
    """A few hundred points whose convex hull holds every one of `positions`
    (n x 3, float64), for a screen box tighter than the bounding box's
    corners (whose projection, for the teapot, is 2.5x the drawing's area).

    The bounds are cut into `cells`^3 cells; the hull of the occupied cells
    holds every vertex (to rounding, which MARGIN_PX covers), so every
    triangle. Each vertex v of that hull is a corner of an occupied cell and
    the only point of the hull furthest along every direction d of an open
    set, so along one with d_x != 0: no occupied cell lies beyond v's cell
    in its row along x (its matching corner would reach further along d),
    and v is on that cell's outer face. So the outer faces' corners of each
    x row's first and last occupied cells hold every vertex of the hull.
    Projection keeps segments straight in front of the eye, so their
    projections' box is the hull's.

    `bounds`: (low, high), the points' exact per-axis minimum and maximum
    where known (a PreparedMesh's), saving two passes over them.
    """
    low, high = bounds if bounds is not None else (
        np.array([positions[:, k].min() for k in range(3)]), np.array([positions[:, k].max() for k in range(3)]))
    size = (high - low) / cells
    flat = size <= 0  # a flat mesh: one cell across that axis, of no width
    # Truncation is the floor here: every offset is >= 0.
    index = ((positions - low) * np.where(flat, 0.0, 1.0 / np.where(flat, 1.0, size))).astype(np.int32)
    np.minimum(index, cells - 1, out=index)
    occupied = np.zeros(cells ** 3, bool)
    occupied[(index[:, 0] * cells + index[:, 1]) * cells + index[:, 2]] = True
    occupied = occupied.reshape((cells,) * 3)
    y, z = np.nonzero(occupied.any(axis=0))  # the x rows holding a vertex
    first = occupied.argmax(axis=0)[y, z]
    last = cells - 1 - occupied[::-1].argmax(axis=0)[y, z]
    corners = np.unique(np.concatenate([np.c_[x, y + dy, z + dz] for x in (first, last + 1)
                                        for dy in (0, 1) for dz in (0, 1)]), axis=0)
    # The last corner is the high bound itself, not low + cells * size rounded;
    # along a flat axis both ends are one point.
    return np.unique(np.where(corners == cells, high, low + corners * size), axis=0)


def union(a, b):
    """The smallest box holding both (None: anywhere)."""
    if a is None or b is None:
        return None
    if a[2] == 0 or a[3] == 0:
        return b
    if b[2] == 0 or b[3] == 0:
        return a
    x0, y0 = min(a[0], b[0]), min(a[1], b[1])
    x1, y1 = max(a[0] + a[2], b[0] + b[2]), max(a[1] + a[3], b[1] + b[3])
    return (x0, y0, x1 - x0, y1 - y0)


EMPTY = (0, 0, 0, 0)
