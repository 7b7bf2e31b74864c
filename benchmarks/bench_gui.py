"""The window's frame against the render core's, and the window's start-up
(measured, never asserted).

    .venv/bin/python benchmarks/bench_gui.py [--frames 20] [--repeats 3] [--startups 5]
                                             [--out FILE.md] [--docs docs/benchmarks.md]

Opens the real window at 1280x720 (on $DISPLAY, or on a private Xvfb when
there is none) and, on the window's own GL context, times for the default
scene (teapot, 16k triangles), builtin:icosphere:7 (328k) and
builtin:icosphere:8 (1.3M), MSAA off:

- core: Renderer.draw into an offscreen target of the 3D view's size, then
  ctx.finish(), of a camera one orbit step on (untimed) from the last one
  drawn, so that, as in an orbit frame, its uniforms are worked out and
  written; "core + read" adds reading the picture into a numpy array (a
  frame of the render command, as the issue defines one);
- window idle: one whole window frame (panels, 3D view, ImGui, swap) with no
  input, then ctx.finish();
- window orbit: the same while the camera orbits, driven as a user drags:
  one press of the left button in the 3D view, then the pointer's moves
  through the window's own event handlers (6 px a frame, back and forth;
  the panels unchanged), which leave ImGui out of the frames whose panels
  would be the last frame's (app/ui/window/still_panels.py); "ImGui every
  frame" is the same drag with the panels built in every frame, as before;
  the orbit is drawn exact ("Exact while dragging", as before levels of
  detail), and "orbit, levels of detail" is the same drag with the View
  panel's default (a level within 2 levels of the full mesh's picture; the
  levels built before the timing), its triangles the median drawn, and
  "exact orbit / LOD orbit" how many times the frame rate it gives;
- slider: the same while the material's shininess changes every frame (what
  dragging its slider does: the panels and the scene change), and that
  frame's parts, each between two ctx.finish(): the scene drawn (core), its
  picture copied into the window (view copy), ImGui rasterised into the
  panels' picture (UI raster), that picture's changed boxes copied into the
  window and what ImGui draws over the view (UI composite), the rest
  (Python, showing the frame);
- the window as before the caches (everything drawn every frame), idle.

Each case runs --frames frames, the cases taking turns frame by frame (the
machine is shared: a load that comes and goes weighs on all alike); its
number is the median of its frames, and the minimum of that over --repeats
rounds. The cases that need no button held (idle, slider, before the
caches) take turns first, then, with the button held down in the view, the
core, the orbit and the core + read.

Start-up: a fresh process opens the window with the default scene and draws
and swaps its first frame, the project's bytecode written as install.sh
writes it; the time from before the process is spawned to
that swap (CLOCK_MONOTONIC, shared by both processes), minimum and median of
--startups runs; and the largest imports of one start (python -X importtime).
"""
from __future__ import annotations

import argparse
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

SCENES = {"default (teapot)": "builtin:teapot", "icosphere:7": "builtin:icosphere:7",
          "icosphere:8": "builtin:icosphere:8"}
BEGIN, END = "<!-- bench_gui: begin -->", "<!-- bench_gui: end -->"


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


# -- frames -------------------------------------------------------------------

def frame_ms(ctx, action, before=None) -> float:
    """One `action` (after the untimed `before`) to ctx.finish(), in ms."""
    if before is not None:
        before()
    ctx.finish()
    start = time.perf_counter()
    action()
    ctx.finish()
    return (time.perf_counter() - start) * 1e3


class Cases:
    """The timed cases of one scene, on one open window."""

    def __init__(self, config, source: str):
        from app.render.targets import OffscreenTarget

        state = config.state
        scene = replace(state.scene, mesh=replace(state.scene.mesh, source=source))
        # The orbit exact (the core's draw, as before levels of detail); the
        # orbit_lod case drags with the View panel's default error instead.
        self.exact = replace(state.settings, msaa_samples=0, exact_while_dragging=True)
        config.state = state.with_(scene=scene, mesh=config.host.mesh_info(scene.mesh), settings=self.exact)
        self.config, self.ctx = config, config.ctx
        self.window_frames(10)  # compile, upload, settle the status line
        self._build_levels()
        self.lod_triangles = []  # what each orbit_lod frame drew
        _, _, width, height = config.layout.viewport()
        self.size, self.triangles = (width, height), config.state.mesh.triangles
        self.target = OffscreenTarget(config.ctx, width, height)
        x, y, w, h = config.layout.view_rect  # window units, y down
        self.pointer, self.step = [x + w / 2, y + h / 2], 0
        self.caches = (config.view.cached, config.gui.layer)
        self.left_out = 0  # orbit frames that left ImGui out

    def _build_levels(self) -> None:
        """The mesh's levels of detail, built before any timing (a user's first drag builds them)."""
        from app.mesh.levels import cached_levels
        levels = self.config.levels
        mesh = self.config.view.renderer.prepared_mesh(self.config.state.scene.mesh)
        levels.want(mesh)
        while levels.busy or cached_levels(mesh) is None:
            time.sleep(0.05)

    def window_frames(self, count: int) -> None:
        from app.ui.window.main import run_frames
        run_frames(self.config, count, pace=False)

    # -- the drag, as the window's event handlers get it -----------------------

    def press(self) -> None:
        from app.ui.view.input import LEFT
        self.config.on_mouse_position_event(*self.pointer, 0, 0)
        self.config.on_mouse_press_event(*self.pointer, LEFT)
        self.window_frames(3)  # ImGui takes the press in (and finds the click outside its windows)

    def release(self) -> None:
        from app.ui.view.input import LEFT
        self.config.on_mouse_release_event(*self.pointer, LEFT)
        self.window_frames(3)

    def _orbit_step(self) -> None:
        """The pointer 6 px on, back and forth (it stays in the view)."""
        self.step += 1
        dx = 6.0 if self.step % 2 else -6.0
        self.pointer[0] += dx
        self.config.on_mouse_drag_event(*self.pointer, dx, 0.0)

    # -- the cases -------------------------------------------------------------

    def _core_frame(self, read: bool) -> None:
        self.config.view.renderer.draw(self.config.state.scene, self.target.framebuffer, self.target.viewport)
        if read:
            self.target.read()

    def core(self) -> float:
        # A camera the renderer has not drawn (one orbit step first, untimed),
        # as in an orbit frame: the frame's matrices and uniforms are worked
        # out and written, not found already written.
        return frame_ms(self.ctx, lambda: self._core_frame(False), self._orbit_step)

    def core_read(self) -> float:
        return frame_ms(self.ctx, lambda: self._core_frame(True), self._orbit_step)

    def idle(self) -> float:
        return frame_ms(self.ctx, lambda: self.window_frames(1))

    def orbit(self) -> float:
        gui = self.config.gui
        before = gui.frames_left_out
        ms = frame_ms(self.ctx, lambda: self.window_frames(1), self._orbit_step)
        self.left_out += gui.frames_left_out - before
        return ms

    def orbit_lod(self) -> float:
        """The orbit frame as a user's drag draws it by default: a level of
        detail within the View panel's max error while dragging (2 levels)."""
        config = self.config
        config.state = config.state.with_(settings=replace(self.exact, exact_while_dragging=False))
        try:
            ms = frame_ms(self.ctx, lambda: self.window_frames(1), self._orbit_step)
            self.lod_triangles.append(config.view.renderer.last_choice.triangles)
            return ms
        finally:
            config.state = config.state.with_(settings=self.exact)

    def orbit_imgui(self) -> float:
        """The orbit frame with the panels built every frame (as before still_panels)."""
        config = self.config
        config._panels_may_wait = lambda: False
        try:
            return frame_ms(self.ctx, lambda: self.window_frames(1), self._orbit_step)
        finally:
            del config._panels_may_wait

    def _slider_step(self) -> None:
        self.step += 1
        state = self.config.state
        material = replace(state.scene.material, shininess=20.0 + (self.step % 40))
        self.config.state = state.with_(scene=replace(state.scene, material=material))

    def slider(self) -> float:
        return frame_ms(self.ctx, lambda: self.window_frames(1), self._slider_step)

    def uncached_idle(self) -> float:
        config = self.config
        config.view.cached, config.gui.layer = False, None
        try:
            return frame_ms(self.ctx, lambda: self.window_frames(1))
        finally:
            config.view.cached, config.gui.layer = self.caches
            config.view.drop_picture()

    def slider_parts(self) -> dict:
        """One slider frame with a finish around each part; the parts in ms."""
        parts = {"core": 0.0, "view copy": 0.0, "UI raster": 0.0, "UI composite": 0.0}
        config = self.config
        undo = [_timed(self.ctx, parts, "core", config.analysis, "draw"),
                _timed(self.ctx, parts, lambda args: "view copy" if args[0] is config.view._picture.resolved
                       else "UI composite", config.view.blitter, "copy"),
                _timed(self.ctx, parts, lambda args: "UI composite" if args[1] is config.wnd.fbo else "UI raster",
                       config.gui.renderer, "render")]
        try:
            parts["frame"] = frame_ms(self.ctx, lambda: self.window_frames(1), self._slider_step)
        finally:
            for restore in undo:
                restore()
        parts["rest"] = parts["frame"] - sum(parts[k] for k in ("core", "view copy", "UI raster", "UI composite"))
        return parts

    def drop(self) -> None:
        self.target.release()


def _timed(ctx, parts: dict, name, owner, method: str):
    """Time every call of owner.method into parts[name] (`name`: a part, or
    a function of the call's arguments naming it). Returns the undo."""
    original = getattr(owner, method)

    def timed(*args, **kwargs):
        part = name(args) if callable(name) else name
        ctx.finish()
        start = time.perf_counter()
        result = original(*args, **kwargs)
        ctx.finish()
        parts[part] += (time.perf_counter() - start) * 1e3
        return result
    setattr(owner, method, timed)
    return lambda: delattr(owner, method)


# No button held; idle after the slider, as the uncached frame drops the view's picture.
UNHELD_CASES = ("uncached_idle", "slider", "idle")
HELD_CASES = ("core", "orbit", "orbit_imgui", "core_read")   # the left button held down in the view
# A drag of its own: an orbit_lod frame changes the settings the panels show,
# so in turn with `orbit` it would make every orbit frame build the panels.
LOD_CASES = ("orbit_lod",)
CASES = UNHELD_CASES + HELD_CASES + LOD_CASES
CPU_CASES = ("core", "orbit")


def _turns(cases, names, frames: int, times: dict, cpu_times: dict) -> None:
    """`frames` frames of each case in `names`, frame by frame in turn."""
    for _ in range(frames):
        for name in names:
            # The process's CPU time: this thread's and llvmpipe's rasteriser threads'.
            start = time.process_time()
            times[name].append(getattr(cases, name)())
            if name in CPU_CASES:
                cpu_times[name].append((time.process_time() - start) * 1e3)


def measure(config, source: str, frames: int, repeats: int) -> dict:
    cases = Cases(config, source)
    best = {name: float("inf") for name in CASES}
    cpu = {name: float("inf") for name in CPU_CASES}
    parts = []
    try:
        for _ in range(repeats):
            # Frame by frame in turn, so that a load that comes and goes weighs on every case.
            times = {name: [] for name in CASES}
            cpu_times = {name: [] for name in CPU_CASES}
            _turns(cases, UNHELD_CASES, frames, times, cpu_times)
            cases.window_frames(2)  # settle after the uncached frame (the caches start over)
            cases.press()
            _turns(cases, HELD_CASES, frames, times, cpu_times)
            cases.release()
            cases.press()
            _turns(cases, LOD_CASES, frames, times, cpu_times)
            cases.release()
            for name in CASES:
                best[name] = min(best[name], statistics.median(times[name]))
            for name in CPU_CASES:
                cpu[name] = min(cpu[name], statistics.median(cpu_times[name]))
            parts.append([cases.slider_parts() for _ in range(frames)])
        counts = (config.view.redraw_count, config.gui.layer.raster_count)
        # Counts over idle frames only: nothing is drawn or rasterised again.
        cases.window_frames(5)
        idle_counts = (config.view.redraw_count - counts[0], config.gui.layer.raster_count - counts[1])
    finally:
        cases.drop()
    # The slider frame's parts: the round with the smallest median frame.
    medians = [{k: statistics.median(p[k] for p in round_) for k in round_[0]} for round_ in parts]
    return {**best, "cpu": cpu, "parts": min(medians, key=lambda m: m["frame"]), "size": cases.size,
            "triangles": cases.triangles, "idle_counts": idle_counts,
            "lod_triangles": statistics.median(cases.lod_triangles),
            "left_out": (cases.left_out, frames * repeats)}


# -- start-up -----------------------------------------------------------------

def startup_child() -> None:
    """What `lighting-explorer` does up to its first frame on screen, then stop."""
    from app.ui.window.main import initial_state, open_window, run_frames
    state, saved = initial_state(None, None, None)
    config = open_window(state, saved)
    run_frames(config, 1, pace=False)
    config.ctx.finish()
    print(f"FIRST_FRAME {time.monotonic():.6f}", flush=True)
    os._exit(0)  # the measurement is over; skip saving a session


def startup_once(env: dict, importtime: bool = False) -> tuple[float, str]:
    command = [sys.executable, *(["-X", "importtime"] if importtime else []), __file__, "--startup-child"]
    start = time.monotonic()
    proc = subprocess.run(command, env=env, capture_output=True, text=True, timeout=120)
    match = re.search(r"FIRST_FRAME ([0-9.]+)", proc.stdout)
    if not match:
        sys.exit(f"bench_gui: the start-up child failed:\n{proc.stderr[-3000:]}")
    return float(match.group(1)) - start, proc.stderr


def top_imports(log: str, count: int = 8) -> list[tuple[str, float]]:
    """The top-level imports that took longest (cumulative ms) in an -X importtime log."""
    rows = []
    for line in log.splitlines():
        match = re.match(r"import time:\s+\d+ \|\s+(\d+) \| ( *)(\S+)", line)
        if match and not match.group(2):
            rows.append((match.group(3), int(match.group(1)) / 1e3))
    return sorted(rows, key=lambda r: -r[1])[:count]


def compile_project() -> None:
    """The project's bytecode as install.sh writes it (and as Python writes it
    on a first start, unless PYTHONDONTWRITEBYTECODE is set, as it is on some
    build machines: compiling ~200 modules is a quarter of a second)."""
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(ROOT / "app")], check=True)


def measure_startup(runs: int) -> dict:
    env = {**os.environ, "XDG_CONFIG_HOME": tempfile.mkdtemp(prefix="bench_gui_start_")}
    compile_project()
    startup_once(env)  # warm the file cache
    times = [startup_once(env)[0] for _ in range(runs)]
    _, log = startup_once(env, importtime=True)
    shutil.rmtree(env["XDG_CONFIG_HOME"], ignore_errors=True)
    return {"min": min(times), "median": statistics.median(times), "runs": runs, "imports": top_imports(log)}


# -- report -------------------------------------------------------------------

def load() -> str:
    try:
        return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    except OSError:
        return "unknown"


def cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def report(rows, startup, renderer_name: str, args, loads) -> str:
    cpu = cpu_name()
    lines = [f"Machine: {os.cpu_count()} cores, {cpu}; GL: {renderer_name}; window 1280x720 on Xvfb, MSAA off.",
             f"Command: `.venv/bin/python benchmarks/bench_gui.py --frames {args.frames} --repeats {args.repeats} "
             f"--startups {args.startups}` ({time.strftime('%Y-%m-%d')}). Load (`uptime`) before and after: "
             f"{loads[0]}; {loads[1]}.",
             f"Each number: median of {args.frames} frames (the cases in turn, frame by frame), minimum over "
             f"{args.repeats} rounds; every frame ends in `ctx.finish()`.", "",
             "| scene | triangles | 3D view | core (ms) | core + read (ms) | window idle (ms) | window orbit (ms) "
             "| orbit / core | orbit / (core + read) | orbit, ImGui every frame (ms) | slider (ms) "
             "| before the caches, idle (ms) | orbit, levels of detail (ms) | their triangles (median) "
             "| exact orbit / LOD orbit |",
             "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for name, r in rows:
        w, h = r["size"]
        lines.append(f"| {name} | {r['triangles']:,} | {w}x{h} | {r['core']:.1f} | {r['core_read']:.1f} | "
                     f"{r['idle']:.1f} | {r['orbit']:.1f} | {r['orbit'] / r['core']:.2f} | "
                     f"{r['orbit'] / r['core_read']:.2f} | {r['orbit_imgui']:.1f} | {r['slider']:.1f} | "
                     f"{r['uncached_idle']:.1f} | {r['orbit_lod']:.1f} | {r['lod_triangles']:,.0f} | "
                     f"{r['orbit'] / r['orbit_lod']:.2f} |")
    left_out = "; ".join(f"{name}: {r['left_out'][0]} of {r['left_out'][1]}" for name, r in rows)
    lines += ["", f"Orbit frames that left ImGui out (the others built the panels: the press's first frames, "
              f"a new frame time in the status line): {left_out}."]
    lines += ["", "CPU time of the same frames (the process's: Python's thread and llvmpipe's rasteriser threads; "
              "the X server's copy to the screen is not in it), median, minimum over rounds. On 2 cores the "
              "window's extra CPU work can hide behind the rasteriser's only where a core is idle:", "",
              "| scene | core CPU (ms) | orbit CPU (ms) | orbit's extra CPU (ms) | core wall (ms) | orbit wall (ms) |",
              "|---|---:|---:|---:|---:|---:|"]
    for name, r in rows:
        c = r["cpu"]
        lines.append(f"| {name} | {c['core']:.1f} | {c['orbit']:.1f} | {c['orbit'] - c['core']:.1f} | "
                     f"{r['core']:.1f} | {r['orbit']:.1f} |")
    lines += ["", "While a slider is dragged (the shininess changes every frame), the frame's parts, each between "
              "two `ctx.finish()` (so their sum is a little over the plain frame):", "",
              "| scene | core (ms) | view copy (ms) | UI raster (ms) | UI composite (ms) | rest: Python, showing (ms) "
              "| frame (ms) | UI share |", "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for name, r in rows:
        p = r["parts"]
        share = (p["UI raster"] + p["UI composite"]) / p["frame"]
        lines.append(f"| {name} | {p['core']:.1f} | {p['view copy']:.1f} | {p['UI raster']:.1f} | "
                     f"{p['UI composite']:.1f} | {p['rest']:.1f} | {p['frame']:.1f} | {share:.0%} |")
    redraws = ", ".join(f"{name}: {r['idle_counts'][0]} scene draws, {r['idle_counts'][1]} UI rasters"
                        for name, r in rows)
    lines += ["", f"Over 5 idle frames after the runs: {redraws}.", "",
              f"Start-up, process spawned to the first frame swapped (default scene, 1280x720, the project's bytecode "
              f"written as install.sh writes it): "
              f"**{startup['min']:.2f} s** best, {startup['median']:.2f} s median of {startup['runs']} runs.", "",
              "Largest top-level imports of one start (`python -X importtime`, cumulative):", "",
              "| module | ms |", "|---|---:|"]
    lines += [f"| {module} | {ms:.0f} |" for module, ms in startup["imports"]]
    return "\n".join(lines) + "\n"


def write_docs(path: Path, text: str) -> None:
    """Replace the text between this script's markers in `path`."""
    doc = path.read_text()
    if BEGIN not in doc or END not in doc:
        sys.exit(f"bench_gui: {path} has no {BEGIN} ... {END} section")
    head, rest = doc.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(f"{head}{BEGIN}\n{text}{END}{tail}")
    tmp.replace(path)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--startups", type=int, default=5)
    parser.add_argument("--out", type=Path)
    parser.add_argument("--docs", type=Path, help="replace the bench_gui section of this Markdown file")
    parser.add_argument("--startup-only", action="store_true", help="time the start-up alone")
    parser.add_argument("--startup-child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.startup_child:
        startup_child()
    server = private_display()
    home = tempfile.mkdtemp(prefix="bench_gui_")
    os.environ["XDG_CONFIG_HOME"] = home  # never touch the user's session
    loads = [load()]
    try:
        startup = measure_startup(args.startups)
        if args.startup_only:
            print(startup)
            return 0
        from app.ui.window.main import initial_state, open_window
        state, saved = initial_state(None, None, None)
        config = open_window(state.with_(show_help=False), saved)
        try:
            rows = [(name, measure(config, source, args.frames, args.repeats)) for name, source in SCENES.items()]
            renderer_name = f"{config.ctx.info['GL_RENDERER']}, {config.ctx.info['GL_VERSION']}"
        finally:
            config.shutdown()
            config.wnd.close()
            config.wnd.destroy()
    finally:
        if server:
            server.terminate()
        shutil.rmtree(home, ignore_errors=True)
    loads.append(load())
    text = report(rows, startup, renderer_name, args, loads)
    print(text)
    if args.out:
        args.out.write_text(text)
    if args.docs:
        write_docs(args.docs, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
