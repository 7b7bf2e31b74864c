"""Loads and start-up, each timed as a whole process (measured, never asserted).

    .venv/bin/python benchmarks/bench_startup.py [--runs 3]

1. A 1.3M-triangle OBJ with per-vertex normals (icosphere:8 moved to
   x, y, z = 1000, 104 MB): `lighting-explorer render` from process start to
   the PNG written, against `trimesh.load(path, process=False)` in a fresh
   interpreter, the two alternating `--runs` times; best run of each.
2. The window: process start to the first frame of the default scene drawn
   (the first-start teapot, a fresh config folder, on $DISPLAY or a private
   Xvfb), and to a window with no frame yet, best of `--runs`.
3. `lighting-explorer render` of the default scene (800x600 teapot) and a
   bare `python -c "import app.cli"`, best of `--runs`.

The project's bytecode is written first, as install.sh writes it.
"""
from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.bench_core import write_obj  # noqa: E402
from benchmarks.bench_gui import compile_project, private_display  # noqa: E402

EXE = Path(sys.executable).with_name("lighting-explorer")
# The window, started as app.ui.main.run_window starts it, stopped after its
# first frame has been drawn (ctx.finish) and shown (swap).
FIRST_FRAME = """
import os, sys, time
from app.ui.window.main import initial_state, open_window, run_frames
state, saved = initial_state(None, None, None)
config = open_window(state, saved)
opened = time.time()
run_frames(config, 1, pace=False)
config.ctx.finish()
print(opened, time.time(), config.state.scene.mesh.source, flush=True)
os._exit(0)
"""


def timed(command: list[str], env=None) -> tuple[float, str]:
    start, cpu = time.time(), _children_cpu()
    done = subprocess.run(command, check=True, capture_output=True, text=True, env=env)
    CPU_SECONDS.append(_children_cpu() - cpu)
    return time.time() - start, done.stdout


# CPU seconds (user + system) of each timed process, in order: steadier than
# wall time on a shared machine, and what a quiet machine's wall time nears.
CPU_SECONDS: list[float] = []


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def bench_obj_load(runs: int, folder: Path) -> tuple[float, float]:
    obj = folder / "sphere-1.3M.obj"
    write_obj(obj, with_normals=True)
    scene = folder / "big.json"
    scene.write_text('{"mesh": {"source": "%s"}}' % obj)
    ours, theirs, ours_cpu, theirs_cpu = [], [], [], []
    for _ in range(runs):
        ours.append(timed([str(EXE), "render", str(scene), "--out", str(folder / "big.png")])[0])
        ours_cpu.append(CPU_SECONDS[-1])
        theirs.append(timed([sys.executable, "-c",
                             f"import trimesh; trimesh.load({str(obj)!r}, process=False)"])[0])
        theirs_cpu.append(CPU_SECONDS[-1])
        print(f"render {ours[-1]:.2f} s ({ours_cpu[-1]:.2f} CPU), trimesh.load {theirs[-1]:.2f} s "
              f"({theirs_cpu[-1]:.2f} CPU)", file=sys.stderr, flush=True)
    return min(ours), min(theirs), min(ours_cpu), min(theirs_cpu)


def bench_window(runs: int, folder: Path) -> tuple[float, float]:
    server = private_display()
    try:
        firsts, opens, cpus = [], [], []
        for run in range(runs):
            env = dict(os.environ, XDG_CONFIG_HOME=str(folder / f"config-{run}"))
            start = time.time()
            _, out = timed([sys.executable, "-c", FIRST_FRAME], env=env)
            opened, drawn, source = out.split()
            assert source == "builtin:teapot", source
            opens.append(float(opened) - start)
            firsts.append(float(drawn) - start)
            cpus.append(CPU_SECONDS[-1])
            print(f"window open {opens[-1]:.2f} s, first frame {firsts[-1]:.2f} s ({cpus[-1]:.2f} CPU)",
                  file=sys.stderr, flush=True)
        return min(firsts), min(opens), min(cpus)
    finally:
        if server is not None:
            server.terminate()


def bench_small(runs: int, folder: Path) -> tuple[float, float]:
    scene = folder / "default.json"
    scene.write_text("{}")
    render = min(timed([str(EXE), "render", str(scene), "--out", str(folder / "o.png")])[0] for _ in range(runs))
    imports = min(timed([sys.executable, "-c", "import app.cli"])[0] for _ in range(runs))
    return render, imports


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    compile_project()  # each process starts as after install.sh
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        ours, theirs, ours_cpu, theirs_cpu = bench_obj_load(args.runs, folder)
        first, opened, first_cpu = bench_window(args.runs, folder)
        small, imports = bench_small(args.runs, folder)
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print("\n".join([
        "| what (whole process, best of %d) | seconds | CPU seconds |" % args.runs, "|---|---:|---:|",
        f"| `lighting-explorer render` of the 1.3M-triangle OBJ, start to PNG | {ours:.2f} | {ours_cpu:.2f} |",
        f"| `trimesh.load(path, process=False)` of the same file | {theirs:.2f} | {theirs_cpu:.2f} |",
        f"| ratio render / trimesh.load | {ours / theirs:.2f} | {ours_cpu / theirs_cpu:.2f} |",
        f"| window: start to the window open | {opened:.2f} | |",
        f"| window: start to the first frame of the default scene drawn | {first:.2f} | {first_cpu:.2f} |",
        f"| `lighting-explorer render` of the default scene (800x600 teapot) | {small:.2f} | |",
        f"| `python -c \"import app.cli\"` | {imports:.2f} | |",
        "", f"Load average at the end: {load}.",
    ]))


if __name__ == "__main__":
    main()
