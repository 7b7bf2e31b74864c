"""A logarithmic axis for the plot: value to pixel, and 1-2-5 ticks."""
from __future__ import annotations

import math
from dataclasses import dataclass

MINOR_STEPS = (2, 3, 4, 5, 6, 7, 8, 9)


@dataclass(frozen=True)
class LogScale:
    """Maps [low, high] (positive values) onto pixels [start, end] logarithmically."""
    low: float
    high: float
    start: float
    end: float

    @classmethod
    def around(cls, values, start: float, end: float, pad_decades: float = 0.08) -> "LogScale":
        """A scale covering `values` with a small margin."""
        logs = [math.log10(v) for v in values if v > 0]
        lo, hi = min(logs), max(logs)
        if hi - lo < 0.5:  # a single value or a narrow spread: show at least half a decade
            lo, hi = (lo + hi) / 2 - 0.25, (lo + hi) / 2 + 0.25
        return cls(10 ** (lo - pad_decades), 10 ** (hi + pad_decades), start, end)

    def __call__(self, value: float) -> float:
        frac = (math.log10(value) - math.log10(self.low)) / (math.log10(self.high) - math.log10(self.low))
        return self.start + frac * (self.end - self.start)

    def decades(self) -> range:
        return range(math.floor(math.log10(self.low)), math.ceil(math.log10(self.high)) + 1)

    def major_ticks(self) -> list[float]:
        return [10.0 ** k for k in self.decades() if self.low <= 10.0 ** k <= self.high]

    def minor_ticks(self) -> list[float]:
        return [m * 10.0 ** k for k in self.decades() for m in MINOR_STEPS
                if self.low <= m * 10.0 ** k <= self.high]

    def labelled_ticks(self) -> list[float]:
        """Decades, plus 2 and 5 where the axis spans under three decades."""
        span = math.log10(self.high / self.low)
        if span >= 3:
            return self.major_ticks()
        return [t for t in self.major_ticks() + self.minor_ticks()
                if round(t / 10 ** math.floor(math.log10(t) + 1e-9)) in (1, 2, 5)]


def tick_label(value: float) -> str:
    """'0.01', '0.5', '2', '100': no exponent notation for plot ticks."""
    if value >= 1:
        return f"{value:.0f}"
    decimals = -math.floor(math.log10(value) + 1e-9)
    return f"{value:.{decimals}f}"
