"""One measurement: a scene at one icosphere level and shading mode, drawn by
the specialised or the uber program, timed and compared with the truth."""
from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from app.bench.metrics import ImageError, image_error, max_level_difference
from app.bench.scenes import BenchScene, at, icosphere
from app.bench.target import BenchTarget
from app.bench.timing import FrameClock, FrameTimes
from app.bench.uber import draw_uber
from app.model.sphere import render_sphere_truth
from app.render.context import max_framebuffer_size
from app.render.current import made_current, new_headless_context, release_all
from app.render.headless import check_image_size
from app.render.renderer import Renderer

PAIRED = "specialised-paired"  # the specialised program timed in turn with the uber one
BLINN = "blinn"  # the specialised program on the Blinn-specular sweep


@dataclass(frozen=True)
class Measurement:
    """A row of the report."""
    scene: str
    light: str
    material: str
    shininess: float
    program: str
    shading: str
    level: int
    triangles: int
    width: int
    height: int
    times: FrameTimes
    error: ImageError


class Bench:
    """GL resources for a run: a context (its own unless given), a renderer
    whose mesh and program caches last the run, the target and a clock."""

    def __init__(self, width: int, height: int, ctx: moderngl.Context | None = None):
        self._owns_ctx = ctx is None
        self.ctx = ctx or new_headless_context()
        with made_current(self.ctx):  # moderngl draws with the current context (app.render.current)
            check_image_size(width, height, max_framebuffer_size(self.ctx))
            self.renderer = Renderer(self.ctx)
            self.target = BenchTarget(self.ctx, width, height)
            self.clock = FrameClock(self.ctx)
        self._truths: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    def truth(self, bench_scene: BenchScene) -> tuple[np.ndarray, np.ndarray]:
        """(colour, coverage) of the analytic sphere, computed once per scene."""
        if bench_scene.name not in self._truths:
            self._truths[bench_scene.name] = render_sphere_truth(
                bench_scene.scene, self.target.width, self.target.height)
        return self._truths[bench_scene.name]

    def draw(self, bench_scene: BenchScene, shading: str, level: int, program: str = "specialised"):
        """Draw one frame; returns the function that draws it again."""
        scene = at(bench_scene, shading, level)
        fbo, viewport = self.target.framebuffer, self.target.viewport
        if program == "uber":
            def frame():
                draw_uber(self.renderer, scene, fbo, viewport)
        else:
            def frame():
                self.renderer.draw(scene, fbo, viewport)
        frame()
        return frame

    def scene_at(self, scene, shading: str, level: int):
        """Any scene with the bench icosphere at `level`, in `shading`."""
        return scene.with_(shading=shading, mesh=icosphere(level))

    def scene_draw(self, scene):
        """A function that draws `scene` (specialised program) into the target."""
        fbo, viewport = self.target.framebuffer, self.target.viewport
        return lambda: self.renderer.draw(scene, fbo, viewport)

    def image(self, bench_scene: BenchScene, shading: str, level: int, program: str = "specialised"):
        """(H×W×3 uint8 frame, coverage mask)."""
        with made_current(self.ctx):
            self.draw(bench_scene, shading, level, program)
            return self.target.read_colour(), self.target.read_coverage()

    def measure(self, bench_scene: BenchScene, shading: str, level: int, program: str,
                frames: int, warmup: int) -> Measurement:
        """Time `frames` frames, then compare the last with the truth."""
        with made_current(self.ctx):
            frame = self.draw(bench_scene, shading, level, program)
            times = self.clock.time(frame, frames, warmup)
            image, coverage = self.target.read_colour(), self.target.read_coverage()
        return self._row(bench_scene, shading, level, program, times, image, coverage)

    def measure_pair(self, bench_scene: BenchScene, shading: str, level: int,
                     frames: int, warmup: int) -> tuple[Measurement, Measurement, int]:
        """The specialised and the uber program timed frame by frame in turn:
        (specialised row, uber row, largest channel difference of their frames)."""
        with made_current(self.ctx):
            draws = [self.draw(bench_scene, shading, level, p) for p in ("specialised", "uber")]
            times = self.clock.time_interleaved(draws, frames, warmup)
            rows, images = [], []
            for program, label, t in zip(("specialised", "uber"), (PAIRED, "uber"), times):
                image, coverage = self.image(bench_scene, shading, level, program)
                rows.append(self._row(bench_scene, shading, level, label, t, image, coverage))
                images.append(image)
        return rows[0], rows[1], max_level_difference(*images)

    def _row(self, bench_scene: BenchScene, shading: str, level: int, program: str,
             times: FrameTimes, image: np.ndarray, coverage: np.ndarray) -> Measurement:
        error = image_error(image, coverage, *self.truth(bench_scene))
        scene = at(bench_scene, shading, level)
        triangles = self.renderer.prepared_mesh(scene.mesh).data.triangle_count
        return Measurement(bench_scene.name, bench_scene.light, bench_scene.material,
                           scene.material.shininess, program, shading, level, triangles,
                           self.target.width, self.target.height, times, error)

    def close(self) -> None:
        release_all(self.ctx, (self.target, self.renderer), self._owns_ctx)

    def __enter__(self) -> "Bench":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
