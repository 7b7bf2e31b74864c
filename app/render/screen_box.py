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

import math

import numpy as np

MARGIN_PX = 2
_BEHIND = 1e-9   # a corner whose clip w is not above this is at or behind the eye


def _clip_planes(projection: np.ndarray) -> list[tuple[float, float, float, float, float]]:
    """The six clip planes of `projection` (eye -> clip): (a, b, c, d, |(a, b, c)|),
    a·x + b·y + c·z + d >= 0 inside."""
    rows = projection.tolist()
    planes = []
    for i in range(3):
        for sign in (1.0, -1.0):
            a, b, c, d = (rows[3][k] + sign * rows[i][k] for k in range(4))
            planes.append((a, b, c, d, math.hypot(a, b, c)))
    return planes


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
    points = np.c_[corners, np.ones(len(corners))] @ clip_from.T
    w = points[:, 3]
    if not np.all(np.isfinite(points)) or np.any(w <= _BEHIND):
        return None
    ndc = points[:, :2] / w[:, None]
    width, height = size
    x0 = max(0, math.floor((ndc[:, 0].min() + 1.0) / 2.0 * width) - MARGIN_PX)
    y0 = max(0, math.floor((ndc[:, 1].min() + 1.0) / 2.0 * height) - MARGIN_PX)
    x1 = min(width, math.ceil((ndc[:, 0].max() + 1.0) / 2.0 * width) + MARGIN_PX)
    y1 = min(height, math.ceil((ndc[:, 1].max() + 1.0) / 2.0 * height) + MARGIN_PX)
    return (x0, y0, max(0, x1 - x0), max(0, y1 - y0))


def box_corners(low, high) -> np.ndarray:
    """The eight corners of an axis-aligned box."""
    return np.array([(x, y, z) for x in (low[0], high[0]) for y in (low[1], high[1]) for z in (low[2], high[2])],
                    dtype=np.float64)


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
