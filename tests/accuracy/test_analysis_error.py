"""The error view: |mode − per-fragment reference on the finer surface| is
zero for Phong on flat meshes and fine spheres, not for Phong on the teapot,
a coarse sphere or a file mesh (its PN surface), nor for Gouraud on a shiny
sphere; the reference mesh is built once per mesh spec; the GPU heat map equals the
numpy colour map of the same levels; RMSE and max are over pixels covered in
both pictures; nothing is re-rendered, recompiled or re-uploaded unless the
scene changes."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.accuracy.error_stats import error_levels, error_stats
from app.accuracy.heat_map import (UNCOVERED, full_scale, heat_colours, heat_lut, legend_ticks,
                                   lut_index)
import time

from app.accuracy.reference import SPHERE_REFERENCE_LEVEL, reference_scene
from app.render.error_map import ErrorMap
from app.render.renderer import Renderer
from app.render.targets import OffscreenTarget
from app.scene.model import Light, Material, MeshSpec, Scene, Transform
from repo_paths import MESHES

SIZE = (96, 72)
SHINY = Material((0.05, 0.05, 0.05), (0.5, 0.4, 0.3), (1.0, 1.0, 1.0), 80.0, None)
SPHERE = Scene(mesh=MeshSpec("builtin:icosphere:2"), material=SHINY,
               lights=(Light(position=(1.0, 1.5, 3.0)),))
BLUB = str(MESHES / "blub_lowres.obj")


@pytest.fixture(scope="module")
def error_map(gl_context):
    renderer = Renderer(gl_context)
    em = ErrorMap(renderer)
    yield em
    em.release()
    renderer.release()


def heat_on_gpu(em: ErrorMap, scale: int) -> np.ndarray:
    target = OffscreenTarget(em.ctx, *SIZE)
    try:
        em.draw(target.framebuffer, target.viewport, scale)
        return target.read()
    finally:
        target.release()


def test_phong_against_itself_is_zero_everywhere(error_map):
    # A Phong icosphere is measured against the sphere (a level-7 icosphere): that one is its own reference.
    finest = SPHERE.with_(shading="phong", mesh=MeshSpec(f"builtin:icosphere:{SPHERE_REFERENCE_LEVEL}"))
    assert reference_scene(finest) == finest
    stats = error_map.update(finest, SIZE)
    assert stats.rmse == 0.0 and stats.max_level == 0
    assert 0.2 * stats.pixels < stats.covered < stats.pixels
    _, _, covered = error_map.pictures()
    heat = heat_on_gpu(error_map, full_scale("auto", stats))
    assert np.all(heat[covered] == heat_lut()[0])
    assert np.all(heat[~covered] == UNCOVERED)


def test_coarse_icosphere_against_the_sphere(error_map):
    """Phong on a coarse icosphere is measured against the sphere."""
    stats = error_map.update(SPHERE.with_(shading="phong"), SIZE)
    assert reference_scene(SPHERE.with_(shading="phong")).mesh.source == "reference:builtin:icosphere:2"
    reference = error_map.renderer.prepared_mesh(reference_scene(SPHERE).mesh)
    assert reference.data.triangle_count == 20 * 4 ** SPHERE_REFERENCE_LEVEL
    assert stats.max_level > 5, "level 2's facets differ from the sphere at its silhouette and highlight"


@pytest.mark.parametrize("source, least_max, least_rmse", [("builtin:teapot", 20, 0.3), (BLUB, 40, 2.0),
                                                           ("builtin:torus", 5, 0.1)])
def test_phong_on_a_curved_mesh_differs_from_its_finer_surface(error_map, source, least_max, least_rmse):
    scene = SPHERE.with_(mesh=MeshSpec(source), shading="phong")
    stats = error_map.update(scene, SIZE)
    assert stats.covered > 0.05 * stats.pixels
    assert stats.max_level > least_max and stats.rmse > least_rmse, stats
    gouraud = error_map.update(scene.with_(shading="gouraud"), SIZE)
    assert gouraud.rmse > stats.rmse                            # the mode's error comes on top


@pytest.mark.parametrize("source", ["builtin:plane", "builtin:cube"])
def test_phong_on_a_flat_mesh_is_exact(error_map, source):
    scene = SPHERE.with_(mesh=MeshSpec(source), shading="phong")
    stats = error_map.update(scene, SIZE)
    assert stats.covered > 0.1 * stats.pixels and stats.max_level == 0 and stats.rmse == 0.0
    assert error_map.update(scene.with_(shading="gouraud"), SIZE).max_level > 0


def test_the_reference_mesh_is_built_once_per_mesh_spec(error_map):
    scene = SPHERE.with_(mesh=MeshSpec(BLUB), shading="gouraud")
    error_map.update(scene, SIZE)
    builds, uploads = error_map.references.build_count, error_map.renderer.upload_count
    for shading, shininess in (("phong", 20.0), ("flat", 30.0), ("gouraud", 40.0)):
        error_map.update(scene.with_(shading=shading, material=replace(SHINY, shininess=shininess)), SIZE)
    assert error_map.references.build_count == builds and error_map.renderer.upload_count == uploads
    error_map.renderer.forget_meshes()                          # the window makes room on the GPU
    error_map.update(scene.with_(shading="phong"), SIZE)
    assert error_map.references.build_count == builds           # uploaded again from memory, not rebuilt
    assert error_map.renderer.upload_count == uploads + 2       # the mesh and its reference
    error_map.update(scene.with_(mesh=MeshSpec(BLUB, crease_angle_deg=30.0)), SIZE)
    assert error_map.references.build_count == builds + 1       # another spec: its own reference


def test_a_background_build_shows_nothing_until_ready(gl_context):
    renderer = Renderer(gl_context)
    em = ErrorMap(renderer, background=True)
    try:
        scene = SPHERE.with_(mesh=MeshSpec("builtin:torus"), shading="phong")
        assert em.update(scene, SIZE) is None and em.update_count == 0
        deadline = time.monotonic() + 120.0                     # a bound on a hung build, not a timing
        stats = None
        while stats is None and time.monotonic() < deadline:
            time.sleep(0.05)
            stats = em.update(scene, SIZE)
        assert stats is not None and stats.max_level > 5 and em.references.build_count == 1
    finally:
        em.release()
        renderer.release()


def test_gouraud_on_a_shiny_sphere_misses_the_highlight(error_map):
    stats = error_map.update(SPHERE.with_(shading="gouraud"), SIZE)
    assert stats.max_level > 40 and stats.rmse > 1.0
    current, reference, covered = error_map.pictures()
    levels = error_levels(current, reference)
    worst = np.unravel_index(np.argmax(np.where(covered, levels, -1)), levels.shape)
    assert reference[worst].max() > current[worst].max()       # the reference's highlight is brighter
    flat = error_map.update(SPHERE.with_(shading="flat"), SIZE)
    assert flat.max_level > 40 and flat.rmse > 1.0


@pytest.mark.parametrize("scale", ["auto", "4", "255"])
def test_gpu_heat_map_equals_the_numpy_colour_map(error_map, scale):
    stats = error_map.update(SPHERE.with_(shading="gouraud"), SIZE)
    current, reference, covered = error_map.pictures()
    levels_scale = full_scale(scale, stats)
    expected = heat_colours(error_levels(current, reference), covered, levels_scale)
    assert np.array_equal(heat_on_gpu(error_map, levels_scale), expected)


def test_error_stats_cover_only_drawn_pixels(error_map, pool):
    """Pictures are the renderers and stats are over covered pixels."""
    scene = SPHERE.with_(shading="gouraud", mesh=MeshSpec("builtin:cube"))   # its own reference
    stats = error_map.update(scene, SIZE)
    current, reference, covered = error_map.pictures()
    assert np.array_equal(current, pool.render(scene, *SIZE, float_target=False))
    assert np.array_equal(reference, pool.render(scene.with_(shading="phong"), *SIZE, float_target=False))
    diff = np.abs(current.astype(float) - reference.astype(float))[covered]
    assert stats.rmse == pytest.approx(np.sqrt((diff ** 2).mean()))
    assert stats.max_level == diff.max() and stats.covered == covered.sum()
    background = np.round(np.asarray(scene.background) * 255)
    assert np.all(current[~covered] == background)


def test_updates_only_when_the_scene_or_size_changes(error_map):
    scene = SPHERE.with_(shading="gouraud")
    error_map.update(scene, SIZE)
    count, compiles = error_map.update_count, error_map.renderer.programs.compile_count
    mesh = error_map.renderer.gpu_mesh(scene.mesh)
    uploads = error_map.renderer.upload_count
    for _ in range(5):                                          # idle frames
        error_map.update(scene, SIZE)
    assert error_map.update_count == count
    for shininess in (10.0, 20.0, 40.0):                        # a slider moves
        error_map.update(scene.with_(material=replace(SHINY, shininess=shininess)), SIZE)
    assert error_map.update_count == count + 3
    assert error_map.renderer.programs.compile_count == compiles
    assert error_map.renderer.gpu_mesh(scene.mesh) is mesh and error_map.renderer.upload_count == uploads
    error_map.update(scene, (SIZE[0] + 8, SIZE[1]))
    assert error_map.update_count == count + 4


def test_error_stats_by_hand():
    a = np.zeros((2, 2, 3), np.uint8)
    b = a.copy()
    b[0, 0] = (3, 0, 0)
    b[1, 1] = (0, 200, 0)                                       # not covered: ignored
    covered = np.array([[True, True], [True, False]])
    stats = error_stats(a, b, covered)
    assert stats.max_level == 3 and stats.covered == 3 and stats.pixels == 4
    assert stats.rmse == pytest.approx(np.sqrt(9 / 9))
    assert error_levels(a, b).tolist() == [[3, 0], [0, 200]]
    assert error_stats(a, b, np.zeros((2, 2), bool)).rmse == 0.0


def test_auto_scale_is_99th_percentile_by_hand():
    # 1000 covered pixels: 985 at 2 levels, 10 at 6, 5 outliers at 162 (the lid knob).
    a = np.zeros((1, 1000, 3), np.uint8)
    b = a.copy()
    b[0, :985, 1] = 2
    b[0, 985:995, 2] = 6
    b[0, 995:, 0] = 162
    stats = error_stats(a, b, np.ones((1, 1000), bool))
    # nearest rank: the 990th smallest of the sorted errors is a 6
    assert stats.max_level == 162 and stats.p99_level == 6
    assert full_scale("auto", stats) == 6 and full_scale("max", stats) == 162 and full_scale("16", stats) == 16


def test_colour_map_and_legend():
    lut = heat_lut()
    assert lut.shape == (256, 3) and lut.dtype == np.uint8
    luminance = lut.astype(float) @ [0.2126, 0.7152, 0.0722]
    assert np.all(np.diff(luminance) > 0)                      # brighter with the error
    assert lut_index(np.array([0, 1, 2, 4, 9]), 4).tolist() == [0, 64, 128, 255, 255]
    assert lut_index(np.arange(256), 255).tolist() == list(range(256))
    assert legend_ticks(4) == [0, 1, 2, 3, 4] and legend_ticks(1) == [0, 1]
    assert full_scale("auto", None) == 1 and full_scale("16", None) == 16


def test_too_large_mesh_is_its_own_reference(gl_context, monkeypatch):
    """A mesh too large for a finer surface is its own reference."""
    import app.mesh.finer as finer
    monkeypatch.setattr(finer, "PN_BUDGET", 4 * 1886 - 1)     # blub split even 4 ways passes it
    renderer = Renderer(gl_context)
    em = ErrorMap(renderer)
    try:
        scene = SPHERE.with_(mesh=MeshSpec(BLUB), shading="phong")
        stats = em.update(scene, SIZE)
        assert stats.covered > 0 and stats.max_level == 0      # measured against itself
        problem = em.references.problem(reference_scene(scene).mesh)
        assert problem.endswith("1886 triangles split into 4 each would be 7544, more than the 7543 "
                                "a reference may have")
        assert em.update(scene.with_(shading="gouraud"), SIZE).max_level > 0
    finally:
        em.release()
        renderer.release()


def test_only_pixels_covered_in_both_pictures_count(error_map):
    """A sphere against one half its size: only the smaller one's pixels are in both."""
    stats = error_map.update_pair(SPHERE, SPHERE.with_(transform=Transform(scale=(0.5, 0.5, 0.5))), SIZE)
    in_big, in_small = error_map.current.covered(), error_map.reference.covered()
    assert 0 < in_small.sum() < in_big.sum()
    assert stats.covered == (in_big & in_small).sum() == in_small.sum()
