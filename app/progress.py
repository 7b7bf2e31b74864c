"""Progress of long command-line work (`render`, `bench`) on the terminal.

A tqdm bar on stderr, shown only when stderr is a terminal and only once the
work has taken DELAY_S seconds: a quick render prints nothing, a script that
pipes or logs stderr sees nothing. The delay can be changed with the
LIGHTING_EXPLORER_PROGRESS_DELAY environment variable (seconds).
"""
from __future__ import annotations

import os
import sys
import threading

from tqdm import tqdm

DELAY_S = 1.0
BAR_FORMAT = "{l_bar}{bar}| {n_fmt}/{total_fmt} [{elapsed}<{remaining}]"  # no rate: steps differ in length
DELAY_VARIABLE = "LIGHTING_EXPLORER_PROGRESS_DELAY"
# tqdm redraws only when told of progress: a single long step (a million-
# triangle OBJ) would show no bar at all. A ticker redraws it this often.
TICK_S = 0.25


def _delay() -> float:
    try:
        return max(0.0, float(os.environ.get(DELAY_VARIABLE, DELAY_S)))
    except ValueError:
        return DELAY_S


def _is_terminal(stream) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):  # no isatty, or a closed stream
        return False


class Progress:
    """Work named `what`, in `total` counted steps (`advance()` counts one), or
    in named `steps` (`next()` ends one and names the next on the bar).
    `say(line)` prints a line (to stdout) without tearing the bar. Use as a
    context manager."""

    def __init__(self, what: str, total: int | None = None, *, steps: tuple[str, ...] = (),
                 unit: str = "step", stream=None):
        stream = sys.stderr if stream is None else stream
        total = len(steps) if total is None else total
        self._steps, self._index = steps, 0
        self.shown = _is_terminal(stream)
        # mininterval 0: every step is drawn (a few hundred at most, each far longer than a redraw).
        self.bar = tqdm(total=total, desc=f"{what}: {steps[0]}" if steps else what, unit=unit, file=stream,
                        delay=_delay(), miniters=0, mininterval=0,
                        leave=False, dynamic_ncols=True, disable=not self.shown, bar_format=BAR_FORMAT)
        self._what = what
        self._lock = threading.Lock()  # the ticker and the work both update the bar
        self._done = threading.Event()
        self._ticker = threading.Thread(target=self._tick, daemon=True) if self.shown else None
        if self._ticker is not None:
            self._ticker.start()

    def _tick(self) -> None:
        while not self._done.wait(TICK_S):
            with self._lock:
                self.bar.update(0)  # redraws (elapsed time) once the delay has passed

    def _name(self, step: str) -> None:
        with self._lock:
            self.bar.set_description_str(f"{self._what}: {step}", refresh=False)

    def next(self) -> None:
        """The current named step is done; the next one starts."""
        self._index += 1
        if self._index < len(self._steps):
            self._name(self._steps[self._index])  # before advancing: the redraw shows the new name
        self.advance()

    def advance(self, steps: int = 1) -> None:
        with self._lock:
            self.bar.update(steps)

    def say(self, line: str, file=None) -> None:
        file = sys.stdout if file is None else file
        if self.shown:
            with self._lock:
                tqdm.write(line, file=file)
            file.flush()
        else:
            print(line, file=file, flush=True)

    def close(self) -> None:
        self._done.set()
        if self._ticker is not None:
            self._ticker.join()
        self.bar.close()

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
