"""Levels of detail: each level's speed against its error, beside the
shading modes' (a row group of the report and a line in the plot).

Each level of a mesh (app.mesh.levels) is timed frame by frame in turn with
the full mesh (A B A B …) and compared with the full mesh's picture (not the
exact sphere: a level is there to look like the mesh it stands for): RMSE
and largest channel difference over the pixels either covers, and the share
of those off by more than 1 and 2 levels. The model's bound for the view
(app.render.lod) stands beside what was measured, and which level
`max_error` 1 and 2 choose.

Two meshes: the icosphere (smooth) and the same sphere displaced by seeded
waves (bumpy, a stand-in for a scanned surface, normals from its faces).
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from app.bench.metrics import image_error
from app.bench.scenes import icosphere as icosphere_spec
from app.bench.timing import FrameTimes
from app.mesh.builtins import icosphere
from app.mesh.levels import Level, levels_of
from app.mesh.model import MeshData
from app.mesh.normals import corner_normals
from app.mesh.prepare import prepare
from app.model.sphere import render_sphere_truth
from app.render.lod import ViewGeometry, shading_bound
from app.render.frame import FrameMatrices
from app.scene.model import MeshSpec, Scene

MESHES = ("icosphere", "bumpy")
BUMPY_SOURCE = "bench:bumpy-sphere:{level}"  # a name no file has: the mesh is made here, adopted by the renderer
CHOSEN_AT = (1.0, 2.0)                       # the max_error values whose choice the report names


@dataclass(frozen=True)
class LodCost:
    """One level of one mesh against the full mesh (level "full": the mesh itself)."""
    mesh: str
    level: str
    triangles: int
    times: FrameTimes
    full_times: FrameTimes
    rmse: float
    max_error: int
    share_over_1: float
    share_over_2: float
    bound: float  # the model's, 8-bit levels (0 for the full mesh)
    chosen_at: tuple[float, ...]  # the CHOSEN_AT values that choose this level
    truth_rmse: float  # against the exact sphere as the shading modes' rows (nan: the bumpy mesh)

    def ratio(self, clock: str, best: bool = False) -> float:
        den = self.full_times.cost(clock, best)
        return self.times.cost(clock, best) / den if den > 0 else float("nan")


def bumpy_positions(level: int) -> tuple[np.ndarray, np.ndarray]:
    """The icosphere's positions, each moved along its radius by twelve seeded
    waves (amplitude about 1 %), and its faces: a stand-in for a scanned surface."""
    sphere = icosphere(level)
    rng = np.random.default_rng(3)
    radius = np.ones(sphere.positions.shape[0])
    for k in range(12):
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        frequency, phase = rng.uniform(2, 9), rng.uniform(0, 6.3)
        radius += 0.04 / (1 + 0.3 * k) * np.sin(frequency * sphere.positions @ direction + phase) / 3
    return sphere.positions * radius[:, None], sphere.faces


def bumpy_sphere(level: int) -> MeshData:
    """bumpy_positions with normals computed from the faces."""
    positions, faces = bumpy_positions(level)
    corners = corner_normals(positions, faces)
    normals = np.zeros_like(positions)
    normals[faces.reshape(-1)] = corners.normals[corners.group.reshape(-1)]
    return MeshData(positions, normals, faces, False,
                    BUMPY_SOURCE.format(level=level))


def lod_case_count(levels: tuple[int, ...]) -> int:
    """Progress lines lod_costs prints: one a mesh and level of detail (full
    included); unknown before the levels are built, so counted as 1 + what a
    sphere of that size gives (a quarter a level down to 2,000 triangles)."""
    from app.mesh.levels import MIN_TRIANGLES, STEP
    count = 0
    for level in levels:
        triangles, steps = 20 * 4 ** level, 0
        while triangles // STEP >= MIN_TRIANGLES:
            triangles //= STEP
            steps += 1
        count += 1 + steps
    return count * len(MESHES)


def lod_costs(bench, base: Scene, levels: tuple[int, ...], frames: int, warmup: int,
              report: Callable[[LodCost], None]) -> list[LodCost]:
    """Every level of detail of both meshes at each icosphere level."""
    costs = []
    for mesh in MESHES:
        for level in levels:
            scene = base.with_(shading="phong", mesh=_spec(bench, mesh, level))
            costs.extend(_mesh_costs(bench, scene, f"{mesh}:{level}", frames, warmup, report))
    return costs


def _spec(bench, mesh: str, level: int) -> MeshSpec:
    if mesh == "icosphere":
        return icosphere_spec(level)  # as the shading modes' rows: the exact sphere is its truth
    spec = MeshSpec(BUMPY_SOURCE.format(level=level))
    if not bench.renderer.holds_mesh(spec):
        bench.renderer.adopt_mesh(spec, prepare(bumpy_sphere(level), normalize=True), None)
    return spec


def _mesh_costs(bench, scene: Scene, name: str, frames: int, warmup: int, report) -> list[LodCost]:
    renderer, target = bench.renderer, bench.target
    full_mesh = renderer.prepared_mesh(scene.mesh)
    levels: tuple[Level | None, ...] = (*levels_of(full_mesh), None)
    chosen = {}
    for max_error in CHOSEN_AT:
        renderer.draw(scene, target.framebuffer, target.viewport, max_error=max_error)
        chosen.setdefault(id(renderer.last_choice.level), []).append(max_error)
    full_image, full_coverage = _picture(bench, scene, None)
    matrices = FrameMatrices.of(scene, full_mesh, target.width, target.height)
    truth = render_sphere_truth(scene, target.width, target.height) if name.startswith("icosphere") else None
    costs = []
    for level in levels:
        draws = [_draw(bench, scene, None), _draw(bench, scene, level)]
        full_times, times = bench.clock.time_interleaved(draws, frames, warmup)
        image, coverage = _picture(bench, scene, level)
        either = coverage | full_coverage
        diff = np.abs(image[either].astype(np.int32) - full_image[either].astype(np.int32))
        worst = diff.max(axis=1) if diff.size else np.zeros(0, np.int32)
        bound = 0.0 if level is None else shading_bound(scene, level, ViewGeometry.of(scene, level, matrices,
                                                                                 target.height))
        costs.append(LodCost(name, "full" if level is None else f"{level.triangles:,}",
                             full_mesh.faces.shape[0] if level is None else level.triangles, times, full_times,
                             float(np.sqrt(np.mean(diff.astype(np.float64) ** 2))) if diff.size else 0.0,
                             int(worst.max(initial=0)), float(np.mean(worst > 1)) if worst.size else 0.0,
                             float(np.mean(worst > 2)) if worst.size else 0.0, bound,
                             tuple(chosen.get(id(level), ())),
                             float("nan") if truth is None else image_error(image, coverage, *truth).rmse))
        report(costs[-1])
    renderer.forced_level = None
    return costs


def _draw(bench, scene: Scene, level: Level | None):
    renderer, target = bench.renderer, bench.target

    def frame():
        renderer.forced_level = level
        renderer.draw(scene, target.framebuffer, target.viewport)
    return frame


def _picture(bench, scene: Scene, level: Level | None) -> tuple[np.ndarray, np.ndarray]:
    _draw(bench, scene, level)()
    bench.renderer.forced_level = None
    return bench.target.read_colour(), bench.target.read_coverage()
