"""Pixels read back from GL, in the order pictures use."""
from __future__ import annotations

import numpy as np


def rows_top_first(data, shape: tuple[int, ...], dtype=np.uint8) -> np.ndarray:
    """GL's read-back bytes (bottom row first) as an array of `shape`
    (height, width[, channels]) with row 0 at the top; a copy that owns its
    memory, so the read buffer may be reused."""
    return np.frombuffer(data, dtype).reshape(shape)[::-1].copy()
