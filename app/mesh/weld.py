"""Vertices merged by exact position, for smoothing and the closed test.

Files split vertices at UV and normal seams, so the same point often appears
several times; for topology these copies are one vertex.
"""
from __future__ import annotations

import numpy as np

# splitmix64's finaliser: every input bit affects every output bit, which
# grid-like coordinates (differing only in a few mantissa bits) need.
_M1, _M2 = np.uint64(0xBF58476D1CE4E5B9), np.uint64(0x94D049BB133111EB)
_S1, _S2, _S3 = np.uint64(30), np.uint64(27), np.uint64(31)


def weld_exact(positions: np.ndarray) -> tuple[np.ndarray, int]:
    """(V,) ids, equal exactly when positions are equal, and how many ids.

    One sort of a 64-bit hash of each position is much faster than a
    lexicographic sort of rows; a hash collision is detected and then the
    exact (slower) row sort decides.
    """
    if positions.shape[0] == 0:
        return np.zeros(0, np.int64), 0
    bits = _position_bits(positions)
    key = _mix(_mix(_mix(bits[:, 0]) ^ bits[:, 1]) ^ bits[:, 2])
    ids, representative = group_equal(key)
    if np.array_equal(bits[representative[ids]], bits):
        return ids, int(representative.shape[0])
    return _weld_by_rows(bits)


def group_equal(key: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Group ids (0..G-1, in key order) and one member index per group.

    np.unique with return_inverse uses a stable sort; the unstable default
    sort is several times faster and any member will do as representative.
    """
    order = np.argsort(key)
    sorted_key = key[order]
    starts = np.empty(key.shape[0], bool)
    starts[:1] = True
    np.not_equal(sorted_key[1:], sorted_key[:-1], out=starts[1:])
    ids = np.empty(key.shape[0], np.int64)
    ids[order] = np.cumsum(starts) - 1
    return ids, order[starts]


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
