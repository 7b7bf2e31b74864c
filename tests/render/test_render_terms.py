"""The terms view (issue 18): each pane is the scene drawn with one term of the
sum alone, switched by #define; each matches the float64 reference of that term
(ray-cast, app/model/raycast.py, no code shared with the GPU path), and in
linear output the three terms add up to the sum."""
from __future__ import annotations

import numpy as np
import pytest

from app.export.preprocess import inline_includes, resolve_conditionals
from app.model.lighting import TERMS, lights_in_eye_space, shade
from app.model.raycast import render_reference
from app.model.transforms import view_matrix
from app.render.programs import shader_source, stage_source
from app.render.variant import Variant
from app.scene.io import scene_from_dict
from tests.render_checks import interior_mask, prepared

# Each pane within one 8-bit level of the model's own term (issue 18), plus
# float32's share (the GPU's colours are float32; the reference is float64).
ONE_LEVEL = 1.0 / 255.0 + 1e-4
SIZE = (64, 48)

# Material and lights dim enough that the sum never clamps: then, before
# clamping, ambient + diffuse + specular = sum holds in the picture too.
MATERIAL = {"ambient": [0.3, 0.25, 0.3], "diffuse": [0.3, 0.4, 0.2], "specular": [0.4, 0.3, 0.35],
            "shininess": 20, "emission": [0.02, 0.0, 0.01]}
LIGHTS = [{"type": "spot", "position": [1, 1, 2], "direction": [-1, -1, -2], "cutoff_deg": 40,
           "edge_deg": 5, "attenuation": [1, 0.1, 0], "exponent": 2},
          {"type": "directional", "direction": [0.3, -0.2, -1], "ambient": [0.1, 0.1, 0.1],
           "diffuse": [0.5, 0.5, 0.5], "specular": [0.5, 0.5, 0.5]},
          {"type": "point", "position": [-2, 0.5, 1], "diffuse": [0.2, 0.3, 0.2], "specular": [0.3, 0.3, 0.3],
           "attenuation": [1, 0, 0.05]}]
LIGHTINGS = {
    "lecture": {},
    "opengl1-like": {"specular": "blinn", "viewer": "infinite", "ambient_attenuated": True,
                     "global_ambient": [0.05, 0.05, 0.05]},
    "specular_everywhere": {"mistakes": ["specular_everywhere"]},
    "lecture_interpolation": {"mistakes": ["lecture_interpolation"], "ambient_attenuated": True},
    "normals": {"mistakes": ["no_renormalize", "model_view_normals", "affine_interpolation"]},
    "srgb-dither": {"output": "srgb", "dither": True},
}


def make_scene(shading: str, lighting: dict, **extra):
    data = {"shading": shading, "mesh": {"source": "builtin:icosphere:2"}, "material": MATERIAL,
            "lights": LIGHTS, "lighting": lighting, "background": [0, 0, 0],
            "transform": {"scale": [1, 0.8, 1], "rotate_deg": [10, 20, 0]}, "camera": {"eye": [0, 0, 2.4]},
            "image": {"width": SIZE[0], "height": SIZE[1]}, **extra}
    return scene_from_dict(data, source="<test>")


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
@pytest.mark.parametrize("name", list(LIGHTINGS))
def test_each_pane_matches_the_models_own_term(pool, shading, name):
    scene = make_scene(shading, LIGHTINGS[name])
    panes = pool.get(*SIZE).render_terms(scene)
    assert list(panes) == list(TERMS)
    mesh = prepared(scene)
    for term, gpu in panes.items():
        ref = render_reference(scene, mesh, *SIZE, term=term)
        mask = interior_mask(scene, ref, mesh)
        assert mask.sum() >= 100
        if scene.lighting.dither:   # the reference is the value before dithering: 8-bit values differ by ≤ 1
            gpu_levels, ref_levels = np.round(gpu * 255.0), 255.0 * ref.colour
            worst = np.abs(gpu_levels - ref_levels)[mask].max()
            assert worst <= 1.0 + 1e-3, f"{term}: {worst:.3f} levels"
        else:
            worst = np.abs(gpu - ref.colour)[mask].max()
            assert worst <= ONE_LEVEL, f"{term}: {worst * 255:.3f} levels"
        assert ref.colour[mask].max() > 0.01, f"{term}: the pane shows nothing to compare"


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_terms_add_up_to_the_sum_in_linear_output(pool, shading):
    scene = make_scene(shading, LIGHTINGS["opengl1-like"])
    panes = pool.get(*SIZE).render_terms(scene)   # float32 target
    on_mesh = render_reference(scene, prepared(scene), *SIZE).triangle >= 0
    assert panes["sum"][on_mesh].max() < 0.99      # nothing clamped: the identity holds exactly
    added = panes["ambient"] + panes["diffuse"] + panes["specular"]
    assert np.abs(added - panes["sum"])[on_mesh].max() < 1e-5
    assert all(panes[t][on_mesh].max() > 0.05 for t in ("ambient", "diffuse", "specular"))


def test_terms_add_up_in_8_bit_pictures_within_rounding(pool):
    scene = make_scene("phong", {})
    panes = {t: p.astype(int) for t, p in pool.get(*SIZE, float_target=False).render_terms(scene).items()}
    on_mesh = render_reference(scene, prepared(scene), *SIZE).triangle >= 0
    added = panes["ambient"] + panes["diffuse"] + panes["specular"]
    assert np.abs(added - panes["sum"])[on_mesh].max() <= 2   # three roundings against one


def test_the_sum_pane_is_the_ordinary_picture(pool):
    scene = make_scene("gouraud", LIGHTINGS["lecture_interpolation"])
    renderer = pool.get(*SIZE)
    assert np.array_equal(renderer.render_terms(scene)["sum"], renderer.render(scene))
    assert Variant.of(scene, "sum") == Variant.of(scene)


def test_model_terms_by_hand_at_one_point():
    """One point light, one point: each term worked out by hand from the spec."""
    scene = scene_from_dict({"material": {"ambient": [0.2, 0.1, 0.3], "diffuse": [0.5, 0.6, 0.7],
                                          "specular": [0.9, 0.8, 0.7], "shininess": 4, "emission": [0.01, 0.02, 0.03]},
                             "lights": [{"type": "point", "space": "camera", "position": [0, 3, 0],
                                         "ambient": [0.4, 0.4, 0.4], "attenuation": [1, 0.5, 0]}],
                             "lighting": {"global_ambient": [0.1, 0.2, 0.3]}}, source="<test>")
    P, N = np.array([[0.0, 0.0, -2.0]]), np.array([[0.0, 1.0, 0.0]])
    # L = (0, 3, 2)/√13, V = (0, 0, 1), N·L = 3/√13, R = 2N(N·L) − L = (0, 3, −2)/√13, R·V = −2/√13 < 0
    lights = lights_in_eye_space(scene.lights, view_matrix(scene.camera))
    d = np.sqrt(13.0)
    att = 1.0 / (1.0 + 0.5 * d)
    ka, kd = np.array([0.2, 0.1, 0.3]), np.array([0.5, 0.6, 0.7])
    expected = {"ambient": np.array([0.01, 0.02, 0.03]) + ka * [0.1, 0.2, 0.3] + ka * 0.4,
                "diffuse": att * kd * 3.0 / d, "specular": np.zeros(3)}
    got = {t: shade(P, N, scene.material, lights, scene.lighting, term=t)[0] for t in TERMS}
    for term, value in expected.items():
        np.testing.assert_allclose(got[term], value, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(got["sum"], sum(expected.values()), rtol=1e-12)
    # Seen from above the reflection is met: R·V = 3·3/13 − … ; the eye at the mirror direction
    P2, N2 = np.array([[0.0, 0.0, -2.0]]), np.array([[0.0, 0.0, 1.0]])
    # L = (0, 3, 2)/√13, N·L = 2/√13, R = (0, −3, 2)/√13, V = (0, 0, 1): R·V = 2/√13
    spec = shade(P2, N2, scene.material, lights, scene.lighting, term="specular")[0]
    np.testing.assert_allclose(spec, att * np.array([0.9, 0.8, 0.7]) * (2.0 / d) ** 4, rtol=1e-12)


def _fragment_source(variant: Variant) -> str:
    """The pane's fragment stage as it compiles: includes inlined, conditionals resolved."""
    body = inline_includes(shader_source("mesh"), shader_source)
    defines = {**variant.defines(), "FRAGMENT_SHADER": "1"}
    source = resolve_conditionals(stage_source(body, "FRAGMENT_SHADER", variant.defines()), defines)
    code = "\n".join(line.split("//", 1)[0] for line in source.split("\n"))   # comments may name anything
    return code.split("#line 1", 1)[1]   # past the prelude, whose defines name what is left out


def test_a_pane_carries_only_its_terms_code():
    scene = make_scene("phong", LIGHTINGS["opengl1-like"])
    ambient, diffuse, specular, whole = (_fragment_source(Variant.of(scene, t)) for t in TERMS)
    # the diffuse pane: no lobe, no shininess, no view vector's options, no ambient
    # (u_ambient is a macro for 0 there: the ambient pane's constant terms are no uniform)
    for absent in ("u_shininess", "specular_lobe", "u_light_specular", "uniform vec3 u_ambient", "u_light_ambient"):
        assert absent not in diffuse
    # the specular pane: no kd·Ld, no ambient
    for absent in ("u_light_diffuse", "uniform vec3 u_ambient", "u_light_ambient"):
        assert absent not in specular
    assert "specular_lobe" in specular and "N, H" not in diffuse
    # the ambient pane (attenuated here): each light's ka·La, no diffuse or specular
    for absent in ("u_light_diffuse", "u_light_specular", "u_shininess", "diffuse_specular"):
        assert absent not in ambient
    assert "u_light_ambient" in ambient and "attenuation(" in ambient
    # without the attenuated ambient it is one constant: no light code at all
    constant = _fragment_source(Variant.of(make_scene("phong", {}), "ambient"))
    for absent in ("u_light_", "attenuation(", "spot_factor", "LIGHT_SUM"):
        assert absent not in constant


def test_panes_add_no_uniform(pool):
    """Every uniform a pane's program reads is one the sum's program reads too."""
    for shading in ("flat", "gouraud", "phong"):
        for lighting in LIGHTINGS.values():
            scene = make_scene(shading, lighting)
            renderer = pool.get(*SIZE).renderer
            names = {t: set(renderer.program(Variant.of(scene, t))) for t in TERMS}
            for term in TERMS[:3]:
                assert names[term] <= names["sum"], (shading, lighting, term, names[term] - names["sum"])
            assert not {"u_ambient", "u_light_ambient"} & (names["diffuse"] | names["specular"])
            assert not {"u_light_diffuse", "u_light_specular", "u_shininess"} & names["ambient"]


def test_unknown_pane_is_refused():
    with pytest.raises(ValueError, match="terms: expected one of ambient, diffuse, specular, sum"):
        Variant.of(make_scene("phong", {}), "emission")


def test_draw_terms_into_one_target_is_the_strip(pool, gl_context):
    """The window's way: the four panes into four viewports of one framebuffer
    give the very pictures render_terms does (the dither indexed per pane)."""
    from app.render.targets import OffscreenTarget
    from app.render.terms import terms_strip
    scene = make_scene("gouraud", LIGHTINGS["srgb-dither"])
    renderer = pool.get(*SIZE)
    width, height = SIZE
    target = OffscreenTarget(gl_context, 4 * width, height, dtype="f4")
    try:
        renderer.renderer.draw_terms(scene, target.framebuffer,
                                     tuple((k * width, 0, width, height) for k in range(4)))
        assert np.array_equal(target.read(), terms_strip(renderer.render_terms(scene)))
    finally:
        target.release()
    with pytest.raises(ValueError, match="expected 4 viewports, got 1"):
        renderer.renderer.draw_terms(scene, renderer.target.framebuffer, ((0, 0, width, height),))
