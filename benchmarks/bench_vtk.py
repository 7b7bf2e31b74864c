"""The render core against VTK, side by side (measured, never asserted).

    .venv/bin/pip install -e ".[vtk]"
    .venv/bin/python benchmarks/bench_vtk.py [--frames 30] [--rounds 3] [--levels 5 6 7 8]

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

Each renderer runs in its own process (`--worker NAME`), the three processes
one after the other, `--rounds` times, so that load from elsewhere weighs on
all alike; a process reports the median of `--frames` frames per size after
5 warm-up frames, and the table gives the best (lowest) median over the
rounds. VTK gets the very arrays the core draws (positions and normals as
float32, the faces in the order the mesh has them), the same camera, light
and material.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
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
WARM_UP = 5


def scene_for(level: int) -> Scene:
    return Scene(mesh=MeshSpec(f"builtin:icosphere:{level}"), lights=(SPOT,), camera=CAMERA,
                 image=ImageSize(WIDTH, HEIGHT))


def median_ms(frame, frames: int) -> float:
    for _ in range(WARM_UP):
        frame()
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        frame()
        times.append(time.perf_counter() - start)
    return 1000.0 * statistics.median(times)


# -- the core -----------------------------------------------------------------

def core_worker(levels, frames: int, image_dir: str | None) -> dict:
    from app.render.headless import HeadlessRenderer
    result = {}
    with HeadlessRenderer(WIDTH, HEIGHT) as core:
        result["gl"] = f"{core.ctx.info['GL_RENDERER']}, {core.ctx.info['GL_VERSION']}"
        for level in levels:
            scene = scene_for(level)
            result[str(level)] = median_ms(lambda: core.render(scene), frames)
            _save(image_dir, "core", level, core.render(scene))
    return result


# -- VTK ------------------------------------------------------------------------

class VtkScene:
    """The benchmark scene in VTK: one actor, one scene light, no headlight."""

    def __init__(self, level: int, cull: bool):
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
        self._to_numpy = vtk_to_numpy
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)  # as the core: no MSAA (VTK's default is 8)
        self.window.SetSize(WIDTH, HEIGHT)
        self.renderer = vtk.vtkRenderer()
        self.window.AddRenderer(self.renderer)
        scene = scene_for(level)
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


def vtk_worker(levels, frames: int, cull: bool, image_dir: str | None) -> dict:
    import vtk
    result = {"vtk": vtk.vtkVersion.GetVTKVersion()}
    for level in levels:
        scene = VtkScene(level, cull)
        result[str(level)] = median_ms(scene.frame, frames)
        result.setdefault("gl", scene.gl_renderer())
        _save(image_dir, "vtk-cull" if cull else "vtk", level, scene.frame()[::-1])
        scene.window.Finalize()
    return result


def _save(image_dir: str | None, name: str, level: int, image: np.ndarray) -> None:
    if image_dir:
        from PIL import Image
        Image.fromarray(np.ascontiguousarray(image[..., :3])).save(Path(image_dir) / f"{name}-{level}.png")


# -- the side-by-side run ----------------------------------------------------------

def run_worker(name: str, levels, frames: int, image_dir: str | None) -> dict:
    command = [sys.executable, __file__, "--worker", name, "--frames", str(frames),
               "--levels", *map(str, levels)]
    if image_dir:
        command += ["--images", image_dir]
    done = subprocess.run(command, check=True, capture_output=True, text=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def side_by_side(levels, frames: int, rounds: int, image_dir: str | None) -> dict:
    runs: dict[str, list[dict]] = {name: [] for name in RENDERERS}
    for round_ in range(rounds):
        for name in RENDERERS:
            runs[name].append(run_worker(name, levels, frames, image_dir if round_ == 0 else None))
            row = ", ".join(f"{runs[name][-1][str(l)]:.1f}" for l in levels)
            print(f"round {round_ + 1}: {name}: {row} ms", file=sys.stderr, flush=True)
    return runs


def table(runs: dict, levels, frames: int, rounds: int) -> str:
    best = {name: {l: min(r[str(l)] for r in runs[name]) for l in levels} for name in RENDERERS}
    version = runs["vtk"][0]["vtk"]
    lines = [f"| triangles | HeadlessRenderer (ms) | VTK {version} offscreen, as a user gets it (ms) | "
             "VTK with back-face culling (ms) | VTK culled / core |",
             "|---:|---:|---:|---:|---:|"]
    for level in levels:
        core, plain, culled = best["core"][level], best["vtk"][level], best["vtk-cull"][level]
        lines.append(f"| {20 * 4 ** level:,} | {core:.1f} | {plain:.1f} | {culled:.1f} | {culled / core:.2f}× |")
    lines += ["", f"Best of {rounds} rounds of a median of {frames} frames (after {WARM_UP} warm-up frames); "
              f"core GL: {runs['core'][0]['gl']}; VTK GL: {runs['vtk'][0]['gl']}; "
              f"load average at the end: {', '.join(f'{x:.2f}' for x in os.getloadavg())}."]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--levels", type=int, nargs="+", default=list(LEVELS))
    parser.add_argument("--images", default=None, help="save each renderer's first-round frame here (PNG)")
    parser.add_argument("--worker", choices=RENDERERS, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker == "core":
        print(json.dumps(core_worker(args.levels, args.frames, args.images)))
    elif args.worker:
        print(json.dumps(vtk_worker(args.levels, args.frames, args.worker == "vtk-cull", args.images)))
    else:
        if args.images:
            Path(args.images).mkdir(parents=True, exist_ok=True)
        print(table(side_by_side(args.levels, args.frames, args.rounds, args.images),
                    args.levels, args.frames, args.rounds))


if __name__ == "__main__":
    main()
