"""Grouping equal integer keys fast: one packed sort instead of an argsort.

numpy's sort of 64-bit integers is vectorised and about four times faster
than its argsort. When a key and its position fit in 64 bits together, the
position rides in the low bits of a single sorted array.
"""
from __future__ import annotations

import numpy as np


def sort_with_order(key: np.ndarray, key_bits: int) -> tuple[np.ndarray, np.ndarray]:
    """(sorted keys, original positions), ties in position order.

    key: (n,) non-negative integers below 2**key_bits.
    """
    count = key.shape[0]
    index_bits = max(1, int(count - 1).bit_length())
    if key_bits + index_bits <= 64:
        shift = np.uint64(index_bits)
        packed = (key.astype(np.uint64) << shift) | np.arange(count, dtype=np.uint64)
        packed.sort()
        order = (packed & np.uint64((1 << index_bits) - 1)).astype(np.int64)
        return packed >> shift, order
    order = np.argsort(key, kind="stable")
    return key[order], order


def group_keys(key: np.ndarray, key_bits: int):
    """Group ids (0..G-1 in key order), the first member of each group, and
    the distinct keys in ascending order."""
    sorted_key, order = sort_with_order(key, key_bits)
    starts = np.empty(key.shape[0], bool)
    starts[:1] = True
    np.not_equal(sorted_key[1:], sorted_key[:-1], out=starts[1:])
    ids = np.empty(key.shape[0], np.int64)
    ids[order] = np.cumsum(starts) - 1
    return ids, order[starts], sorted_key[starts]


def bits_for(largest: int) -> int:
    """Bits needed to hold the values 0..largest."""
    return max(1, int(largest).bit_length())
