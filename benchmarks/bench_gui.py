"""Cost of a GUI frame against the core's frame (measured, never asserted).

    .venv/bin/python benchmarks/bench_gui.py [--frames 40] [--out FILE.md]

Opens the real window at 1280x720 (on $DISPLAY, or on a private Xvfb when
there is none) and, on the window's own GL context, times:

- core: Renderer.draw of the scene into an offscreen target the size of the
  window's 3D view, then ctx.finish(): what the render command pays per frame;
- GUI idle: one whole window frame (panels, 3D view, light markers, ImGui
  draw, buffer swap) with no input, then ctx.finish();
- the GL timer queries the window shows (GPU 3D and UI spans).

for the default scene (teapot, 16k triangles) and builtin:icosphere:7 (327k),
MSAA off and 4x. Wall times are medians of --frames frames after warm-up.
Under llvmpipe the timer queries see only part of the work (rasterisation
runs on worker threads after the query ends): read the wall times.
"""
from __future__ import annotations

import argparse
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

SCENES = {"default (teapot)": "builtin:teapot", "icosphere:7": "builtin:icosphere:7"}


def private_display():
    """Start Xvfb when there is no display; returns the server process or None."""
    if os.environ.get("DISPLAY"):
        return None
    if shutil.which("Xvfb") is None:
        sys.exit("bench_gui: no DISPLAY and no Xvfb to make one")
    number = next(n for n in range(150, 200) if not Path(f"/tmp/.X11-unix/X{n}").exists())
    server = subprocess.Popen(["Xvfb", f":{number}", "-nolisten", "tcp", "-screen", "0", "1600x1000x24"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(200):
        if Path(f"/tmp/.X11-unix/X{number}").exists():
            break
        time.sleep(0.05)
    os.environ["DISPLAY"] = f":{number}"
    return server


def median_ms(action, ctx, frames: int) -> float:
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        action()
        ctx.finish()
        times.append((time.perf_counter() - start) * 1e3)
    return statistics.median(times)


def measure(config, source: str, msaa: int, frames: int) -> dict:
    from app.render.targets import OffscreenTarget
    from app.ui.window.main import run_frames

    state = config.state
    scene = replace(state.scene, mesh=replace(state.scene.mesh, source=source))
    config.state = state.with_(scene=scene, mesh=config.host.mesh_info(scene.mesh),
                               settings=replace(state.settings, msaa_samples=msaa))
    run_frames(config, 10, pace=False)  # compile, upload, fill the timer queries
    _, _, width, height = config.layout.viewport()
    target = OffscreenTarget(config.ctx, width, height, samples=msaa)
    renderer = config.view.renderer
    core = median_ms(lambda: (renderer.draw(scene, target.framebuffer, target.viewport), target.resolve()),
                     config.ctx, frames)
    target.release()
    gui = median_ms(lambda: run_frames(config, 1, pace=False), config.ctx, frames)
    timer = config.view.timer
    return {"core": core, "gui": gui, "gpu_scene": timer.ms("scene"), "gpu_ui": timer.ms("ui"),
            "size": (width, height), "triangles": config.state.mesh.triangles}


def report(rows, renderer_name: str) -> str:
    lines = [f"GUI frame vs core frame, window 1280x720, {renderer_name}, {platform.processor() or platform.machine()}",
             "", "| scene | triangles | MSAA | 3D view | core frame (ms) | GUI idle frame (ms) | GUI - core (ms) "
             "| timer query 3D / UI (ms) |", "|---|---|---|---|---|---|---|---|"]
    for name, msaa, r in rows:
        w, h = r["size"]
        lines.append(f"| {name} | {r['triangles']:,} | {msaa or 'off'} | {w}x{h} | {r['core']:.1f} | "
                     f"{r['gui']:.1f} | {r['gui'] - r['core']:.1f} | {r['gpu_scene']:.1f} / {r['gpu_ui']:.1f} |")
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=40)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    server = private_display()
    home = tempfile.mkdtemp(prefix="bench_gui_")
    os.environ["XDG_CONFIG_HOME"] = home  # never touch the user's session
    try:
        from app.ui.window.main import initial_state, open_window
        state, saved = initial_state(None, None, None)
        config = open_window(state.with_(show_help=False), saved)
        try:
            rows = [(name, msaa, measure(config, source, msaa, args.frames))
                    for name, source in SCENES.items() for msaa in (0, 4)]
            text = report(rows, config.ctx.info["GL_RENDERER"])
        finally:
            config.shutdown()
            config.wnd.close()
            config.wnd.destroy()
    finally:
        if server:
            server.terminate()
        shutil.rmtree(home, ignore_errors=True)
    print(text)
    if args.out:
        args.out.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
