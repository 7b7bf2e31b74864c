"""The render core against VTK, side by side (measured, never asserted).

    .venv/bin/pip install -e ".[vtk]"
    .venv/bin/python benchmarks/bench_vtk.py [--frames 30] [--rounds 3] [--levels 5 6 7 8]
        [--order file|best|both] [--load N]
    .venv/bin/python benchmarks/bench_vtk.py --profile [--level 7] [--frames 30] [--load N]

One scene for all: 1280x720, Phong shading, one spot light, the emerald
material, icospheres of 20k, 82k, 328k and 1.3M triangles (levels 5 to 8).
A frame ends with the image in a numpy array:

- core: `HeadlessRenderer.render(scene)` (top row first, a copy);
- vtk: an offscreen vtkRenderWindow as a user gets it (the defaults: no
  culling, two-sided lighting), `Render()` then vtkWindowToImageFilter (told
  not to render a second time) and `vtk_to_numpy` (a view, bottom row first: less work than ours). One
  default is set: VTK asks for 8x MSAA, which the core does not do (its
  samples=0 default), so the window gets `SetMultiSamples(0)` to draw the
  same pixels per frame;
- vtk-cull: the same with back-face culling on the actor.

Two orders of the same spheres (`--order`, default both, one table each):

- file: the builtin icosphere as the core gets it (`builtin:icosphere:N`,
  its subdivision order: ACMR 3.0, no shaded vertex reused); the core
  reorders its GPU copy for the vertex cache from the second frame, VTK
  draws what it is given. A badly ordered file.
- best: the same sphere written once as an OBJ (`v`, `vn`, `f a//a b//b
  c//c`) in vertex-cache order (meshoptimizer's where the `[fast]` extra is
  installed, else the core's numpy order; vertices in first-use order; the
  table gives its ACMR for a 32-entry FIFO), both renderers reading that
  file's arrays in that order. Equal terms: a well-ordered mesh.

Each renderer runs in its own process (`--worker NAME`), the three processes
one after the other, `--rounds` times, so that load from elsewhere weighs on
all alike; a process reports the median of `--frames` frames per size after
5 warm-up frames, and the table gives the best (lowest) median over the
rounds and every round. VTK gets the very arrays the core draws (positions
and normals as float32, the faces in the order the mesh has them), the same
camera, light and material.

`--load N` starts N CPU-bound processes (a Python busy loop each) before the
first round and stops them after the last: the "another job running" rows.

`--profile` times the core's frame of one sphere (`--level`, default 7:
328k triangles, the best order) taken apart, in one process per llvmpipe
thread count (LP_NUM_THREADS unset, 1, 2, 4): the whole frame at three
resolutions, the draw alone, the read-back alone, the vertex stage alone
(GL_RASTERIZER_DISCARD), vertex + clipping, setup and binning (a 1-pixel
scissor), and the frame with a trivial fragment shader (the same vertex
stage and varyings, a constant-cost colour): what each part of the
pipeline costs, so that a lever can be judged by the part it moves.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections import deque
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.mesh.load import load_mesh  # noqa: E402
from app.scene.model import Camera, ImageSize, Light, Material, MeshSpec, Scene  # noqa: E402

WIDTH, HEIGHT = 1280, 720
LEVELS = (5, 6, 7, 8)
SPOT = Light(type="spot", position=(1.5, 2.0, 2.5), direction=(-0.5, -0.7, -1.0), cutoff_deg=35.0,
             exponent=8.0, attenuation=(1.0, 0.05, 0.0))
CAMERA = Camera(eye=(0.0, 0.4, 2.6))
RENDERERS = ("core", "vtk", "vtk-cull")
ORDERS = ("file", "best")
WARM_UP = 5
ACMR_CACHE = 32  # the FIFO size the ACMR is reported for
DEFAULT_MESH_DIR = Path(tempfile.gettempdir()) / "lighting-explorer-bench-vtk"


def scene_for(level: int, source: str | None = None) -> Scene:
    """The benchmark scene with `builtin:icosphere:level`, or `source` (the ordered OBJ)."""
    return Scene(mesh=MeshSpec(source or f"builtin:icosphere:{level}"), lights=(SPOT,), camera=CAMERA,
                 image=ImageSize(WIDTH, HEIGHT))


def median_ms(frame, frames: int) -> float:
    return _timed(frame, frames)[0]


# -- the well-ordered sphere ------------------------------------------------------

def acmr(indices: np.ndarray, cache_size: int = ACMR_CACHE) -> float:
    """Average cache miss ratio: vertex shader runs per triangle for a FIFO
    post-transform cache of `cache_size` entries (3.0: no reuse at all)."""
    fifo: deque = deque()
    held: set = set()
    misses = 0
    for index in indices.tolist():
        if index not in held:
            misses += 1
            fifo.append(index)
            held.add(index)
            if len(fifo) > cache_size:
                held.discard(fifo.popleft())
    return misses / (len(indices) // 3)


def ordered_obj(level: int, mesh_dir: Path) -> tuple[str, float]:
    """icosphere:level as an OBJ with per-vertex normals in vertex-cache order
    (written once into mesh_dir), and its ACMR."""
    from app.mesh.builtins import icosphere
    from app.render.draw_order import cache_order, meshoptimizer_order
    mesh_dir.mkdir(parents=True, exist_ok=True)
    path, info = mesh_dir / f"icosphere-{level}-cache-order.obj", mesh_dir / f"icosphere-{level}.json"
    if path.exists() and info.exists():
        return str(path), json.loads(info.read_text())["acmr"]
    sphere = icosphere(level)
    try:  # the best order there is: meshoptimizer's (the [fast] extra), else the core's own
        order = meshoptimizer_order(sphere.faces, sphere.positions.shape[0])
    except ImportError:
        order = cache_order(sphere.faces, sphere.positions)
    positions, normals = sphere.positions[order.vertices], sphere.normals[order.vertices]
    faces = order.indices.astype(np.int64).reshape(-1, 3) + 1
    with open(path.with_suffix(".tmp"), "w") as out:
        out.write("".join(f"v {x:.17g} {y:.17g} {z:.17g}\n" for x, y, z in positions))
        out.write("".join(f"vn {x:.17g} {y:.17g} {z:.17g}\n" for x, y, z in normals))
        out.write("".join(f"f {a}//{a} {b}//{b} {c}//{c}\n" for a, b, c in faces))
    path.with_suffix(".tmp").replace(path)
    ratio = acmr(order.indices)
    info.write_text(json.dumps({"acmr": ratio, "file_order_acmr": acmr(sphere.faces.reshape(-1))}))
    return str(path), ratio


def sources(order: str, levels, mesh_dir: Path) -> dict[int, str | None]:
    return {level: ordered_obj(level, mesh_dir)[0] if order == "best" else None for level in levels}


# -- the core -----------------------------------------------------------------

def core_worker(levels, frames: int, image_dir: str | None, order: str, source_of: dict) -> dict:
    from app.render.headless import HeadlessRenderer
    result = {}
    with HeadlessRenderer(WIDTH, HEIGHT) as core:
        result["gl"] = f"{core.ctx.info['GL_RENDERER']}, {core.ctx.info['GL_VERSION']}"
        for level in levels:
            scene = scene_for(level, source_of[level])
            result[str(level)] = median_ms(lambda: core.render(scene), frames)
            _save(image_dir, f"core-{order}", level, core.render(scene))
    return result


# -- VTK ------------------------------------------------------------------------

class VtkScene:
    """The benchmark scene in VTK: one actor, one scene light, no headlight."""

    def __init__(self, level: int, cull: bool, source: str | None = None):
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
        self._to_numpy = vtk_to_numpy
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)  # as the core: no MSAA (VTK's default is 8)
        self.window.SetSize(WIDTH, HEIGHT)
        self.renderer = vtk.vtkRenderer()
        self.window.AddRenderer(self.renderer)
        scene = scene_for(level, source)
        self.renderer.SetBackground(*scene.background)
        self.renderer.AddActor(self._actor(vtk, scene, cull))
        self._light(vtk, scene)
        self._camera(scene.camera)
        self.grab = vtk.vtkWindowToImageFilter()
        self.grab.SetInput(self.window)
        self.grab.SetInputBufferTypeToRGB()
        self.grab.ReadFrontBufferOff()
        # By default the filter renders the window again before reading it:
        # with the Render() below that would be two frames per frame.
        self.grab.ShouldRerenderOff()

    def _actor(self, vtk, scene: Scene, cull: bool):
        from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
        # The very arrays the core reads from the same source, in their order.
        mesh = load_mesh(scene.mesh.source)
        self.triangles = mesh.faces.shape[0]
        points = vtk.vtkPoints()
        points.SetData(numpy_to_vtk(np.ascontiguousarray(mesh.positions, np.float32), deep=True))
        cells = vtk.vtkCellArray()
        offsets = np.arange(0, 3 * self.triangles + 1, 3, dtype=np.int64)
        cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                      numpy_to_vtkIdTypeArray(np.ascontiguousarray(mesh.faces.ravel(), np.int64), deep=True))
        poly = vtk.vtkPolyData()
        poly.SetPoints(points)
        poly.SetPolys(cells)
        normals = numpy_to_vtk(np.ascontiguousarray(mesh.normals, np.float32), deep=True)
        normals.SetName("Normals")
        poly.GetPointData().SetNormals(normals)
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(poly)
        mapper.ScalarVisibilityOff()
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        self._material(actor.GetProperty(), scene.material, scene.lights[0])
        if cull:
            actor.GetProperty().BackfaceCullingOn()
        return actor

    @staticmethod
    def _material(prop, material: Material, light: Light) -> None:
        # VTK lights carry no ambient colour: the scene's ka⊙La goes in the material.
        prop.SetInterpolationToPhong()
        prop.SetAmbient(1.0)
        prop.SetAmbientColor(*np.multiply(material.ambient, light.ambient))
        prop.SetDiffuse(1.0)
        prop.SetDiffuseColor(*material.diffuse)
        prop.SetSpecular(1.0)
        prop.SetSpecularColor(*material.specular)
        prop.SetSpecularPower(material.shininess)

    def _light(self, vtk, scene: Scene) -> None:
        spec = scene.lights[0]
        self.renderer.AutomaticLightCreationOff()
        light = vtk.vtkLight()
        light.SetLightTypeToSceneLight()
        light.SetPositional(True)
        light.SetPosition(*spec.position)
        light.SetFocalPoint(*np.add(spec.position, spec.direction))
        light.SetConeAngle(spec.cutoff_deg)
        light.SetExponent(spec.exponent)
        light.SetAttenuationValues(*spec.attenuation)
        light.SetDiffuseColor(*spec.diffuse)
        light.SetSpecularColor(*spec.specular)
        light.SetIntensity(1.0)
        self.renderer.AddLight(light)

    def _camera(self, camera: Camera) -> None:
        cam = self.renderer.GetActiveCamera()
        cam.SetPosition(*camera.eye)
        cam.SetFocalPoint(*camera.target)
        cam.SetViewUp(*camera.up)
        cam.SetViewAngle(camera.fov_y_deg)
        cam.SetClippingRange(camera.near, camera.far)

    def frame(self) -> np.ndarray:
        self.window.Render()
        self.grab.Modified()
        self.grab.Update()
        return self._to_numpy(self.grab.GetOutput().GetPointData().GetScalars()).reshape(HEIGHT, WIDTH, -1)

    def gl_renderer(self) -> str:
        report = self.window.ReportCapabilities()
        keys = ("OpenGL renderer string:", "OpenGL version string:")
        found = [line.split(":", 1)[1].strip() for line in report.splitlines() if line.startswith(keys)]
        return ", ".join(found) or "unknown"


def vtk_worker(levels, frames: int, cull: bool, image_dir: str | None, order: str, source_of: dict) -> dict:
    import vtk
    result = {"vtk": vtk.vtkVersion.GetVTKVersion()}
    for level in levels:
        scene = VtkScene(level, cull, source_of[level])
        result[str(level)] = median_ms(scene.frame, frames)
        result.setdefault("gl", scene.gl_renderer())
        _save(image_dir, f"{'vtk-cull' if cull else 'vtk'}-{order}", level, scene.frame()[::-1])
        scene.window.Finalize()
    return result


def _save(image_dir: str | None, name: str, level: int, image: np.ndarray) -> None:
    if image_dir:
        from PIL import Image
        Image.fromarray(np.ascontiguousarray(image[..., :3])).save(Path(image_dir) / f"{name}-{level}.png")


# -- a competing load ----------------------------------------------------------------

class CompetingLoad:
    """N CPU-bound processes (a busy loop each) while the benchmark runs."""

    def __init__(self, count: int):
        self.count, self.processes = count, []

    def __enter__(self) -> "CompetingLoad":
        self.processes = [subprocess.Popen([sys.executable, "-c", "while True: pass"])
                          for _ in range(self.count)]
        return self

    def __exit__(self, *exc) -> None:
        for process in self.processes:
            process.kill()
            process.wait()


# -- the side-by-side run ----------------------------------------------------------

def run_worker(name: str, levels, frames: int, image_dir: str | None, order: str, mesh_dir: Path) -> dict:
    command = [sys.executable, __file__, "--worker", name, "--frames", str(frames), "--order", order,
               "--mesh-dir", str(mesh_dir), "--levels", *map(str, levels)]
    if image_dir:
        command += ["--images", image_dir]
    done = subprocess.run(command, check=True, capture_output=True, text=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def side_by_side(levels, frames: int, rounds: int, image_dir: str | None, order: str, mesh_dir: Path) -> dict:
    runs: dict[str, list[dict]] = {name: [] for name in RENDERERS}
    for round_ in range(rounds):
        for name in RENDERERS:
            runs[name].append(run_worker(name, levels, frames, image_dir if round_ == 0 else None, order, mesh_dir))
            row = ", ".join(f"{runs[name][-1][str(l)]:.1f}" for l in levels)
            print(f"{order} order, round {round_ + 1}: {name}: {row} ms", file=sys.stderr, flush=True)
    return runs


def table(runs: dict, levels, frames: int, rounds: int, order: str, load: int, mesh_dir: Path) -> str:
    best = {name: {l: min(r[str(l)] for r in runs[name]) for l in levels} for name in RENDERERS}
    version = runs["vtk"][0]["vtk"]
    what = ("the builtin icosphere's order (the core reorders its GPU copy, VTK draws the given order)"
            if order == "file" else "an OBJ in vertex-cache order, the same arrays for both")
    lines = [f"Order: **{order}**, {what}; competing load: "
             f"{f'{load} CPU-bound process' + ('es' if load > 1 else '') if load else 'none'}.", "",
             f"| triangles | ACMR (FIFO {ACMR_CACHE}) | HeadlessRenderer (ms) | VTK {version} offscreen, "
             "as a user gets it (ms) | VTK with back-face culling (ms) | VTK culled / core | "
             "VTK culled / core, each round |",
             "|---:|---:|---:|---:|---:|---:|---:|"]
    for level in levels:
        core, plain, culled = best["core"][level], best["vtk"][level], best["vtk-cull"][level]
        per_round = ", ".join(f"{v[str(level)] / c[str(level)]:.2f}"
                              for c, v in zip(runs["core"], runs["vtk-cull"]))
        lines.append(f"| {20 * 4 ** level:,} | {_acmr_of(level, order, mesh_dir):.2f} | {core:.1f} | {plain:.1f} "
                     f"| {culled:.1f} | {culled / core:.2f}× | {per_round} |")
    lines += ["", f"Best of {rounds} rounds of a median of {frames} frames (after {WARM_UP} warm-up frames); "
              f"core GL: {runs['core'][0]['gl']}; VTK GL: {runs['vtk'][0]['gl']}; "
              f"load average at the end: {', '.join(f'{x:.2f}' for x in os.getloadavg())}."]
    return "\n".join(lines)


def _acmr_of(level: int, order: str, mesh_dir: Path) -> float:
    """The order's ACMR as the renderers get it (the file order: the builtin's)."""
    ordered_obj(level, mesh_dir)
    info = json.loads((mesh_dir / f"icosphere-{level}.json").read_text())
    return info["acmr"] if order == "best" else info["file_order_acmr"]


# -- where the core's frame goes ------------------------------------------------------

PROFILE_THREADS = (None, 1, 2, 4)  # LP_NUM_THREADS per process (None: llvmpipe's default, one per core)
PROFILE_SIZES = ((1280, 720), (640, 360), (320, 180))
TRIVIAL_VERTEX = """#version 330
in vec3 in_position;
in vec3 in_normal;
uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;
out vec3 v_position;
out vec3 v_normal;
void main() {
    vec4 p = u_model_view * vec4(in_position, 1.0);
    v_position = p.xyz;
    v_normal = u_normal_matrix * in_normal;
    gl_Position = u_projection * p;
}
"""
# The same two varyings as the Phong program, read at the least cost.
TRIVIAL_FRAGMENT = """#version 330
in vec3 v_position;
in vec3 v_normal;
out vec4 f_colour;
void main() { f_colour = vec4(v_normal * 0.5 + 0.5 + 0.0 * v_position, 1.0); }
"""


def profile_worker(level: int, frames: int, source: str) -> dict:
    """Each part of the core's frame of `source`, median and best ms."""
    import moderngl

    from app.render.headless import HeadlessRenderer
    from app.render.uniforms import set_uniforms
    from app.render.frame import frame_uniforms
    from app.render.variant import Variant
    scene = scene_for(level, source)
    parts: dict[str, tuple[float, float]] = {}
    with HeadlessRenderer(WIDTH, HEIGHT) as core:
        ctx = core.ctx
        parts["frame (draw + read)"] = _timed(lambda: core.render(scene), frames)
        parts["draw alone (+ finish)"] = _timed(lambda: (core.draw(scene), ctx.finish()), frames)
        core.draw(scene)
        ctx.finish()
        parts["read-back alone"] = _timed(core.read, frames)
        mesh = core.renderer.gpu_mesh(scene.mesh)
        mesh.auto_reorder = False  # reordered at the frames' second draw above; held from here
        program = core.renderer.program(Variant.of(scene))

        # From here the frames draw the core's program and GPU copy directly
        # (the uniforms as the frames above wrote them): clear, state, draw.
        def pipeline_part(setup, teardown, draw=True):
            def frame():
                core.target.framebuffer.use()
                core.target.framebuffer.clear(0.1, 0.1, 0.1, 1.0, depth=1.0)
                ctx.enable_only(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
                ctx.cull_face = "back"
                setup()
                if draw:
                    mesh.draw(program)
                teardown()
                ctx.finish()
            return frame
        nothing = lambda: None  # noqa: E731
        parts["the same draw alone, no Python around it (+ finish)"] = _timed(pipeline_part(nothing, nothing), frames)
        parts["clear alone (+ finish)"] = _timed(pipeline_part(nothing, nothing, draw=False), frames)
        parts["vertex stage alone (rasterizer discard)"] = _timed(pipeline_part(
            lambda: ctx.enable(moderngl.RASTERIZER_DISCARD), lambda: ctx.disable(moderngl.RASTERIZER_DISCARD)),
            frames)
        parts["+ clipping, culling, setup, binning (1-pixel scissor)"] = _timed(pipeline_part(
            lambda: setattr(ctx, "scissor", (0, 0, 1, 1)), lambda: setattr(ctx, "scissor", None)), frames)
        trivial = ctx.program(vertex_shader=TRIVIAL_VERTEX, fragment_shader=TRIVIAL_FRAGMENT)
        matrices = core.renderer.frame_matrices(scene, core.target.viewport)
        set_uniforms(trivial, frame_uniforms(scene, matrices))
        vao = mesh.vertex_array(trivial)

        def trivial_frame():
            core.target.framebuffer.use()
            core.target.framebuffer.clear(0.1, 0.1, 0.1, 1.0, depth=1.0)
            ctx.enable_only(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
            vao.render(moderngl.TRIANGLES)
            core.read()
        parts["frame with a trivial fragment shader (draw + read)"] = _timed(trivial_frame, frames)
        trivial.release()
    for width, height in PROFILE_SIZES[1:]:
        with HeadlessRenderer(width, height) as small:
            parts[f"frame at {width}x{height}"] = _timed(lambda: small.render(scene), frames)
    return {name: list(value) for name, value in parts.items()}


def _timed(frame, frames: int) -> tuple[float, float]:
    for _ in range(WARM_UP):
        frame()
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        frame()
        times.append(time.perf_counter() - start)
    return 1000.0 * statistics.median(times), 1000.0 * min(times)


def profile(level: int, frames: int, rounds: int, load: int, mesh_dir: Path) -> str:
    source, ratio = ordered_obj(level, mesh_dir)
    results: dict = {threads: [] for threads in PROFILE_THREADS}
    for round_ in range(rounds):
        for threads in PROFILE_THREADS:
            env = dict(os.environ)
            env.pop("LP_NUM_THREADS", None)
            if threads is not None:
                env["LP_NUM_THREADS"] = str(threads)
            command = [sys.executable, __file__, "--worker", "profile", "--level", str(level),
                       "--frames", str(frames), "--mesh-dir", str(mesh_dir)]
            done = subprocess.run(command, check=True, capture_output=True, text=True, env=env)
            results[threads].append(json.loads(done.stdout.strip().splitlines()[-1]))
            print(f"profile round {round_ + 1}, LP_NUM_THREADS={threads or 'default'}", file=sys.stderr, flush=True)
    names = list(results[None][0])
    head = " | ".join(f"LP_NUM_THREADS={t or 'default'}" for t in PROFILE_THREADS)
    lines = [f"The core's frame of icosphere:{level} ({20 * 4 ** level:,} triangles, vertex-cache order, "
             f"ACMR {ratio:.2f}), {WIDTH}x{HEIGHT} unless named; competing load: {load or 'none'}. "
             f"Median / best ms, best median of {rounds} rounds of {frames} frames:", "",
             f"| part | {head} |", "|---|" + "---:|" * len(PROFILE_THREADS)]
    for name in names:
        cells = []
        for threads in PROFILE_THREADS:
            median = min(run[name][0] for run in results[threads])
            best = min(run[name][1] for run in results[threads])
            cells.append(f"{median:.1f} / {best:.1f}")
        lines.append(f"| {name} | {' | '.join(cells)} |")
    lines += ["", f"Load average at the end: {', '.join(f'{x:.2f}' for x in os.getloadavg())}."]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--levels", type=int, nargs="+", default=list(LEVELS))
    parser.add_argument("--order", choices=(*ORDERS, "both"), default="both")
    parser.add_argument("--load", type=int, default=0, help="CPU-bound processes to run beside the benchmark")
    parser.add_argument("--profile", action="store_true", help="time the core's frame taken apart")
    parser.add_argument("--level", type=int, default=7, help="the sphere --profile times")
    parser.add_argument("--mesh-dir", type=Path, default=DEFAULT_MESH_DIR,
                        help="where the ordered OBJs are written (once) and read")
    parser.add_argument("--images", default=None, help="save each renderer's first-round frame here (PNG)")
    parser.add_argument("--worker", choices=(*RENDERERS, "profile"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker == "profile":
        print(json.dumps(profile_worker(args.level, args.frames, ordered_obj(args.level, args.mesh_dir)[0])))
        return
    if args.worker:
        source_of = sources(args.order, args.levels, args.mesh_dir)
        if args.worker == "core":
            print(json.dumps(core_worker(args.levels, args.frames, args.images, args.order, source_of)))
        else:
            print(json.dumps(vtk_worker(args.levels, args.frames, args.worker == "vtk-cull", args.images,
                                        args.order, source_of)))
        return
    if args.images:
        Path(args.images).mkdir(parents=True, exist_ok=True)
    for level in args.levels if not args.profile else [args.level]:
        ordered_obj(level, args.mesh_dir)  # written before any timing
    with CompetingLoad(args.load):
        if args.profile:
            print(profile(args.level, args.frames, args.rounds, args.load, args.mesh_dir))
            return
        for order in ORDERS if args.order == "both" else (args.order,):
            runs = side_by_side(args.levels, args.frames, args.rounds, args.images, order, args.mesh_dir)
            print(table(runs, args.levels, args.frames, args.rounds, order, args.load, args.mesh_dir), "\n",
                  flush=True)


if __name__ == "__main__":
    main()
