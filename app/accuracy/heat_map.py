"""The error view's heat map: each error level's colour, dark for none, from
0 to a full scale (a fixed number of levels, the picture's 99th percentile or its max), and
the legend's ticks. The GPU heat map (app/shaders/error_map.glsl) does the
same integer arithmetic as `heat_colours`, so the two agree exactly."""
from __future__ import annotations

import functools

import numpy as np

from app.accuracy.error_stats import ErrorStats

LEVELS = 255
# Colour-map stops (position, RGB 0-255), an approximation of matplotlib's
# "inferno": dark for no error, perceptually ordered, readable at small values.
HEAT_STOPS = ((0.0, (0, 0, 4)), (0.14, (40, 11, 84)), (0.29, (101, 21, 110)), (0.43, (159, 42, 99)),
              (0.57, (212, 72, 66)), (0.71, (245, 125, 21)), (0.86, (250, 193, 39)), (1.0, (252, 255, 164)))
UNCOVERED = (48, 48, 52)   # pixels where either picture shows background
# The heat map's full-scale choices, in levels: "auto" is the 99th percentile
# of the covered pixels' errors (ErrorStats.p99_level): a few pixels far off
# (the teapot's lid knob under Gouraud) would otherwise set the scale and
# leave the rest of the map black; "max" is the picture's max.
SCALES = ("auto", "max", "4", "16", "32", "64", "255")


def full_scale(choice: str, stats: ErrorStats | None) -> int:
    """Levels shown as the top colour: the 99th percentile for "auto", the
    max for "max" (at least 1)."""
    if choice in ("auto", "max"):
        return max(1, (stats.p99_level if choice == "auto" else stats.max_level) if stats else 1)
    return int(choice)


@functools.cache
def heat_lut() -> np.ndarray:
    """(256, 3) uint8: the colour of each of 256 steps from 0 to full scale
    (computed once; callers must not modify it)."""
    t = np.linspace(0.0, 1.0, LEVELS + 1)
    stops = np.array([s for s, _ in HEAT_STOPS])
    colours = np.array([c for _, c in HEAT_STOPS], dtype=np.float64)
    channels = [np.interp(t, stops, colours[:, k]) for k in range(3)]
    return np.round(np.stack(channels, axis=1)).astype(np.uint8)


def lut_index(levels: np.ndarray, scale: int) -> np.ndarray:
    """Integer step of each error level: round(255·level/scale), clamped to 255."""
    levels = np.minimum(np.asarray(levels, dtype=np.int64), scale)
    return np.minimum(LEVELS, (levels * LEVELS + scale // 2) // scale)


def heat_colours(levels: np.ndarray, covered: np.ndarray, scale: int) -> np.ndarray:
    """The heat map as H×W×3 uint8 (UNCOVERED outside the mesh)."""
    image = heat_lut()[lut_index(levels, scale)]
    image[~covered] = UNCOVERED
    return image


def legend_ticks(scale: int, count: int = 5) -> list[int]:
    """Whole levels from 0 to `scale` for the legend's labels (no repeats)."""
    return sorted({int(round(scale * k / (count - 1))) for k in range(count)})
