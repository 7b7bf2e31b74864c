"""The wall time of a frame: from starting it to its swap, averaged over the
last frames that drew the 3D view (the window draws it again only when what
it shows changed: a frame that only copies the last picture costs about a
millisecond and says nothing about drawing the scene). Under software GL (Mesa's llvmpipe) this is the number the
status line shows: GL timer queries there miss the rasterisation, done on
worker threads, and read about 0 ms. The swap waits for that work, so the
wall time holds it; idle pacing (the sleep between frames) is not in it."""
from __future__ import annotations

from collections import deque

AVERAGE_FRAMES = 20  # as the GPU timer's: a readable number that still follows a change


class FrameClock:
    def __init__(self, frames: int = AVERAGE_FRAMES):
        self._history: deque[float] = deque(maxlen=frames)

    def add(self, seconds: float, drew_view: bool = True) -> None:
        """One frame took `seconds` from its start to its swap; only frames
        that drew the 3D view are counted."""
        if drew_view:
            self._history.append(seconds * 1e3)

    def ms(self) -> float | None:
        """The average of the last frames, or None before the first."""
        return sum(self._history) / len(self._history) if self._history else None
