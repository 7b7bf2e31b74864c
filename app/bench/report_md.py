"""report.md: the header (machine, GL, date, command), the error budgets, the
per-mode table, the Pareto front and the uber program against the variants."""
from __future__ import annotations

import statistics

from app.bench.machine import MachineInfo
from app.bench.measure import BLINN
from app.bench.options import SOFT_EDGE_DEG
from app.bench.run import BenchResult
from app.bench.summary import (ERROR_BUDGETS, ModePoint, UberRow, cheapest_within, cost_clock,
                               mode_points, pareto_front, uber_rows)

CLOCK_WORDS = {"gpu": "GPU time per frame (GL timer query, GL_TIME_ELAPSED around the draw)",
               "wall": "wall time per frame (draw + ctx.finish(), perf_counter): this GL is a "
                       "software rasteriser, whose GL_TIME_ELAPSED covers one rasteriser tile, not the frame"}


def levels_text(levels) -> str:
    return ", ".join(str(n) for n in levels)


def header(info: MachineInfo, result: BenchResult, clock: str) -> list[str]:
    c = result.config
    return ["# Speed against error: flat, Gouraud and Phong shading on the icosphere", "",
            f"- Command: `{info.command}`", f"- Date: {info.date}",
            f"- Machine: {info.cpu_model}, {info.cores} cores, {info.system}",
            f"- GL: {info.gl_renderer}; {info.gl_version}",
            f"- Render size: {c.width}×{c.height} (full run default 640×480; `--size WxH` overrides)",
            f"- Frames: median of {c.frames} after {c.warmup} warm-up; levels {levels_text(c.levels)}; "
            f"uber program timed at levels {levels_text(c.uber_levels)}",
            f"- Cost: {CLOCK_WORDS[clock]}", "",
            "Ground truth is the exact unit sphere, ray-cast per pixel centre and lit in float64. "
            "Each frame is the GPU render of `builtin:icosphere:N` (20·4^N triangles) in 8 bits. "
            "Errors are over the pixels both cover, in 8-bit levels; the silhouette mismatch "
            f"(pixels covered by one only) is apart. Scenes: {_scene_list(result)}. "
            "A mode and level meets a budget when its RMSE meets it on every scene (worst scene).", ""]


def _scene_list(result: BenchResult) -> str:
    names = dict.fromkeys(m.scene for m in result.rows())  # the main sweep's (Blinn's are listed in its section)
    return ", ".join(f"`{n}`" for n in names)


def budget_table(points: list[ModePoint], clock: str) -> list[str]:
    lines = ["## Error budgets: the cheapest mode and level that meets each", "",
             "| RMSE budget (levels) | cheapest | level N | triangles | ms per frame | worst RMSE | max |",
             "|---|---|---|---|---|---|---|"]
    for budget in ERROR_BUDGETS:
        p = cheapest_within(points, budget, clock)
        lines.append(f"| ≤ {budget:g} | none measured meets it | | | | | |" if p is None else
                     f"| ≤ {budget:g} | {p.shading} | {p.level} | {p.triangles} | {p.cost(clock):.3f} "
                     f"| {p.worst_rmse:.2f} | {p.max_error} |")
    return lines + [""]


def mode_table(points: list[ModePoint]) -> list[str]:
    lines = ["## Every mode and level (times: mean over scenes)", "",
             "| mode | N | triangles | wall ms | GPU ms | worst RMSE | mean RMSE | max | > 1 level "
             "| silhouette |", "|---|---|---|---|---|---|---|---|---|---|"]
    for p in sorted(points, key=lambda p: (p.shading, p.level)):
        lines.append(f"| {p.shading} | {p.level} | {p.triangles} | {p.wall_ms:.3f} | {p.gpu_ms:.3f} | "
                     f"{p.worst_rmse:.2f} | {p.mean_rmse:.2f} | {p.max_error} | "
                     f"{100 * p.share_over_1:.1f}% | {100 * p.silhouette_share:.2f}% |")
    return lines + [""]


def pareto_section(points: list[ModePoint], clock: str) -> list[str]:
    front = pareto_front(points, clock)
    items = [f"{p.shading} N={p.level} ({p.cost(clock):.3f} ms, RMSE {p.worst_rmse:.2f})" for p in front]
    return ["## Pareto front (cheapest first)", "", "; ".join(items) + ".", "",
            "![speed against error](speed_vs_error.png)", ""]


def uber_section(result: BenchResult, clock: str) -> list[str]:
    rows = uber_rows(result.measurements)
    diffs = {(u.scene, u.shading, u.level): u.max_difference for u in result.uber_checks}
    lines = ["## Model only what a scene needs: specialised variants against one uber program", "",
             "The uber program (`app/shaders/mesh_uber.glsl`) holds every light type, attenuation "
             "and spot code, all shading modes and two-sidedness behind uniforms, and always runs "
             "a geometry stage. Both programs are timed frame by frame in turn (A B A B …), so a load "
             "that comes and goes on the machine weighs on both alike. Times are the cost clock's "
             "median / best frame, ms. Max Δ is the largest channel difference between their "
             "frames, in levels.", "",
             "| scene | mode | N | triangles | specialised | uber | uber / specialised (median) "
             "| (best) | max Δ |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        s, u = r.specialised.times, r.uber.times
        lines.append(f"| {r.scene} | {r.shading} | {r.level} | {r.triangles} | "
                     f"{s.cost(clock):.3f} / {s.cost(clock, True):.3f} | "
                     f"{u.cost(clock):.3f} / {u.cost(clock, True):.3f} | {r.ratio(clock):.2f}× | "
                     f"{r.ratio(clock, True):.2f}× | {diffs.get((r.scene, r.shading, r.level), '')} |")
    return lines + [""] + _uber_means(rows, clock)


def _uber_means(rows: list[UberRow], clock: str) -> list[str]:
    parts = []
    for mode in dict.fromkeys(r.shading for r in rows):
        ratios = [(r.ratio(clock), r.ratio(clock, True)) for r in rows if r.shading == mode]
        ratios = [pair for pair in ratios if pair[0] > 0 and pair[1] > 0]
        if ratios:
            parts.append(f"{mode} {statistics.geometric_mean(p[0] for p in ratios):.2f}× "
                         f"(best frames {statistics.geometric_mean(p[1] for p in ratios):.2f}×)")
    return ([f"Uber over specialised time, geometric mean per mode: {', '.join(parts)}.", ""]
            if parts else [])


def option_section(result: BenchResult, clock: str) -> list[str]:
    """The cost of each lighting option and mistake against the lecture's program."""
    costs = result.option_costs
    if not costs:
        return []
    lines = ["## Model only what a scene needs: the cost of each option and mistake", "",
             "Each option's program (only its own code added, see `app/shaders/phong.glsl`) timed frame "
             "by frame in turn with the lecture's on `spot/broad` (the spot given a "
             f"{SOFT_EDGE_DEG:g}° soft edge for `soft edge`), in every mode where it acts. Times are the "
             "cost clock's median / best frame, ms. Δ is the largest channel difference from the "
             "lecture's picture, in levels (what the option changes).", "",
             "| option | mode | N | triangles | lecture | with it | ratio (median) | (best) | Δ |",
             "|---|---|---|---|---|---|---|---|---|"]
    for c in costs:
        lines.append(f"| {c.option} | {c.shading} | {c.level} | {c.triangles} | "
                     f"{c.lecture.cost(clock):.3f} / {c.lecture.cost(clock, True):.3f} | "
                     f"{c.with_option.cost(clock):.3f} / {c.with_option.cost(clock, True):.3f} | "
                     f"{c.ratio(clock):.2f}× | {c.ratio(clock, True):.2f}× | {c.max_difference} |")
    return lines + [""]


def blinn_section(result: BenchResult, clock: str) -> list[str]:
    """Speed against error again with the Blinn specular, against Blinn's exact sphere."""
    points = mode_points(result.rows(BLINN))
    if not points:
        return []
    scenes = ", ".join(f"`{n}`" for n in dict.fromkeys(m.scene for m in result.rows(BLINN)))
    intro = ["## Blinn-Phong: speed against error", "",
             "The same sweep with `lighting.specular = \"blinn\"` (same α), against the exact sphere lit "
             f"with the Blinn specular. Scenes: {scenes}.", ""]
    budgets = budget_table(points, clock)[1:]  # under this section's heading
    return intro + ["### Error budgets"] + budgets + ["### Every mode and level"] + mode_table(points)[1:]


def lod_section(result: BenchResult, clock: str) -> list[str]:
    """Each level of detail's speed against its error (app.bench.lod)."""
    costs = result.lod_costs
    if not costs:
        return []
    lines = ["## Levels of detail: speed against error", "",
             "Each level of detail (`render --max-error`, app/mesh/levels.py) of the icosphere and of "
             "a bumpy sphere (the icosphere displaced by seeded waves, normals from its faces), Phong, "
             "on `spot/broad`, timed frame by frame in turn with the full mesh. Times are the cost "
             "clock's median / best frame, ms. Errors are against the full mesh's picture over the "
             "pixels either covers, in 8-bit levels; \"exact sphere\" is the RMSE against the exact "
             "sphere as in the tables above (the icosphere only). Bound: the error model's for this "
             "view (app/render/lod.py); chosen at: the `--max-error` values that draw the level.", "",
             "| mesh | level | triangles | frame | full mesh | level / full (median) | (best) | RMSE | max "
             "| > 1 level | > 2 levels | bound | chosen at | exact sphere RMSE |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in costs:
        chosen = ", ".join(f"{e:g}" for e in c.chosen_at)
        truth = "" if c.truth_rmse != c.truth_rmse else f"{c.truth_rmse:.2f}"
        lines.append(f"| {c.mesh} | {c.level} | {c.triangles} | {c.times.cost(clock):.3f} / "
                     f"{c.times.cost(clock, True):.3f} | {c.full_times.cost(clock):.3f} / "
                     f"{c.full_times.cost(clock, True):.3f} | {c.ratio(clock):.2f}× | {c.ratio(clock, True):.2f}× "
                     f"| {c.rmse:.3f} | {c.max_error} | {100 * c.share_over_1:.3f}% | {100 * c.share_over_2:.3f}% "
                     f"| {c.bound:.2f} | {chosen} | {truth} |")
    return lines + [""]


def markdown(result: BenchResult, info: MachineInfo) -> str:
    clock = cost_clock(result.gl_renderer)
    points = mode_points(result.rows("specialised"))
    sections = (header(info, result, clock) + budget_table(points, clock) + pareto_section(points, clock)
                + mode_table(points) + uber_section(result, clock) + option_section(result, clock)
                + lod_section(result, clock) + blinn_section(result, clock))
    return "\n".join(sections)
