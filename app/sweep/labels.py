"""Labels shortened to fit a cell's width, keeping what tells the values apart.

The values of one key often share their start (`builtin:icosphere:1`, `:3`,
`:5`): cutting each label at its end would write the same text over every
column. So the part of a label that differs from the other values is kept
whole, and the rest is filled in around it as far as the width allows, the
start first (`…icosphere:1`, `scan_001_hi…`). Only a label whose differing part alone is too
wide loses its middle instead, keeping its start and end.
"""
from __future__ import annotations

import os
from collections.abc import Callable, Sequence

ELLIPSIS = "…"

Fits = Callable[[str], bool]


def short_labels(labels: Sequence[str], fits: Fits) -> list[str]:
    """Each label as is if it fits, else shortened keeping what differs between them."""
    return [fitted(label, *distinct_span(label, labels), fits) for label in labels]


def distinct_span(label: str, labels: Sequence[str]) -> tuple[int, int]:
    """[start, end) of the part of `label` between the start all labels share
    and the end they all share; the whole label when there is nothing to compare."""
    if len(set(labels)) < 2:
        return 0, len(label)
    shortest = min(len(text) for text in labels)
    start = len(os.path.commonprefix(list(labels)))
    end_shared = len(os.path.commonprefix([text[::-1] for text in labels]))
    end_shared = min(end_shared, shortest - start)  # the shared start and end may not overlap
    return start, len(label) - end_shared


def fitted(text: str, start: int, end: int, fits: Fits) -> str:
    """`text` if it fits; else its [start, end) kept whole, with as much of what
    precedes and then of what follows as fits, an ellipsis for what is left out."""
    if fits(text):
        return text
    if not fits(_shown(text, start, end)):
        return middle_cut(text, fits)
    begin = _first_begin(text, start, end, fits)
    return _shown(text, begin, _last_stop(text, begin, end, fits))


def _first_begin(text: str, start: int, end: int, fits: Fits) -> int:
    """The earliest begin from which text[begin:end] fits, given that start does."""
    if fits(_shown(text, 0, end)):
        return 0
    return -_last(-start, -1, lambda a: fits(_shown(text, -a, end)))  # begin 0 (no ellipsis) did not fit


def _last_stop(text: str, begin: int, end: int, fits: Fits) -> int:
    """The latest stop to which text[begin:stop] fits, given that end does."""
    if fits(_shown(text, begin, len(text))):
        return len(text)
    return _last(end, len(text) - 1, lambda b: fits(_shown(text, begin, b)))  # the trailing ellipsis stays


def middle_cut(text: str, fits: Fits) -> str:
    """The start and the end of `text` around one ellipsis, the end no shorter."""
    def kept(n: int) -> str:
        head = n // 2
        return text[:head] + ELLIPSIS + text[len(text) - (n - head):]
    return kept(_last(0, len(text) - 1, lambda n: fits(kept(n))))


def _shown(text: str, begin: int, stop: int) -> str:
    return (ELLIPSIS if begin > 0 else "") + text[begin:stop] + (ELLIPSIS if stop < len(text) else "")


def _last(lo: int, hi: int, ok: Callable[[int], bool]) -> int:
    """The largest n in [lo, hi] with ok(n), given ok(lo) (or lo if none) and
    ok true up to some n and false after: a bisection, few measurements of text."""
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if ok(mid):
            lo = mid
        else:
            hi = mid - 1
    return lo
