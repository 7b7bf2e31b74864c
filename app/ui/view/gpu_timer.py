"""GPU frame times from GL timer queries (ctx.query(time=True)), not the
Python clock: a draw call returns long before the GPU has finished it.

Reading a query's result waits for the GPU, so each frame's queries are read
back `depth` frames later, when they are long done, and averaged over a short
window so the number on screen is readable.
"""
from __future__ import annotations

from collections import deque
from contextlib import contextmanager

import moderngl

DEPTH = 3            # frames between a query and its read-back
AVERAGE_FRAMES = 20
UNAVAILABLE_NS = 2**32 - 1


class GpuTimer:
    """Named GPU spans per frame: `with timer.span("scene"): ...`, then
    `timer.end_frame()` once per frame; `timer.ms("scene")` is the average."""

    def __init__(self, ctx: moderngl.Context, names=("scene", "ui"), depth: int = DEPTH, enabled: bool = True):
        # Not enabled (under software GL, where the status line shows the wall
        # clock's frame time instead): no queries, and every span is free.
        self._slots = [{name: ctx.query(time=True) for name in names} for _ in range(depth)] if enabled else []
        self._used = [set() for _ in range(depth)]
        self._frame = 0
        self._history = {name: deque(maxlen=AVERAGE_FRAMES) for name in names}

    @contextmanager
    def span(self, name: str):
        """Time the GL commands issued inside the block (spans must not nest)."""
        if not self._slots:
            yield
            return
        slot = self._frame % len(self._slots)
        with self._slots[slot][name]:
            yield
        self._used[slot].add(name)

    def end_frame(self) -> None:
        """Move on; collect the results of the slot the next frame will reuse."""
        self._frame += 1
        if not self._slots:
            return
        slot = self._frame % len(self._slots)
        for name in self._used[slot]:
            elapsed_ns = self._slots[slot][name].elapsed
            if 0 <= elapsed_ns < UNAVAILABLE_NS:  # Mesa has answered 2**32 - 1 for a first query
                self._history[name].append(elapsed_ns / 1e6)
        self._used[slot].clear()

    def ms(self, name: str) -> float | None:
        """The average of the last measured frames, or None before the first."""
        history = self._history[name]
        return sum(history) / len(history) if history else None

    def release(self) -> None:
        """moderngl 5.13 queries have no release(): they go with the context."""
        self._slots.clear()
