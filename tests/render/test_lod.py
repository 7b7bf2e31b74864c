"""Levels of detail by measured error (app.mesh.levels, app.render.lod).

The bound is checked where it is promised, in pictures: each mesh is drawn
in full and with max_error = 1 and 2, and the two 8-bit pictures may differ
by more than that many levels at no more than 0.1 % of the mesh's pixels,
while a coarser level than the full mesh is drawn. The smooth mesh is the
icosphere (327,680 triangles), the bumpy one the same sphere displaced by a
dozen seeded waves (a scanned-like surface with its normals computed from
the faces by the loader).
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from app.bench.lod import bumpy_positions
from app.mesh.builtins import icosphere
from app.mesh.levels import build_levels, levels_of
from app.mesh.model import MeshData
from app.mesh.nearest import Rings, closest_on_rings
from app.mesh.prepare import prepare
from app.render import lod
from app.scene.errors import SceneError
from app.scene.model import Camera, ImageSize, Light, Material, MeshSpec, Scene

WIDTH, HEIGHT = 1280, 720
PIXEL_SHARE = 0.001  # the "outside at most 0.1 % of the mesh's pixels"
SPOT = Light(type="spot", position=(1.5, 2.0, 2.5), direction=(-0.5, -0.7, -1.0), cutoff_deg=35.0,
             exponent=8.0, attenuation=(1.0, 0.05, 0.0))
# A less shiny material (pewter's colours, shininess 10): the bumpy mesh's
# normals turn too much at its levels for emerald's tight highlight at 1 level.
SATIN = Material(ambient=(0.105882, 0.058824, 0.113725), diffuse=(0.427451, 0.470588, 0.541176),
                 specular=(0.333333, 0.333333, 0.521569), shininess=10.0, name=None)


def bumpy_obj(path, level: int = 7) -> str:
    """The bench's bumpy sphere (seeded waves on the icosphere) as an OBJ
    without normals: the loader computes them, as for a scanned file."""
    points, faces = bumpy_positions(level)
    with open(path, "w") as out:
        out.write("".join(f"v {x:.9f} {y:.9f} {z:.9f}\n" for x, y, z in points))
        out.write("".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in faces))
    return str(path)


@pytest.fixture(scope="module")
def bumpy(tmp_path_factory):
    return bumpy_obj(tmp_path_factory.mktemp("lod") / "bumpy.obj")


def scene_of(source: str, material: Material = Material(), shading: str = "phong") -> Scene:
    return Scene(mesh=MeshSpec(source), lights=(SPOT,), material=material, shading=shading,
                 camera=Camera(eye=(0.0, 0.4, 2.6)), image=ImageSize(WIDTH, HEIGHT))


@pytest.fixture(scope="module")
def renderer(pool):
    return pool.get(WIDTH, HEIGHT, float_target=False)


def mesh_pixels(scene: Scene, image: np.ndarray) -> np.ndarray:
    background = np.round(np.asarray(scene.background) * 255).astype(int)
    return np.any(image.astype(int) != background, axis=2)


@pytest.mark.parametrize("case", ["smooth", "bumpy"])
@pytest.mark.parametrize("max_error", [1, 2])
def test_bound_holds_and_a_coarser_level_is_drawn(renderer, bumpy, case, max_error):
    scene = scene_of("builtin:icosphere:7") if case == "smooth" else scene_of(bumpy, SATIN)
    full = renderer.render(scene).astype(int)
    assert renderer.last_choice.level is None
    coarse = renderer.render(scene, max_error=max_error).astype(int)
    choice = renderer.last_choice
    assert choice.level is not None and choice.triangles < 327_680
    assert choice.bound < max_error
    on_mesh = mesh_pixels(scene, full) | mesh_pixels(scene, coarse)
    beyond = np.abs(coarse - full).max(axis=2) > max_error
    assert beyond.sum() <= PIXEL_SHARE * mesh_pixels(scene, full).sum()
    assert on_mesh.sum() > 300_000  # the mesh fills a good part of the picture


def test_a_larger_allowance_never_draws_a_finer_level(renderer):
    scene = scene_of("builtin:icosphere:7")
    drawn = []
    for max_error in (0.5, 1, 2, 4, 8):
        renderer.render(scene, max_error=max_error)
        drawn.append(renderer.last_choice.triangles)
    assert drawn == sorted(drawn, reverse=True)
    assert drawn[-1] < drawn[0]


def test_zero_is_the_full_mesh_exactly(renderer):
    scene = scene_of("builtin:icosphere:7")
    first = renderer.render(scene).copy()
    assert np.array_equal(renderer.render(scene, max_error=0), first)
    assert renderer.last_choice.level is None and renderer.last_choice.triangles == 327_680


@pytest.mark.parametrize("shading", ["flat", "gouraud"])
def test_flat_and_gouraud_draw_the_full_mesh(renderer, shading):
    scene = scene_of("builtin:icosphere:7", shading=shading)
    full = renderer.render(scene).copy()
    assert np.array_equal(renderer.render(scene, max_error=8), full)
    assert renderer.last_choice.level is None


def test_a_small_mesh_has_no_levels(renderer):
    scene = scene_of("builtin:icosphere:4")  # 5,120 triangles: drawn as it is
    full = renderer.render(scene).copy()
    assert np.array_equal(renderer.render(scene, max_error=8), full)
    assert renderer.renderer.lod_levels(scene.mesh) == ()


def test_a_mesh_far_away_may_use_a_coarser_level(renderer):
    """The silhouette's share of the budget grows with the mesh's size on screen."""
    near = scene_of("builtin:icosphere:7")
    far = Scene(**{**near.__dict__, "camera": Camera(eye=(0.0, 1.6, 10.4))})
    renderer.render(near, max_error=4)
    near_triangles = renderer.last_choice.triangles
    renderer.render(far, max_error=4)
    assert renderer.last_choice.triangles <= near_triangles


@pytest.mark.parametrize("value", [-1, math.nan, math.inf, 256, "one", True])
def test_a_bad_max_error_is_refused_by_name(renderer, value):
    with pytest.raises(SceneError, match="max_error"):
        renderer.render(scene_of("builtin:icosphere:2"), max_error=value)


def test_levels_are_built_once_per_mesh_and_keep_its_frame(renderer):
    mesh = renderer.renderer.prepared_mesh(MeshSpec("builtin:icosphere:7"))
    levels = levels_of(mesh)
    assert levels_of(mesh) is levels
    assert [level.triangles for level in levels] == sorted(level.triangles for level in levels)
    for level in levels:
        assert level.mesh.closed and np.array_equal(level.mesh.to_object, mesh.to_object)
        lengths = np.linalg.norm(level.mesh.normals, axis=1)
        assert np.allclose(lengths, 1.0)
        # On the unit sphere the normal at a point is the point's direction:
        # a level's normals are the full surface's, so nearly radial.
        radial = level.mesh.positions / np.linalg.norm(level.mesh.positions, axis=1, keepdims=True)
        assert np.degrees(np.arccos(np.clip(np.sum(radial * level.mesh.normals, 1), -1, 1))).max() < 0.5
        # The measured deviation against an independent one: the sphere's
        # vertices' distance from the level's surface is at least the level's
        # vertices' own distance from the unit sphere (the surface passes them).
        off_sphere = np.abs(np.linalg.norm(level.mesh.positions, axis=1) - 1.0)
        assert level.distance >= off_sphere.mean()
        assert 0 < level.mean_distance <= level.distance


def test_hard_edges_keep_their_vertices():
    """A seam of split vertices (two normals at one point) is a border to the
    simplifier: every seam vertex survives, with its own normal."""
    sphere = icosphere(6)
    south = sphere.positions[sphere.faces].mean(axis=1)[:, 2] < 0
    positions, normals, faces = sphere.positions.copy(), sphere.normals.copy(), sphere.faces.copy()
    # The southern faces get copies of their vertices, with normals turned by 10°.
    southern = np.unique(faces[south])
    copies = np.arange(positions.shape[0], positions.shape[0] + southern.size)
    remap = np.arange(positions.shape[0])
    remap[southern] = copies
    turned = normals[southern] + np.array([0.0, 0.0, math.tan(math.radians(10))])
    positions = np.concatenate([positions, positions[southern]])
    normals = np.concatenate([normals, turned / np.linalg.norm(turned, axis=1, keepdims=True)])
    faces[south] = remap[faces[south]]
    mesh = prepare(MeshData(positions, normals, faces, True, "seamed"), normalize=False)
    seam = np.intersect1d(np.unique(faces[south]) - positions.shape[0] + southern.size,
                          np.arange(southern.size))
    seam_points = {tuple(p) for p in positions[copies[seam]][np.isin(southern[seam], faces[~south])]}
    levels = build_levels(mesh)
    assert levels
    for level in levels:
        kept = {}
        for point, normal in zip(map(tuple, level.mesh.positions), level.mesh.normals):
            kept.setdefault(point, []).append(normal)
        assert seam_points <= kept.keys()
        assert all(len(kept[p]) == 2 for p in seam_points)
        assert level.mesh.closed


def test_closest_points_on_a_flat_grid():
    """Points above a flat grid: the distance is the height, the normal the
    interpolated one (here a linear field, so exact), also from a far-off start."""
    n = 20
    xs, ys = np.meshgrid(np.arange(n + 1.0), np.arange(n + 1.0))
    positions = np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], 1)
    index = np.arange(xs.size).reshape(n + 1, n + 1)
    a, b, c, d = index[:-1, :-1].ravel(), index[:-1, 1:].ravel(), index[1:, :-1].ravel(), index[1:, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, d], 1), np.stack([a, d, c], 1)])
    tilt = np.stack([0.01 * positions[:, 0], np.zeros(xs.size), np.ones(xs.size)], 1)
    rng = np.random.default_rng(1)
    points = np.stack([rng.uniform(2, 18, 200), rng.uniform(2, 18, 200), rng.uniform(-2, 2, 200)], 1)
    start = index[np.clip(np.round(points[:, 1]).astype(int) + 1, 0, n),
                  np.clip(np.round(points[:, 0]).astype(int) - 1, 0, n)]  # a ring off the right one
    distance, normal = closest_on_rings(points, start, positions, tilt, faces, Rings.of(faces, positions.shape[0]))
    assert np.allclose(distance, np.abs(points[:, 2]), atol=1e-12)
    expected = np.stack([0.01 * points[:, 0], np.zeros(200), np.ones(200)], 1)
    assert np.allclose(normal, expected / np.linalg.norm(expected, axis=1, keepdims=True), atol=1e-12)


@pytest.mark.parametrize("exponent", [1.0, 2.0, 8.0, 76.8, 500.0])
def test_slope_of_power_is_the_largest_slope(exponent):
    angles = np.linspace(0, math.pi / 2, 400_001)
    slopes = np.abs(np.diff(np.cos(angles) ** exponent) / np.diff(angles))
    assert lod.slope_of_power(exponent) == pytest.approx(slopes.max(), rel=1e-4)


def test_slope_of_power_below_one():
    """cos^0 is constant; cos^x for 0 < x < 1 grows without bound at 90°."""
    assert lod.slope_of_power(0.0) == 0.0
    assert lod.slope_of_power(0.5) == math.inf
    near = math.pi / 2 - 1e-9
    assert (math.cos(near - 1e-12) ** 0.5 - math.cos(near) ** 0.5) / 1e-12 > 1e3


def test_render_image_takes_max_error():
    from app.api import render_image
    scene = Scene(mesh=MeshSpec("builtin:icosphere:7"), lights=(SPOT,), camera=Camera(eye=(0.0, 0.4, 2.6)),
                  image=ImageSize(320, 180))
    full = render_image(scene).astype(int)
    coarse = render_image(scene, max_error=2).astype(int)
    assert np.array_equal(render_image(scene, max_error=0), full)
    beyond = np.abs(coarse - full).max(axis=2) > 2
    assert beyond.sum() <= PIXEL_SHARE * mesh_pixels(scene, full).sum()
    with pytest.raises(SceneError, match="max_error"):
        render_image(scene, max_error=-2)


def scene_json(path) -> str:
    """The bench scene as a scene file (spec'd format 1), 640x360."""
    data = {"format": 1, "mesh": {"source": "builtin:icosphere:7"}, "camera": {"eye": [0.0, 0.4, 2.6]},
            "lights": [{"type": "spot", "position": [1.5, 2.0, 2.5], "direction": [-0.5, -0.7, -1.0],
                        "cutoff_deg": 35.0, "exponent": 8.0, "attenuation": [1.0, 0.05, 0.0]}],
            "image": {"width": 640, "height": 360}}
    path.write_text(json.dumps(data), encoding="utf-8")
    return str(path)


def test_render_command_takes_max_error(tmp_path, capsys):
    from PIL import Image

    from app.cli import main
    scene = scene_json(tmp_path / "s.json")
    assert main(["render", scene, "--out", str(tmp_path / "full.png")]) == 0
    assert main(["render", scene, "--out", str(tmp_path / "lod.png"), "--max-error", "2"]) == 0
    full = np.asarray(Image.open(tmp_path / "full.png").convert("RGB")).astype(int)
    coarse = np.asarray(Image.open(tmp_path / "lod.png").convert("RGB")).astype(int)
    background = np.round(np.multiply((0.1, 0.1, 0.1), 255)).astype(int)
    on_mesh = np.any(full != background, axis=2).sum()
    assert (np.abs(coarse - full).max(axis=2) > 2).sum() <= PIXEL_SHARE * on_mesh
    assert not np.array_equal(coarse, full)  # a level was drawn, not the full mesh
    capsys.readouterr()


@pytest.mark.parametrize("value", ["-1", "nan", "lots", "256"])
def test_render_command_refuses_a_bad_max_error_in_one_line(tmp_path, capsys, value):
    from app.cli import main
    out = tmp_path / "out.png"
    assert main(["render", scene_json(tmp_path / "s.json"), "--out", str(out), "--max-error", value]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--max-error" in err and not out.exists()


def test_a_renderer_that_builds_levels_elsewhere_draws_the_full_mesh_meanwhile(gl_context):
    """The window builds levels on a worker thread: until they exist a frame
    asking for max_error draws the full mesh exactly, and says which mesh wants them."""
    from app.render.headless import HeadlessRenderer
    with HeadlessRenderer(160, 90, ctx=gl_context) as renderer:
        wanted = []
        renderer.renderer.levels_wanted = wanted.append
        scene = Scene(mesh=MeshSpec("builtin:icosphere:6"), lights=(SPOT,), camera=Camera(eye=(0.0, 0.4, 2.6)),
                      image=ImageSize(160, 90))
        full = renderer.render(scene).copy()
        assert np.array_equal(renderer.render(scene, max_error=2), full)
        mesh = renderer.renderer.prepared_mesh(scene.mesh)
        assert wanted == [mesh] and renderer.last_choice.level is None
        levels_of(mesh)  # as the worker would
        renderer.render(scene, max_error=2)
        assert renderer.last_choice.level is not None and len(wanted) == 1


def test_the_window_s_level_builder_builds_in_another_process(renderer):
    """The levels come back from the worker process as they are built here."""
    import time

    from app.mesh.levels import cached_levels
    from app.mesh.load import load_mesh
    from app.ui.window.level_builder import LevelBuilder
    mesh = load_mesh("builtin:icosphere:6")
    builder = LevelBuilder()
    try:
        builder.want(mesh)
        builder.want(mesh)  # asked again while building: one build
        deadline = time.monotonic() + 120
        while (builder.built == 0 or builder.busy) and time.monotonic() < deadline:
            time.sleep(0.05)
        levels = cached_levels(mesh)
        assert builder.built == 1 and not builder.busy
        here = build_levels(mesh)
        assert [l.triangles for l in levels] == [l.triangles for l in here]
        for there, local in zip(levels, here):
            assert np.array_equal(there.mesh.faces, local.mesh.faces)
            assert there.distance == local.distance and there.normal_angle == local.normal_angle
    finally:
        builder.close()


def test_a_build_done_before_its_callback_is_attached_does_not_deadlock():
    """A future already done runs its callback in the caller, inside want()."""
    from concurrent.futures import Future

    from app.mesh.levels import cached_levels
    from app.mesh.load import load_mesh
    from app.ui.window.level_builder import LevelBuilder

    class DonePool:
        def submit(self, fn, *args):
            future = Future()
            future.set_result(fn(*args))
            return future

        def shutdown(self, **_):
            pass
    mesh = load_mesh("builtin:icosphere:5")
    builder = LevelBuilder()
    builder._pool = DonePool()
    builder.want(mesh)  # would hang here with a plain lock
    assert builder.built == 1 and not builder.busy and cached_levels(mesh) is not None
