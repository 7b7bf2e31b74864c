"""What each lighting option and classic mistake costs: the report's sphere
drawn with the lecture's program and with the option's, timed frame by frame
in turn (A B A B …), in every mode where the option acts. Also how much it
changes the picture (largest channel difference, in levels)."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

from app.bench.metrics import max_level_difference
from app.bench.timing import FrameTimes
from app.scene.light_types import has_active_cone
from app.scene.model import MISTAKE_MODES, OPENGL1, SHADING_MODES, Scene

SOFT_EDGE_DEG = 6.0  # of the bench spot's 16° cone


def _with_lighting(**changes) -> Callable[[Scene], Scene]:
    return lambda scene: scene.with_(lighting=replace(scene.lighting, **changes))


def _soft_edge(scene: Scene) -> Scene:
    return scene.with_(lights=tuple(replace(l, edge_deg=SOFT_EDGE_DEG) if has_active_cone(l) else l
                                    for l in scene.lights))


# name -> (the scene with the option, the modes where it acts)
OPTION_CASES: dict[str, tuple[Callable[[Scene], Scene], tuple[str, ...]]] = {
    "specular blinn": (_with_lighting(specular="blinn"), SHADING_MODES),
    "viewer infinite": (_with_lighting(viewer="infinite"), SHADING_MODES),
    "ambient attenuated": (_with_lighting(ambient_attenuated=True), SHADING_MODES),
    "opengl1 (all four)": (lambda s: s.with_(lighting=OPENGL1), SHADING_MODES),
    "soft edge": (_soft_edge, SHADING_MODES),
    "output srgb": (_with_lighting(output="srgb"), SHADING_MODES),
    "dither": (_with_lighting(dither=True), SHADING_MODES),
    **{f"mistake {m}": (_with_lighting(mistakes=(m,)), modes) for m, modes in MISTAKE_MODES.items()},
}


@dataclass(frozen=True)
class OptionCost:
    """One option in one mode at one level, against the lecture's program."""
    option: str
    shading: str
    level: int
    triangles: int
    lecture: FrameTimes
    with_option: FrameTimes
    max_difference: int  # levels, the option's frame against the lecture's

    def ratio(self, clock: str, best: bool = False) -> float:
        den = self.lecture.cost(clock, best)
        return self.with_option.cost(clock, best) / den if den > 0 else float("nan")


def option_case_count(levels: tuple[int, ...]) -> int:
    """How many measurements option_costs makes."""
    return sum(len(modes) for _, modes in OPTION_CASES.values()) * len(levels)


def option_costs(bench, base: Scene, levels: tuple[int, ...], frames: int, warmup: int,
                 report: Callable[[OptionCost], None]) -> list[OptionCost]:
    """Every option case × mode × level on `base` (a scene with a spot light)."""
    costs = []
    for name, (apply, modes) in OPTION_CASES.items():
        for shading in modes:
            for level in levels:
                lecture = bench.scene_at(base, shading, level)
                costs.append(_measure(bench, name, lecture, apply(lecture), shading, level, frames, warmup))
                report(costs[-1])
    return costs


def _measure(bench, name: str, lecture: Scene, option: Scene, shading: str, level: int,
             frames: int, warmup: int) -> OptionCost:
    draws = [bench.scene_draw(lecture), bench.scene_draw(option)]
    lecture_times, option_times = bench.clock.time_interleaved(draws, frames, warmup)
    images = []
    for draw in draws:
        draw()
        images.append(bench.target.read_colour())
    triangles = bench.renderer.prepared_mesh(lecture.mesh).data.triangle_count
    return OptionCost(name, shading, level, triangles, lecture_times, option_times, max_level_difference(*images))
