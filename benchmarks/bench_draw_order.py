"""What the GPU copy's order is worth (measured, never asserted).

    .venv/bin/python benchmarks/bench_draw_order.py [--frames 20] [--rounds 3] [--levels 5 6 7 8]

The bench_vtk scene (1280x720, Phong, one spot light, icospheres) drawn by
`HeadlessRenderer.render` with the mesh's GPU copy held in one layout:

- file: the mesh's own triangle order (the icosphere's subdivision order,
  which reuses no shaded vertex), indices 16-bit where they fit;
- cache-32: vertex-cache order (meshoptimizer) with 32-bit indices;
- cache: vertex-cache order (meshoptimizer), 16-bit indices where they fit
  (what the core uses with the `fast` extra installed);
- curve: the numpy-only Morton-curve order, 16-bit indices where they fit
  (what the core uses without it).

Each layout runs in its own process, the processes alternating `--rounds`
times; the table gives the best median wall time per frame and the best
CPU time per frame (all threads: llvmpipe shades on the calling thread and
rasterises on its own, so CPU time is steadier than wall time on a shared
machine), and the time the reordering took.
"""
from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.bench_vtk import HEIGHT, LEVELS, WARM_UP, WIDTH, scene_for  # noqa: E402

LAYOUTS = ("file", "cache-32", "cache", "curve")


def layout(name: str, mesh):
    from app.render.draw_order import DrawOrder, curve_order, file_order, meshoptimizer_order
    count = mesh.positions.shape[0]
    if name == "file":
        return file_order(mesh.faces, count)
    if name == "curve":
        return curve_order(mesh.faces, mesh.positions)
    order = meshoptimizer_order(mesh.faces, count)
    if name == "cache-32":
        return DrawOrder(order.indices.astype(np.uint32), order.vertices)
    return order


def worker(name: str, levels, frames: int) -> dict:
    from app.render.headless import HeadlessRenderer
    result = {}
    with HeadlessRenderer(WIDTH, HEIGHT) as core:
        for level in levels:
            scene = scene_for(level)
            gpu = core.renderer.gpu_mesh(scene.mesh)
            gpu.auto_reorder = False
            start = time.perf_counter()
            gpu.relayout(layout(name, gpu.mesh))
            reorder_s = time.perf_counter() - start
            for _ in range(WARM_UP):
                core.render(scene)
            walls, cpu_start = [], time.process_time()
            for _ in range(frames):
                start = time.perf_counter()
                core.render(scene)
                walls.append(time.perf_counter() - start)
            cpu_ms = 1000.0 * (time.process_time() - cpu_start) / frames
            result[str(level)] = (1000.0 * statistics.median(walls), cpu_ms, reorder_s)
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=20)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--levels", type=int, nargs="+", default=list(LEVELS))
    parser.add_argument("--worker", choices=LAYOUTS, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        print(json.dumps(worker(args.worker, args.levels, args.frames)))
        return
    runs = {name: [] for name in LAYOUTS}
    for round_ in range(args.rounds):
        for name in LAYOUTS:
            command = [sys.executable, __file__, "--worker", name, "--frames", str(args.frames),
                       "--levels", *map(str, args.levels)]
            done = subprocess.run(command, check=True, capture_output=True, text=True)
            runs[name].append(json.loads(done.stdout.strip().splitlines()[-1]))
            print(f"round {round_ + 1}: {name}: {runs[name][-1]}", file=sys.stderr, flush=True)
    head = " | ".join(f"{n} wall / CPU (ms)" for n in LAYOUTS)
    lines = [f"| triangles | {head} | reorder (s) |", "|---:|" + "---:|" * (len(LAYOUTS) + 1)]
    for level in args.levels:
        cells = []
        for name in LAYOUTS:
            wall = min(r[str(level)][0] for r in runs[name])
            cpu = min(r[str(level)][1] for r in runs[name])
            cells.append(f"{wall:.1f} / {cpu:.1f}")
        reorder = min(r[str(level)][2] for r in runs["cache"])
        lines.append(f"| {20 * 4 ** level:,} | {' | '.join(cells)} | {reorder:.2f} |")
    print("\n".join(lines))
    print(f"\nBest of {args.rounds} rounds, median of {args.frames} frames each after {WARM_UP} warm-up frames.")


if __name__ == "__main__":
    main()
