"""How far a shading mode's picture is from the per-fragment reference, in
8-bit levels: the per-pixel error (largest channel difference), RMSE and max
over the pixels the mesh covers in both pictures (the heat map's colours:
app.accuracy.heat_map)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ErrorStats:
    """Over the pixels covered in both pictures, all channels, 8-bit levels."""
    rmse: float
    max_level: int
    covered: int       # pixels counted
    pixels: int        # pixels in the picture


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
    return ErrorStats(rmse, int(diff.max()), int(covered.sum()), int(covered.size))
