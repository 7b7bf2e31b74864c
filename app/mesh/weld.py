"""Vertices merged by exact position, for smoothing and the closed test.

Files split vertices at UV and normal seams, so the same point often appears
several times; for topology these copies are one vertex.
"""
from __future__ import annotations

import numpy as np

from .grouping import bits_for, group_keys

# splitmix64's finaliser: every input bit affects every output bit, which
# grid-like coordinates (differing only in a few mantissa bits) need.
_M1, _M2 = np.uint64(0xBF58476D1CE4E5B9), np.uint64(0x94D049BB133111EB)
_S1, _S2, _S3 = np.uint64(30), np.uint64(27), np.uint64(31)


def weld_exact(positions: np.ndarray) -> tuple[np.ndarray, int]:
    """(V,) ids, equal exactly when positions are equal, and how many ids.

    One sort of a hash of each position is much faster than a lexicographic
    sort of rows; a hash collision is detected exactly and handled.
    """
    if positions.shape[0] == 0:
        return np.zeros(0, np.int64), 0
    bits = _position_bits(positions)
    full_hash = _mix(_mix(_mix(bits[:, 0]) ^ bits[:, 1]) ^ bits[:, 2])
    # First the hash's top bits, packed with the index for a fast sort; a
    # collision there (likely only for millions of points) retries with the
    # whole hash, and one in 64 bits falls back to sorting the rows.
    index_bits = bits_for(positions.shape[0] - 1)
    for key, key_bits in ((full_hash >> np.uint64(index_bits), 64 - index_bits),
                          (full_hash, 64)):
        ids, representative, _ = group_keys(key, key_bits)
        if np.array_equal(bits[representative[ids]], bits):
            return ids, int(representative.shape[0])
    return _weld_by_rows(bits)


def _mix(x: np.ndarray) -> np.ndarray:
    with np.errstate(over="ignore"):
        x = (x ^ (x >> _S1)) * _M1
        x = (x ^ (x >> _S2)) * _M2
        return x ^ (x >> _S3)


def _position_bits(positions: np.ndarray) -> np.ndarray:
    """Exact bit patterns of the coordinates, with -0.0 and 0.0 made equal."""
    canonical = np.ascontiguousarray(positions, np.float64) + 0.0
    return canonical.view(np.uint64).reshape(-1, 3)


def _weld_by_rows(bits: np.ndarray) -> tuple[np.ndarray, int]:
    _, ids = np.unique(bits, axis=0, return_inverse=True)
    ids = ids.reshape(-1).astype(np.int64, copy=False)
    return ids, int(ids.max()) + 1
