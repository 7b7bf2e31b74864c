"""Levels of detail: each level's frame against the full mesh's, and its error
(measured, never asserted).

    .venv/bin/python benchmarks/bench_lod.py [--frames 20] [--rounds 3] [--meshes icosphere:7 icosphere:8 bumpy:7 bumpy:8]

The bench_vtk scene (1280x720, Phong, one spot light, emerald, camera at
(0, 0.4, 2.6)) drawn by `HeadlessRenderer.render` (the frame ends in a numpy
array) with each level of detail of each mesh (app/mesh/levels.py) and with
the full mesh, frame by frame in turn (A B A B …) so that a load that comes
and goes weighs on both alike; each round's median, the best round kept.

Meshes: `icosphere:N` (the builtin, smooth) and `bumpy:N` (the same sphere
displaced by seeded waves, normals from its faces: app.bench.lod.bumpy_sphere,
a stand-in for a scanned surface). Per level: triangles, frame (ms), its
ratio to the full mesh's frame, the error against the full mesh's picture
over the pixels either covers (largest channel difference, RMSE, share of
those pixels off by more than 1 and 2 levels), the error model's bound for
this view, and which `--max-error` values choose it; per mesh, how long the
levels took to build (once per mesh).
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.bench_vtk import HEIGHT, SPOT, WIDTH, CAMERA, WARM_UP  # noqa: E402
from app.scene.model import ImageSize, MeshSpec, Scene  # noqa: E402

MESHES = ("icosphere:7", "icosphere:8", "bumpy:7", "bumpy:8")
CHOSEN_AT = (1.0, 2.0, 4.0)


def scene_of(spec: MeshSpec) -> Scene:
    return Scene(mesh=spec, lights=(SPOT,), camera=CAMERA, image=ImageSize(WIDTH, HEIGHT))


def spec_for(core, name: str) -> MeshSpec:
    kind, level = name.split(":")
    if kind == "icosphere":
        return MeshSpec(f"builtin:icosphere:{level}")
    from app.bench.lod import BUMPY_SOURCE, bumpy_sphere
    from app.mesh.prepare import prepare
    spec = MeshSpec(BUMPY_SOURCE.format(level=level))
    core.renderer.adopt_mesh(spec, prepare(bumpy_sphere(int(level)), normalize=True), None)
    return spec


def mesh_rows(core, name: str, frames: int, rounds: int) -> tuple[list[str], float]:
    from app.mesh.levels import levels_of
    from app.render.frame import FrameMatrices
    from app.render.lod import ViewGeometry, shading_bound
    renderer = core.renderer
    scene = scene_of(spec_for(core, name))
    full_mesh = renderer.prepared_mesh(scene.mesh)
    start = time.perf_counter()
    levels = levels_of(full_mesh)
    build_s = time.perf_counter() - start
    chosen = {}
    for max_error in CHOSEN_AT:
        core.render(scene, max_error=max_error)
        chosen.setdefault(id(renderer.last_choice.level), []).append(max_error)
    renderer.forced_level = None
    full_image = core.render(scene).astype(np.int32)
    full_cover = np.any(full_image != np.round(np.multiply(scene.background, 255)).astype(np.int32), axis=2)
    matrices = FrameMatrices.of(scene, full_mesh, WIDTH, HEIGHT)
    rows = []
    for level in (*levels, None):
        level_ms, full_ms = alternating(core, scene, level, frames, rounds)
        renderer.forced_level = level
        image = core.render(scene).astype(np.int32)
        renderer.forced_level = None
        cover = np.any(image != np.round(np.multiply(scene.background, 255)).astype(np.int32), axis=2)
        either = cover | full_cover
        worst = np.abs(image - full_image)[either].max(axis=1)
        rmse = float(np.sqrt(np.mean((image - full_image)[either].astype(np.float64) ** 2)))
        bound = 0.0 if level is None else shading_bound(scene, level, ViewGeometry.of(scene, level, matrices, HEIGHT))
        triangles = full_mesh.faces.shape[0] if level is None else level.triangles
        rows.append(f"| {name} | {'full' if level is None else 'level'} | {triangles:,} | {level_ms:.1f} | "
                    f"{full_ms:.1f} | {level_ms / full_ms:.2f} | {int(worst.max(initial=0))} | {rmse:.3f} | "
                    f"{100 * np.mean(worst > 1):.3f}% | {100 * np.mean(worst > 2):.3f}% | {bound:.2f} | "
                    f"{', '.join(f'{e:g}' for e in chosen.get(id(level), []))} |")
    return rows, build_s


def alternating(core, scene: Scene, level, frames: int, rounds: int) -> tuple[float, float]:
    """(level frame, full frame) ms: best over rounds of the median of `frames`, in turn."""
    renderer = core.renderer
    best = [float("inf"), float("inf")]
    for _ in range(rounds):
        samples = ([], [])
        for k in range(WARM_UP + frames):
            for which, drawn in enumerate((level, None)):
                renderer.forced_level = drawn
                start = time.perf_counter()
                core.render(scene)
                if k >= WARM_UP:
                    samples[which].append(time.perf_counter() - start)
        renderer.forced_level = None
        best = [min(b, 1000 * statistics.median(s)) for b, s in zip(best, samples)]
    return best[0], best[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=20)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--meshes", nargs="+", default=list(MESHES))
    args = parser.parse_args()
    from app.render.headless import HeadlessRenderer
    lines = ["| mesh | drawn | triangles | frame (ms) | full mesh's frame, in turn (ms) | frame / full | "
             "max error (levels) | RMSE (levels) | > 1 level | > 2 levels | model's bound | chosen at --max-error |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    builds = []
    with HeadlessRenderer(WIDTH, HEIGHT) as core:
        for name in args.meshes:
            rows, build_s = mesh_rows(core, name, args.frames, args.rounds)
            lines += rows
            builds.append(f"{name} {build_s:.2f} s")
            print(f"{name}: done", file=sys.stderr, flush=True)
        gl = f"{core.ctx.info['GL_RENDERER']}, {core.ctx.info['GL_VERSION']}"
    lines += ["", f"{WIDTH}x{HEIGHT}; best of {args.rounds} rounds of a median of {args.frames} frames in turn "
              f"(after {WARM_UP} warm-up); errors against the full mesh's picture over the pixels either covers. "
              f"Levels built in: {'; '.join(builds)}. GL: {gl}; load average at the end: "
              f"{', '.join(f'{x:.2f}' for x in os.getloadavg())}."]
    print("\n".join(lines))


if __name__ == "__main__":
    main()
