"""Error of a GPU frame against the analytic truth, in 8-bit levels."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.model.lighting import to_8bit


@dataclass(frozen=True)
class ImageError:
    """Errors over the pixels both images cover, and the silhouette apart.

    rmse, max_error: over every channel of the common pixels, in 8-bit levels
    (the truth rounded to 8 bits as a perfect renderer would write it).
    share_over_1: share of common pixels with some channel off by more than 1.
    silhouette_pixels: pixels covered by one image but not the other;
    silhouette_share: those over the pixels either covers.
    """
    rmse: float
    max_error: int
    share_over_1: float
    covered_both: int
    silhouette_pixels: int
    silhouette_share: float


def image_error(image: np.ndarray, coverage: np.ndarray,
                truth_colour: np.ndarray, truth_coverage: np.ndarray) -> ImageError:
    """`image` H×W×3 uint8 and its coverage mask against the float64 truth."""
    both = coverage & truth_coverage
    either = coverage | truth_coverage
    diff = np.abs(image[both].astype(np.int32) - to_8bit(truth_colour[both]).astype(np.int32))
    count = int(both.sum())
    mismatch = int(either.sum() - count)
    if count == 0:
        return ImageError(float("nan"), 0, float("nan"), 0, mismatch, 1.0 if mismatch else 0.0)
    return ImageError(rmse=float(np.sqrt(np.mean(diff.astype(np.float64) ** 2))),
                      max_error=int(diff.max()),
                      share_over_1=float(np.mean(diff.max(axis=1) > 1)),
                      covered_both=count, silhouette_pixels=mismatch,
                      silhouette_share=mismatch / int(either.sum()))


def max_level_difference(a: np.ndarray, b: np.ndarray) -> int:
    """Largest channel difference of two uint8 images, in levels."""
    return int(np.abs(a.astype(np.int32) - b.astype(np.int32)).max())
