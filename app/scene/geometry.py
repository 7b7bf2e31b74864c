"""The few vector tests validation needs, in plain float64 (no numpy needed)."""
from __future__ import annotations

import math
from collections.abc import Sequence

Vec = Sequence[float]

PARALLEL_TOLERANCE = 1e-12  # relative: |a x b| <= tol * |a| |b|


def subtract(a: Vec, b: Vec) -> tuple[float, float, float]:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def is_zero(v: Vec) -> bool:
    return all(c == 0.0 for c in v)


def _rescaled(v: Vec) -> tuple[float, ...]:
    # Dividing by the largest component keeps the products below from
    # underflowing or overflowing for very small or very large vectors.
    largest = max(abs(c) for c in v)
    return tuple(c / largest for c in v)


def parallel(a: Vec, b: Vec) -> bool:
    """Whether a and b are parallel (or either is zero), to a relative tolerance."""
    if is_zero(a) or is_zero(b):
        return True
    a, b = _rescaled(a), _rescaled(b)
    cross = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    return math.hypot(*cross) <= PARALLEL_TOLERANCE * math.hypot(*a) * math.hypot(*b)
