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
    """(V,) ids, equal exactly when positions are equal, and how many ids;
    when all positions differ, the ids are 0..V-1 (`distinct` tells).

    One sort of a hash of each position is much faster than a lexicographic
    sort of rows; a hash collision is detected exactly and handled.
    """
    if positions.shape[0] == 0:
        return np.zeros(0, np.int64), 0
    bits = _position_bits(positions)
    full_hash = _mix(_mix(_mix(bits[:, 0].astype(np.uint64)) ^ bits[:, 1]) ^ bits[:, 2])
    # First the hash's top bits, packed with the index for a fast sort; a
    # collision there (likely only for millions of points) retries with the
    # whole hash, and one in 64 bits falls back to sorting the rows.
    index_bits = bits_for(positions.shape[0] - 1)
    for key, key_bits in ((full_hash >> np.uint64(index_bits), 64 - index_bits),
                          (full_hash, 64)):
        ids, representative, _ = group_keys(key, key_bits)
        if _each_is_its_representative(bits, representative, ids):
            if representative.shape[0] == positions.shape[0]:
                # All distinct (the usual shared-vertex file): the ids are the
                # rows themselves, so that callers can use faces as they are.
                return np.arange(positions.shape[0]), positions.shape[0]
            return ids, int(representative.shape[0])
    return _weld_by_rows(bits)


def _each_is_its_representative(bits: np.ndarray, representative: np.ndarray, ids: np.ndarray,
                                chunk: int = 1 << 16) -> bool:
    """Whether every row's bits equal its group representative's (no collision),
    checked a chunk of rows at a time: no second copy of all the bits."""
    for start in range(0, bits.shape[0], chunk):
        part = slice(start, start + chunk)
        if not np.array_equal(bits[representative[ids[part]]], bits[part]):
            return False
    return True


def _mix(x: np.ndarray) -> np.ndarray:
    with np.errstate(over="ignore"):
        x = (x ^ (x >> _S1)) * _M1
        x = (x ^ (x >> _S2)) * _M2
        return x ^ (x >> _S3)


def _position_bits(positions: np.ndarray) -> np.ndarray:
    """Exact bit patterns of the coordinates, with -0.0 and 0.0 made equal.
    float32 coordinates (binary STL's) keep their own 32 bits: equal as
    float32 exactly when equal as float64, in half the memory."""
    kind, bits = (np.float32, np.uint32) if positions.dtype == np.float32 else (np.float64, np.uint64)
    canonical = np.array(positions, kind, order="C")  # a copy: made canonical in place
    canonical += kind(0.0)
    return canonical.view(bits).reshape(-1, 3)


def _weld_by_rows(bits: np.ndarray) -> tuple[np.ndarray, int]:
    _, ids = np.unique(bits, axis=0, return_inverse=True)
    ids = ids.reshape(-1).astype(np.int64, copy=False)
    return ids, int(ids.max()) + 1


def distinct(welded: tuple[np.ndarray, int]) -> bool:
    """Whether (ids, count) (weld_exact's, or ids a caller had) are 0..V-1:
    every position its own id, so that faces index the welded points as they are."""
    ids, count = welded
    return count == ids.shape[0] and np.array_equal(ids, np.arange(count))
