"""A whole run: the sweep over scenes × modes × levels, then the uber program
against the specialised one at a few levels. Progress one line a measurement."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import moderngl

from app.bench.config import BenchConfig
from app.bench.lod import LodCost, lod_case_count, lod_costs
from app.bench.measure import Bench, Measurement
from app.bench.options import OptionCost, option_case_count, option_costs
from app.bench.summary import cost_clock
from app.bench.scenes import BenchScene, bench_scenes, blinn_scenes, option_base
from app.scene.model import SHADING_MODES


@dataclass(frozen=True)
class UberCheck:
    """The uber frame against the specialised one: largest channel difference."""
    scene: str
    shading: str
    level: int
    max_difference: int


@dataclass
class BenchResult:
    """Everything the report is made of."""
    config: BenchConfig
    gl_renderer: str
    gl_version: str
    measurements: list[Measurement] = field(default_factory=list)
    uber_checks: list[UberCheck] = field(default_factory=list)
    option_costs: list[OptionCost] = field(default_factory=list)
    lod_costs: list[LodCost] = field(default_factory=list)

    def rows(self, program: str = "specialised") -> list[Measurement]:
        return [m for m in self.measurements if m.program == program]


def progress_line(index: int, total: int, m: Measurement) -> str:
    e = m.error
    return (f"[{index:3d}/{total}] {m.scene:<17} {m.program:<18} {m.shading:<7} N={m.level} "
            f"{m.triangles:>7} tris  wall {m.times.wall_ms:8.3f} ms  gpu {m.times.gpu_ms:8.3f} ms  "
            f"RMSE {e.rmse:6.2f}  max {e.max_error:3d}  >1 {100 * e.share_over_1:5.1f}%  "
            f"silhouette {e.silhouette_pixels} px")


def _plan(config: BenchConfig, scenes: list[BenchScene] | None):
    """The (scene, mode, level)s of the sweep, of the uber pairs and of the Blinn sweep."""
    scenes = scenes or bench_scenes(config.width, config.height)
    sweep = [(s, mode, level) for s in scenes for mode in SHADING_MODES for level in config.levels]
    pairs = [(s, mode, level) for s in scenes for mode in SHADING_MODES for level in config.uber_levels]
    blinn = [(s, mode, level) for s in blinn_scenes(scenes, config.blinn_lights)
             for mode in SHADING_MODES for level in config.levels]
    return sweep, pairs, blinn


def measurement_count(config: BenchConfig, scenes: list[BenchScene] | None = None) -> int:
    """How many progress lines a run prints: a pair counts two, each option case one."""
    sweep, pairs, blinn = _plan(config, scenes)
    return (len(sweep) + 2 * len(pairs) + len(blinn) + option_case_count(config.option_levels)
            + lod_case_count(config.lod_levels))


def run_benchmark(config: BenchConfig, progress: Callable[[str], None] = print,
                  ctx: moderngl.Context | None = None,
                  scenes: list[BenchScene] | None = None) -> BenchResult:
    """Measure every scene (the standard six unless given) as `config` says."""
    sweep, pairs, blinn = _plan(config, scenes)
    total = len(sweep) + 2 * len(pairs) + len(blinn)
    with Bench(config.width, config.height, ctx) as bench:
        result = BenchResult(config, bench.ctx.info["GL_RENDERER"], bench.ctx.info["GL_VERSION"])
        report = _reporter(result, progress, total)
        for scene, mode, level in sweep:
            report(bench.measure(scene, mode, level, "specialised", config.frames, config.warmup))
        for scene, mode, level in pairs:
            specialised, uber, difference = bench.measure_pair(scene, mode, level, config.frames, config.warmup)
            report(specialised)
            report(uber)
            result.uber_checks.append(UberCheck(scene.name, mode, level, difference))
        for scene, mode, level in blinn:
            report(bench.measure(scene, mode, level, "blinn", config.frames, config.warmup))
        result.option_costs = option_costs(bench, option_base(config.width, config.height), config.option_levels,
                                           config.frames, config.warmup,
                                           lambda c: progress(option_line(c, result.gl_renderer)))
        result.lod_costs = lod_costs(bench, option_base(config.width, config.height), config.lod_levels,
                                     config.frames, config.warmup,
                                     lambda c: progress(lod_line(c, result.gl_renderer)))
    return result


def lod_line(c: LodCost, gl_renderer: str) -> str:
    clock = cost_clock(gl_renderer)
    return (f"[lod] {c.mesh:<13} {c.level:>9} {c.triangles:>8} tris  {c.times.cost(clock):8.3f} ms  "
            f"×{c.ratio(clock):.2f} of full  RMSE {c.rmse:5.2f}  max {c.max_error:3d}  bound {c.bound:6.2f}")


def option_line(c: OptionCost, gl_renderer: str) -> str:
    clock = cost_clock(gl_renderer)
    return (f"[option] {c.option:<36} {c.shading:<7} N={c.level} lecture {c.lecture.cost(clock):8.3f} ms  "
            f"with it {c.with_option.cost(clock):8.3f} ms  ×{c.ratio(clock):.2f}  Δ {c.max_difference} levels")


def _reporter(result: BenchResult, progress: Callable[[str], None], total: int):
    """Records a measurement and prints its line."""
    def report(m: Measurement) -> None:
        result.measurements.append(m)
        progress(progress_line(len(result.measurements), total, m))
    return report
