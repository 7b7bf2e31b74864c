"""Frame times: GL timer queries and the wall clock, medians after a warm-up."""
from __future__ import annotations

import statistics
from collections.abc import Callable
from dataclasses import dataclass
from time import perf_counter

import moderngl


@dataclass(frozen=True)
class FrameTimes:
    """Milliseconds per frame, median and best (minimum) of the timed frames.
    gpu: GL_TIME_ELAPSED around the draw; wall: the draw plus ctx.finish() on
    perf_counter. The best frame shows the cost with the machine to itself."""
    gpu_ms: float
    wall_ms: float
    frames: int
    gpu_best_ms: float = float("nan")
    wall_best_ms: float = float("nan")

    def cost(self, clock: str, best: bool = False) -> float:
        if clock == "gpu":
            return self.gpu_best_ms if best else self.gpu_ms
        return self.wall_best_ms if best else self.wall_ms


class FrameClock:
    """Times draws with one reusable timer query (moderngl queries have no release)."""

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._query = ctx.query(time=True)

    def _frame(self, draw: Callable[[], None]) -> tuple[int, float]:
        start = perf_counter()
        with self._query:
            draw()
        self.ctx.finish()
        wall = perf_counter() - start
        return self._query.elapsed, wall

    def time(self, draw: Callable[[], None], frames: int, warmup: int) -> FrameTimes:
        """Run `draw` warmup times untimed (the first query result is junk on
        Mesa), then `frames` times timed."""
        return self.time_interleaved([draw], frames, warmup)[0]

    def time_interleaved(self, draws: list[Callable[[], None]], frames: int, warmup: int) -> list[FrameTimes]:
        """Time several draws frame by frame in turn (A B A B …), so that a load
        that comes and goes on the machine weighs on each alike."""
        for _ in range(warmup):
            for draw in draws:
                self._frame(draw)
        samples = [[] for _ in draws]
        for _ in range(frames):
            for draw, out in zip(draws, samples):
                out.append(self._frame(draw))
        return [_medians(s) for s in samples]


def _medians(samples: list[tuple[int, float]]) -> FrameTimes:
    gpu_ms = [s[0] / 1e6 for s in samples]
    wall_ms = [s[1] * 1e3 for s in samples]
    return FrameTimes(statistics.median(gpu_ms), statistics.median(wall_ms), len(samples),
                      min(gpu_ms), min(wall_ms))
