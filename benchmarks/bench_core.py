"""Speed of the render core, measured (never asserted in tests).

    .venv/bin/python benchmarks/bench_core.py [--frames 30] [--out docs/benchmarks.md]

1. A HeadlessRenderer.render frame (draw + read back) against a bare moderngl
   draw-and-read of the same mesh and light, side by side in one process, at
   1280x720, Phong with one spot light, icospheres of 1.3k, 20k and 330k
   triangles; with and without back-face culling.
2. Loading and preparing a 1.3M-triangle OBJ (with and without normals).
3. `lighting-explorer render` of the default scene, process start to PNG.
Each frame ends with ctx.finish(): draw calls return before the work is done.
"""
from __future__ import annotations

import argparse
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import moderngl
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.mesh.load import load_mesh  # noqa: E402
from benchmarks.million_obj import write_million_triangle_obj  # noqa: E402
from app.render.headless import HeadlessRenderer  # noqa: E402
from app.render.readback import rows_top_first  # noqa: E402
from app.render.frame import FrameMatrices, frame_uniforms  # noqa: E402
from app.scene.model import Camera, ImageSize, Light, MeshSpec, Scene  # noqa: E402

WIDTH, HEIGHT = 1280, 720
SPOT = Light(type="spot", position=(1.5, 2.0, 2.5), direction=(-0.5, -0.7, -1.0), cutoff_deg=35.0,
             exponent=8.0, attenuation=(1.0, 0.05, 0.0))
BARE_SHADER = """#version 330 core
#if defined VERTEX_SHADER
in vec3 in_position; in vec3 in_normal;
uniform mat4 u_model_view; uniform mat4 u_projection; uniform mat3 u_normal_matrix;
out vec3 v_position; out vec3 v_normal;
void main() { vec4 p = u_model_view * vec4(in_position, 1.0); v_position = p.xyz;
  v_normal = normalize(u_normal_matrix * in_normal); gl_Position = u_projection * p; }
#else
in vec3 v_position; in vec3 v_normal; out vec4 frag_colour;
uniform vec3 u_ambient; uniform float u_shininess;
uniform vec3 u_light_diffuse[1]; uniform vec3 u_light_specular[1]; uniform vec3 u_light_position[1];
uniform vec3 u_light_direction[1]; uniform vec3 u_light_attenuation[1];
uniform float u_spot_cos_cutoff[1]; uniform float u_spot_exponent[1];
void main() {
  vec3 N = normalize(gl_FrontFacing ? v_normal : -v_normal); vec3 V = normalize(-v_position);
  vec3 Lv = u_light_position[0] - v_position; float d = length(Lv); vec3 L = Lv / d;
  float ct = dot(-L, u_light_direction[0]);
  float spot = ct >= u_spot_cos_cutoff[0] ? pow(max(ct, 0.0), u_spot_exponent[0]) : 0.0;
  float ndl = dot(N, L); vec3 c = u_ambient;
  if (ndl > 0.0) { vec3 R = 2.0 * N * ndl - L;
    c += spot / dot(u_light_attenuation[0], vec3(1.0, d, d * d))
       * (u_light_diffuse[0] * ndl + u_light_specular[0] * pow(max(dot(R, V), 0.0), u_shininess)); }
  frag_colour = vec4(clamp(c, 0.0, 1.0), 1.0);
}
#endif
"""


def scene_for(level: int) -> Scene:
    return Scene(mesh=MeshSpec(f"builtin:icosphere:{level}"), lights=(SPOT,),
                 camera=Camera(eye=(0.0, 0.4, 2.6)), image=ImageSize(WIDTH, HEIGHT))


def median_ms(step, ctx, frames: int) -> float:
    for _ in range(5):
        step()
    ctx.finish()
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        step()
        ctx.finish()
        times.append(time.perf_counter() - start)
    return 1000.0 * statistics.median(times)


class BareDraw:
    """The same draw with plain moderngl: one program, one VAO, draw, read."""

    def __init__(self, ctx, scene: Scene, cull: bool):
        self.ctx, self.cull = ctx, cull
        mesh = load_mesh(scene.mesh.source)
        self.program = ctx.program(vertex_shader=BARE_SHADER.replace("#if defined VERTEX_SHADER", "#if 1"),
                                   fragment_shader=BARE_SHADER.replace("#if defined VERTEX_SHADER", "#if 0"))
        for name, value in frame_uniforms(scene, FrameMatrices.of(scene, mesh, WIDTH, HEIGHT)).items():
            if name in self.program:
                self.program[name].write(np.asarray(value, dtype="f4").tobytes())
        self.vao = ctx.vertex_array(self.program, [(ctx.buffer(mesh.positions.astype("f4")), "3f", "in_position"),
                                                   (ctx.buffer(mesh.normals.astype("f4")), "3f", "in_normal")],
                                    ctx.buffer(mesh.faces.astype("u4")), index_element_size=4)
        self.fbo = ctx.framebuffer(ctx.renderbuffer((WIDTH, HEIGHT)), ctx.depth_renderbuffer((WIDTH, HEIGHT)))

    def draw(self) -> None:
        self.fbo.use()
        self.fbo.clear(0.1, 0.1, 0.1, 1.0)
        self.ctx.enable_only(moderngl.DEPTH_TEST | (moderngl.CULL_FACE if self.cull else 0))
        self.vao.render()

    def frame(self) -> np.ndarray:
        self.draw()
        return rows_top_first(self.fbo.read(components=3), (HEIGHT, WIDTH, 3))


def bench_frames(frames: int) -> list[tuple]:
    rows = []
    with HeadlessRenderer(WIDTH, HEIGHT) as core:
        ctx = core.ctx
        for level in (3, 5, 7):
            scene = scene_for(level)
            tris = load_mesh(scene.mesh.source).faces.shape[0]
            culled, unculled = BareDraw(ctx, scene, True), BareDraw(ctx, scene, False)
            # Interleaved so that load from other processes hits both alike.
            row = [tris]
            for core_step, bare_step, bare_all_step in ((lambda: core.render(scene), culled.frame, unculled.frame),
                                                        (lambda: core.draw(scene), culled.draw, unculled.draw)):
                row += [median_ms(core_step, ctx, frames), median_ms(bare_step, ctx, frames),
                        median_ms(bare_all_step, ctx, frames)]
            rows.append(tuple(row))
            print(f"icosphere:{level} {tris} tris: core/bare/bare-unculled, with read "
                  f"{row[1]:.1f}/{row[2]:.1f}/{row[3]:.1f} ms, draw only {row[4]:.1f}/{row[5]:.1f}/{row[6]:.1f} ms",
                  flush=True)
        return rows, ctx.info["GL_RENDERER"], ctx.info["GL_VERSION"]


def write_obj(path: Path, with_normals: bool) -> int:
    mesh = load_mesh("builtin:icosphere:8", normalize=False)
    v = mesh.positions + 1000.0  # far from the origin, as scanned data often is
    lines = ["v %.9g %.9g %.9g" % tuple(p) for p in v]
    if with_normals:
        lines += ["vn %.6f %.6f %.6f" % tuple(n) for n in mesh.normals]
        f = mesh.faces + 1
        lines += [f"f {a}//{a} {b}//{b} {c}//{c}" for a, b, c in f]
    else:
        lines += ["f %d %d %d" % tuple(t) for t in mesh.faces + 1]
    path.write_text("\n".join(lines) + "\n")
    return mesh.faces.shape[0]


def bench_load() -> list[tuple]:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "million.obj"
        tris = write_million_triangle_obj(path, per_face_normals=True)
        seconds = _best_load(path)
        rows.append((tris, "one per face", seconds, path.stat().st_size / 1e6))
        print(f"load {tris} tris, one normal per face: {seconds:.2f} s", flush=True)
        for with_normals in (True, False):
            path = Path(tmp) / "big.obj"
            tris = write_obj(path, with_normals)
            seconds = _best_load(path)
            rows.append((tris, "per vertex" if with_normals else "none (computed)", seconds,
                         path.stat().st_size / 1e6))
            print(f"load {tris} tris, normals in file {with_normals}: {seconds:.2f} s", flush=True)
    return rows


def _best_load(path: Path) -> float:
    times = []
    for _ in range(3):
        start = time.perf_counter()
        load_mesh(str(path), True, 180.0)
        times.append(time.perf_counter() - start)
    return min(times)


def bench_cli(runs: int = 5) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(tmp) / "default.json"
        scene.write_text("{}")
        exe = Path(sys.executable).with_name("lighting-explorer")
        times = []
        for _ in range(runs):
            start = time.perf_counter()
            subprocess.run([str(exe), "render", str(scene), "--out", str(Path(tmp) / "o.png")], check=True)
            times.append(time.perf_counter() - start)
    print(f"lighting-explorer render, default scene: median {statistics.median(times):.2f} s", flush=True)
    return statistics.median(times)


def cpu_name() -> str:
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor()


def _row(tris, core_ms, bare_cull, bare_all) -> str:
    return (f"| {tris:,} | {core_ms:.1f} | {bare_cull:.1f} | {core_ms / bare_cull:.2f} | "
            f"{bare_all:.1f} | {bare_all / bare_cull:.2f}x |")


def report(frames_rows, renderer, version, load_rows, cli_s, frames: int) -> str:
    import os
    lines = [
        "# Benchmarks: the render core",
        "",
        f"Machine: {cpu_name()}, {os.cpu_count()} cores; GL: {renderer}, {version}.",
        f"Command: `.venv/bin/python benchmarks/bench_core.py --frames {frames}` "
        f"({time.strftime('%Y-%m-%d')}). Median of {frames} frames after 5 warm-up frames, "
        "each ended by `ctx.finish()`; 1280x720, Phong, one spot light, icosphere.",
        "",
        "## Frame time: the core against a bare moderngl draw-and-read",
        "",
        "Draw and read back (`HeadlessRenderer.render` against `draw` + `fbo.read` + flip):",
        "",
        "| triangles | core (ms) | bare, culled (ms) | ratio core/bare | bare, no culling (ms) | culling speed-up |",
        "|---:|---:|---:|---:|---:|---:|",
    ]
    lines += [_row(r[0], *r[1:4]) for r in frames_rows]
    lines += ["", "Draw only (`HeadlessRenderer.draw` against the bare draw, each + `ctx.finish()`):", "",
              lines[-len(frames_rows) - 2], lines[-len(frames_rows) - 1]]
    lines += [_row(r[0], *r[4:7]) for r in frames_rows]
    lines += ["", "## Loading and preparing a large OBJ (normalize on, best of 3)", "",
              "| triangles | normals in file | file size (MB) | load + prepare (s) |", "|---:|:---|---:|---:|"]
    for tris, with_normals, seconds, size in load_rows:
        lines.append(f"| {tris:,} | {with_normals} | {size:.0f} | {seconds:.2f} |")
    lines += ["", "## `lighting-explorer render` of the default scene", "",
              f"Process start to PNG (800x600 teapot), median of 5 runs: **{cli_s:.2f} s**.", ""]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--out", default=None, help="write the markdown table here")
    args = parser.parse_args()
    frames_rows, renderer, version = bench_frames(args.frames)
    text = report(frames_rows, renderer, version, bench_load(), bench_cli(), args.frames)
    print(text)
    if args.out:
        Path(args.out).write_text(text)


if __name__ == "__main__":
    main()
