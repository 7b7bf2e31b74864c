"""How far a shading mode's picture is from the per-fragment reference, in
8-bit levels: the per-pixel error (largest channel difference), RMSE, max and
99th percentile over the pixels the mesh covers in both pictures (the heat map's colours:
app.accuracy.heat_map)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

AUTO_PERCENTILE = 99.0  # the heat map's "auto" scale (app.accuracy.heat_map)


@dataclass(frozen=True)
class ErrorStats:
    """Over the pixels covered in both pictures, all channels, 8-bit levels."""
    rmse: float
    max_level: int
    covered: int       # pixels counted
    pixels: int        # pixels in the picture
    p99_level: int = 0  # AUTO_PERCENTILE of the per-pixel error (largest channel), nearest rank


def error_levels(current: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """|current − reference| per pixel, the largest channel, in levels (H×W int)."""
    diff = np.abs(current.astype(np.int16) - reference.astype(np.int16))
    return diff.max(axis=2).astype(np.int32)


def error_stats(current: np.ndarray, reference: np.ndarray, covered: np.ndarray) -> ErrorStats:
    """RMSE and max of |current − reference| over `covered` pixels (uint8 images)."""
    diff = np.abs(current.astype(np.int16) - reference.astype(np.int16))[covered]
    if diff.size == 0:
        return ErrorStats(0.0, 0, 0, int(covered.size))
    rmse = float(np.sqrt(np.mean(diff.astype(np.float64) ** 2)))
    return ErrorStats(rmse, int(diff.max()), int(covered.sum()), int(covered.size), percentile_level(diff.max(axis=1)))


def percentile_level(levels: np.ndarray, percent: float = AUTO_PERCENTILE) -> int:
    """The nearest-rank percentile of whole levels: the smallest level that
    at least `percent`% of them do not exceed."""
    ranked = np.sort(np.asarray(levels).ravel())
    rank = max(1, int(np.ceil(percent / 100.0 * ranked.size)))
    return int(ranked[rank - 1])
