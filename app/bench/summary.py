"""From measurements to the report's claims: one point per (mode, level), the
Pareto front of cost against error, and the cheapest choice per error budget."""
from __future__ import annotations

import statistics
from dataclasses import dataclass

from app.bench.measure import PAIRED, Measurement

ERROR_BUDGETS = (0.5, 1.0, 4.0)  # RMSE in 8-bit levels
SOFTWARE_RASTERISERS = ("llvmpipe", "softpipe", "swrast", "swiftshader", "lavapipe")


def cost_clock(gl_renderer: str) -> str:
    """'gpu' (timer queries) on real hardware; 'wall' on a software rasteriser,
    whose GL_TIME_ELAPSED covers one rasteriser tile, not the frame."""
    name = gl_renderer.lower()
    return "wall" if any(s in name for s in SOFTWARE_RASTERISERS) else "gpu"


@dataclass(frozen=True)
class ModePoint:
    """One shading mode at one level, over every scene: mean frame times, the
    worst scene's RMSE (the one a budget must hold for) and the mean RMSE."""
    shading: str
    level: int
    triangles: int
    gpu_ms: float
    wall_ms: float
    worst_rmse: float
    mean_rmse: float
    max_error: int
    share_over_1: float
    silhouette_share: float

    def cost(self, clock: str) -> float:
        return self.gpu_ms if clock == "gpu" else self.wall_ms


def mode_points(measurements: list[Measurement]) -> list[ModePoint]:
    """Group by (shading, level), in the order first seen."""
    groups: dict[tuple[str, int], list[Measurement]] = {}
    for m in measurements:
        groups.setdefault((m.shading, m.level), []).append(m)
    return [_point(shading, level, rows) for (shading, level), rows in groups.items()]


def _point(shading: str, level: int, rows: list[Measurement]) -> ModePoint:
    rmse = [m.error.rmse for m in rows]
    return ModePoint(shading, level, rows[0].triangles,
                     statistics.fmean(m.times.gpu_ms for m in rows),
                     statistics.fmean(m.times.wall_ms for m in rows),
                     max(rmse), statistics.fmean(rmse), max(m.error.max_error for m in rows),
                     statistics.fmean(m.error.share_over_1 for m in rows),
                     statistics.fmean(m.error.silhouette_share for m in rows))


def pareto_front(points: list[ModePoint], clock: str) -> list[ModePoint]:
    """Points no other point beats on both cost and worst RMSE, cheapest first."""
    front, best_error = [], float("inf")
    for p in sorted(points, key=lambda p: (p.cost(clock), p.worst_rmse)):
        if p.worst_rmse < best_error:
            front.append(p)
            best_error = p.worst_rmse
    return front


def cheapest_within(points: list[ModePoint], budget: float, clock: str) -> ModePoint | None:
    """The cheapest point whose worst-scene RMSE is at most `budget`, if any."""
    meeting = [p for p in points if p.worst_rmse <= budget]
    return min(meeting, key=lambda p: p.cost(clock)) if meeting else None


@dataclass(frozen=True)
class UberRow:
    """Specialised against uber for one (scene, mode, level)."""
    scene: str
    shading: str
    level: int
    triangles: int
    specialised: Measurement
    uber: Measurement

    def ratio(self, clock: str, best: bool = False) -> float:
        """Uber time over specialised time (nan when the specialised read 0)."""
        num, den = self.uber.times.cost(clock, best), self.specialised.times.cost(clock, best)
        return num / den if den > 0 else float("nan")


def uber_rows(measurements: list[Measurement]) -> list[UberRow]:
    """Pairs each uber measurement with the specialised one timed in turn with it."""
    specialised = {(m.scene, m.shading, m.level): m for m in measurements if m.program == PAIRED}
    return [UberRow(m.scene, m.shading, m.level, m.triangles, specialised[(m.scene, m.shading, m.level)], m)
            for m in measurements if m.program == "uber" and (m.scene, m.shading, m.level) in specialised]
