"""The options beyond the lecture and the classic mistakes on the GPU: the
lecture's programs unchanged, each option carrying only its own code, and
every option and mistake against the float64 reference within 2/255 in every
mode where it applies (small images: 64×48)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.render.programs import STAGES, shader_source, stage_source
from app.render.variant import Variant
from app.scene.lighting import active_mistakes
from app.scene.model import MISTAKE_MODES, OPENGL1, Camera, Light, Lighting, Material, MeshSpec, Scene, Transform
from render_checks import assert_matches_reference, compare

from glsl_text import program_text  # noqa: E402
from repo_paths import TEST_DATA

SAVED = TEST_DATA / "lecture_programs"
INCLUDES = ("phong", "face", "fullscreen", "output")
W, H = 64, 48

POINT = Light(type="point", position=(1.5, 1.2, 2.0), attenuation=(1.0, 0.05, 0.02))
DIRECTIONAL = Light(type="directional", direction=(-0.5, -0.4, -1.0), diffuse=(0.9, 0.8, 0.7))
SPOT = Light(type="spot", position=(0.3, 0.8, 2.5), direction=(-0.1, -0.3, -1.0), cutoff_deg=22.0,
             exponent=6.0, attenuation=(0.8, 0.1, 0.0), edge_deg=8.0)
LIGHTS = {"point": POINT, "directional": DIRECTIONAL, "spot": SPOT}
# A broad highlight so that Blinn/Phong and the interpolation mistakes show.
SATIN = Material(ambient=(0.10, 0.08, 0.05), diffuse=(0.5, 0.4, 0.3), specular=(0.6, 0.6, 0.6),
                 shininess=12.0, name=None)
# Non-uniform scale, so that model_view_normals differs from the normal matrix,
# and a near camera, so that perspective and affine interpolation differ.
SPHERE = Scene(mesh=MeshSpec("builtin:icosphere:1"), material=SATIN,
               transform=Transform(rotate_deg=(20.0, 30.0, 0.0), scale=(1.2, 0.7, 0.9)),
               camera=Camera(eye=(0.0, 0.0, 2.6), fov_y_deg=50.0))

OPTIONS = {
    "blinn": Lighting(specular="blinn"),
    "infinite_viewer": Lighting(viewer="infinite"),
    "ambient_attenuated": Lighting(ambient_attenuated=True),
    "global_ambient": Lighting(global_ambient=(0.3, 0.2, 0.4)),
    "srgb": Lighting(output="srgb"),
    "opengl1": OPENGL1,
    **{m: Lighting(mistakes=(m,)) for m in MISTAKE_MODES},
}


def applies(option: str, shading: str) -> bool:
    return option not in MISTAKE_MODES or shading in MISTAKE_MODES[option]


CASES = [(o, s, k) for o in OPTIONS for s in ("flat", "gouraud", "phong") for k in LIGHTS if applies(o, s)]


def lecture_variants():
    for path in sorted(SAVED.glob("*.vertex.glsl")):
        shading, sides, *lights = path.name.split(".")[0].split("-")
        yield path.name.split(".")[0], Variant(shading, sides == "two", tuple(lights))


@pytest.mark.parametrize("name, variant", list(lecture_variants()), ids=[n for n, _ in lecture_variants()])
def test_lecture_scene_compiles_to_todays_program(name, variant):
    """A scene that uses no option runs exactly the program it ran before the
    options existed (saved as compiled text in tests/data/lecture_programs)."""
    scene = Scene(shading=variant.shading, two_sided=variant.two_sided,
                  lights=tuple(Light(type=t, edge_deg=0.0) for t in variant.light_types))
    assert Variant.of(scene) == variant
    includes = {n: shader_source(n) for n in INCLUDES}
    for stage, macro in STAGES.items():
        saved = SAVED / f"{name}.{macro.split('_')[0].lower()}.glsl"
        if stage == "geometry_shader" and not variant.has_geometry_stage:
            continue
        text = program_text(stage_source(shader_source("mesh"), macro, variant.defines()), includes)
        assert text + "\n" == saved.read_text(), f"{saved.name} changed"


def test_each_option_carries_only_its_code():
    base = Scene(lights=(SPOT,))
    assert Variant.of(base.with_(lights=(replace(SPOT, edge_deg=0.0),))).options == ()
    assert Variant.of(base).options == ("SOFT_EDGE",)
    assert Variant.of(Scene(lighting=OPENGL1)).options == ("AMBIENT_ATTENUATED", "SPECULAR_BLINN",
                                                           "VIEWER_INFINITE")
    # Emission and global ambient are constant terms: no code at all.
    assert Variant.of(Scene(lighting=Lighting(global_ambient=(0.2, 0.2, 0.2)),
                            material=replace(SATIN, emission=(0.1, 0.0, 0.0)))).options == ()
    includes = {n: shader_source(n) for n in INCLUDES}
    body = shader_source("mesh")
    plain = program_text(stage_source(body, "FRAGMENT_SHADER", Variant.of(Scene()).defines()), includes)
    blinn = program_text(stage_source(body, "FRAGMENT_SHADER",
                                      Variant.of(Scene(lighting=Lighting(specular="blinn"))).defines()), includes)
    assert "specular_lobe" in blinn and "specular_lobe" not in plain
    assert "smoothstep" not in plain and "t * t * (3.0 - 2.0 * t)" not in plain
    assert "bayer8" not in plain and "srgb_encode" not in plain


@pytest.mark.parametrize("shading", ("flat", "gouraud"))
def test_a_mistake_where_it_does_not_apply_changes_nothing(pool, shading):
    """Phong-only mistakes in flat/Gouraud (and every interpolation mistake in
    flat) are ignored: the same program, the same picture."""
    inert = tuple(m for m, modes in MISTAKE_MODES.items() if shading not in modes)
    scene = SPHERE.with_(shading=shading, lights=(POINT,))
    with_mistakes = scene.with_(lighting=Lighting(mistakes=inert))
    assert active_mistakes(with_mistakes.lighting, shading) == ()
    assert Variant.of(with_mistakes) == Variant.of(scene)
    assert np.array_equal(pool.render(with_mistakes, W, H), pool.render(scene, W, H))


@pytest.mark.parametrize("option, shading, kind", CASES, ids=[f"{o}-{s}-{k}" for o, s, k in CASES])
def test_option_matches_reference(pool, option, shading, kind):
    scene = SPHERE.with_(shading=shading, lights=(LIGHTS[kind],), lighting=OPTIONS[option])
    assert_matches_reference(pool, scene, W, H, min_pixels=80)


def test_lecture_interpolation_several_lights_match_reference(pool):
    """Each light's per-vertex L and att·spot go to its own varying."""
    scene = SPHERE.with_(shading="phong", lights=(POINT, SPOT, DIRECTIONAL),
                         lighting=Lighting(mistakes=("lecture_interpolation",)))
    assert_matches_reference(pool, scene, W, H, min_pixels=80)


@pytest.mark.parametrize("option", [o for o in OPTIONS if o not in ("srgb",)])
def test_option_changes_the_picture(pool, option):
    """Each option and mistake does something visible in its mode (the checks
    above could not tell it from the lecture's model otherwise)."""
    shading = "phong" if applies(option, "phong") else "gouraud"
    scene = SPHERE.with_(shading=shading, lights=(POINT, SPOT))
    if option == "specular_everywhere":
        scene = LEAKY
    changed = scene.with_(lighting=OPTIONS[option])
    _, ref, mask = compare(pool, scene, W, H)
    _, ref_changed, _ = compare(pool, changed, W, H)
    assert np.abs(ref.colour - ref_changed.colour)[mask].max() > 4.0 / 255.0


# A light from the side and a broad lobe: the unlit half sees R·V > 0.
LEAKY = SPHERE.with_(lights=(Light(type="directional", direction=(-1.0, 0.0, 0.3)),),
                     material=replace(SATIN, shininess=2.0))


@pytest.mark.parametrize("shading", ("flat", "gouraud", "phong"))
@pytest.mark.parametrize("specular", ("phong", "blinn"))
def test_specular_everywhere_leaks_onto_the_unlit_side(pool, shading, specular):
    lighting = Lighting(specular=specular, mistakes=("specular_everywhere",))
    gpu, ref, mask = assert_matches_reference(pool, LEAKY.with_(shading=shading, lighting=lighting), W, H,
                                              min_pixels=80)
    correct, _, _ = compare(pool, LEAKY.with_(shading=shading, lighting=Lighting(specular=specular)), W, H)
    assert (gpu - correct)[mask].max() > 8.0 / 255.0


def test_emission_and_global_ambient_add_once(pool):
    scene = SPHERE.with_(lights=(POINT, DIRECTIONAL), material=replace(SATIN, emission=(0.05, 0.1, 0.0)),
                         lighting=Lighting(global_ambient=(0.2, 0.1, 0.3)))
    gpu, ref, mask = assert_matches_reference(pool, scene, W, H, min_pixels=80)
    plain, _, _ = compare(pool, scene.with_(material=SATIN, lighting=Lighting()), W, H)
    added = np.add((0.05, 0.1, 0.0), np.multiply(SATIN.ambient, (0.2, 0.1, 0.3)))
    unsaturated = mask & (gpu.max(axis=-1) < 0.95)
    assert np.allclose((gpu - plain)[unsaturated], added, atol=1.5 / 255)


@pytest.mark.parametrize("shading", ("gouraud", "phong"))
def test_soft_edge_matches_reference_and_softens(pool, shading):
    """A wide soft edge on a plane (a fine grid: flat shading's triangles are too
    small for interior pixels here; the sphere cases cover it): the falloff is
    gradual where the hard cone jumps."""
    spot = Light(type="spot", position=(0.0, 0.0, 1.5), direction=(0.0, 0.0, -1.0), cutoff_deg=30.0,
                 edge_deg=20.0, ambient=(0.0, 0.0, 0.0))
    plane = Scene(mesh=MeshSpec("builtin:plane"), shading=shading, lights=(spot,), material=SATIN,
                  camera=Camera(eye=(0.0, 0.0, 2.2)))
    gpu, ref, mask = assert_matches_reference(pool, plane, W, H, min_pixels=400)
    if shading == "phong":
        row = gpu[H // 2, :, 0]
        steps = np.abs(np.diff(row))
        assert steps.max() < 0.08 and row.max() > 0.3  # no jump of the hard cutoff's size


@pytest.mark.parametrize("shading", ("gouraud", "phong"))
def test_hard_and_soft_spots_in_one_program(pool, shading):
    """SOFT_EDGE is on for the program as a whole; a spot without an edge in it
    keeps the hard cutoff (cos γ = cos δ)."""
    hard = replace(SPOT, edge_deg=0.0, position=(-0.3, 0.8, 2.5), direction=(0.1, -0.3, -1.0))
    scene = SPHERE.with_(shading=shading, lights=(SPOT, hard))
    assert "SOFT_EDGE" in Variant.of(scene).options
    assert_matches_reference(pool, scene, W, H, min_pixels=80)
