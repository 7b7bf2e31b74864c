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
# The window's first frames that draw the view also carry one-time work (the
# font atlas, the panels' first whole raster, llvmpipe compiling each shader
# on its first draw): counted, they would stand for a frame long after it.
WARM_UP_FRAMES = 3


class FrameClock:
    def __init__(self, frames: int = AVERAGE_FRAMES, warm_up: int = WARM_UP_FRAMES):
        self._history: deque[float] = deque(maxlen=frames)
        self._warm_up = warm_up  # view-drawing frames still to leave out

    def add(self, seconds: float, drew_view: bool = True) -> None:
        """One frame took `seconds` from its start to its swap; only frames
        that drew the 3D view are counted."""
        if not drew_view:
            return
        if self._warm_up > 0:
            self._warm_up -= 1
            return
        self._history.append(seconds * 1e3)

    def ms(self) -> float | None:
        """The average of the last frames, or None before the first."""
        return sum(self._history) / len(self._history) if self._history else None
