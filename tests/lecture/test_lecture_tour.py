"""The lecture tour's steps (issue 18): both languages load and agree, every
step's scenes render headless and show what the step says, and a broken tour
file is refused with one line naming the file and the key."""
from __future__ import annotations

from dataclasses import replace
import json
import math
from importlib import resources

import numpy as np
import pytest

from app.lecture.tour import LANGUAGES, check_same_steps, load_tour, load_tours, tour_from_dict
from app.model.lighting import TERMS
from app.render.headless import HeadlessRenderer
from app.scene.errors import SceneError

# The lecture's own order (its slides), as issue 18 lists it.
LECTURE_ORDER = ["models", "ambient", "diffuse", "attenuation", "specular", "alpha", "materials", "model",
                 "light_types", "spot", "shading", "gouraud_phong"]
LEVEL = 1.0 / 255.0


@pytest.fixture(scope="module")
def tours():
    return load_tours()


@pytest.fixture(scope="module")
def draw(gl_context):
    """draw(scene, term) -> (float picture, mask of the mesh's pixels), background black."""
    renderers = {}

    def render(scene, term="sum"):
        size = (scene.image.width, scene.image.height)
        if size not in renderers:
            renderers[size] = HeadlessRenderer(*size, float_target=True, ctx=gl_context)
        r = renderers[size]
        black = scene.with_(background=(0.0, 0.0, 0.0))
        # the mesh covers the background: its pixels are the same on black and on white
        on_mesh = np.all(r.render(black) == r.render(scene.with_(background=(1.0, 1.0, 1.0))), axis=-1)
        picture = r.render(black, term)
        assert np.isfinite(picture).all()
        return picture, on_mesh
    yield render
    for r in renderers.values():
        r.close()


def test_both_languages_walk_the_lectures_steps_in_order(tours):
    for language in LANGUAGES:
        assert [s.id for s in tours[language].steps] == LECTURE_ORDER
    en, es = tours["en"], tours["es"]
    assert all(a.title != b.title and a.text != b.text for a, b in zip(en.steps, es.steps))
    assert [s.scene for s in en.steps] == [s.scene for s in es.steps]
    assert en.step("model").code and "vec4 phong(vec3 N, vec3 L, vec3 V)" in es.step("model").code
    assert [s.equations for s in en.steps if s.equations] == [(1,), (2,), (3,), (4, 5), (4,), (6,)]


@pytest.mark.parametrize("language", LANGUAGES)
def test_every_steps_scenes_render(draw, tours, language):
    for step in tours[language].steps:
        for scene in step.pane_scenes:
            picture, on_mesh = draw(scene)
            assert on_mesh.mean() > 0.05, step.id
            assert picture[on_mesh].max() > 0.1, step.id


def _spread(values):
    return float(values.max() - values.min())


def test_models(draw, tours):
    step = tours["en"].step("models")
    flat, phong = step.pane_scenes
    assert flat.with_(shading="phong") == phong
    (a, mesh), (b, _) = draw(flat), draw(phong)
    assert np.abs(a - b)[mesh].max() > 10 * LEVEL   # one illumination model, two pictures


def test_ambient_pane_is_one_colour_ka_la(draw, tours):
    scene = tours["en"].step("ambient").scene
    pane, mesh = draw(scene, "ambient")
    ka_la = np.multiply(scene.material.ambient, scene.lights[0].ambient)   # no emission, no global ambient
    assert not any(scene.material.emission) and not any(scene.lighting.global_ambient)
    assert np.abs(pane[mesh] - ka_la).max() <= LEVEL / 2


def test_diffuse_pane_peaks_at_kd_ld_and_is_dark_facing_away(draw, tours):
    scene = tours["en"].step("diffuse").scene
    pane, mesh = draw(scene, "diffuse")
    kd_ld = np.multiply(scene.material.diffuse, scene.lights[0].diffuse)
    assert np.abs(pane[mesh].max(axis=0) - kd_ld).max() <= 2 * LEVEL    # N·L = 1 where N points at the light
    assert (pane[mesh].max(axis=-1) == 0.0).mean() > 0.05                # the side turned away is unlit


def test_attenuation_divides_by_a_bd_cd2(draw, tours):
    step = tours["en"].step("attenuation")
    scene = step.scene
    a, b, c = scene.lights[0].attenuation
    assert (b, c) != (0.0, 0.0)
    attenuated, mesh = draw(scene, "diffuse")
    plain, _ = draw(scene.with_(lights=(tours["en"].step("diffuse").scene.lights[0],)), "diffuse")
    # Every point of the unit sphere is between |Lp| − 1 and |Lp| + 1 from the light.
    distance = math.dist(scene.lights[0].position, (0, 0, 0))
    lowest = 1.0 / (a + b * (distance + 1) + c * (distance + 1) ** 2)
    highest = 1.0 / (a + b * (distance - 1) + c * (distance - 1) ** 2)
    lit = mesh[..., None] & (plain > 40 * LEVEL)
    ratio = attenuated[lit] / plain[lit]
    assert lowest - 0.02 <= ratio.min() and ratio.max() <= highest + 0.02
    assert ratio.max() < 0.8


def test_specular_pane_is_a_highlight_of_ks_ls(draw, tours):
    scene = tours["en"].step("specular").scene
    pane, mesh = draw(scene, "specular")
    ks_ls = np.multiply(scene.material.specular, scene.lights[0].specular)
    assert np.all(pane[mesh].max(axis=0) >= 0.95 * ks_ls)
    assert (pane[mesh].max(axis=-1) > LEVEL).mean() < 0.5


def test_alpha_step_narrows_the_highlight(draw, tours):
    step = tours["en"].step("alpha")
    assert [s.material.shininess for s in step.pane_scenes] == [3.0, 10.0, 100.0]
    areas = []
    for scene in step.pane_scenes:
        pane, mesh = draw(scene, "specular")
        areas.append(int((pane[..., 0] > 0.5 * pane[..., 0].max()).sum()))
    assert areas[0] > areas[1] > areas[2] > 0, areas


def test_materials_step_shows_emerald_beside_others(draw, tours):
    step = tours["en"].step("materials")
    emerald, gold, chrome = step.pane_scenes
    assert (emerald.material.name, gold.material.name, chrome.material.name) == ("emerald", "gold", "chrome")
    assert emerald.material.shininess == 0.6 * 128
    green, mesh = draw(emerald)
    assert green[mesh][:, 1].mean() > 2 * green[mesh][:, 0].mean()
    yellow, mesh = draw(gold)
    assert yellow[mesh][:, 0].mean() > 1.5 * yellow[mesh][:, 2].mean()


def test_model_step_terms_add_up(draw, tours):
    scene = tours["en"].step("model").scene
    panes = {t: draw(scene, t)[0] for t in TERMS}
    mesh = draw(scene)[1]
    assert panes["sum"][mesh].max() < 1.0
    added = panes["ambient"] + panes["diffuse"] + panes["specular"]
    assert np.abs(added - panes["sum"])[mesh].max() < 1e-5


def test_light_types_step_directional_lights_a_plane_evenly(draw, tours):
    point, directional = tours["en"].step("light_types").pane_scenes
    (p, mesh), (d, _) = draw(point, "diffuse"), draw(directional, "diffuse")
    assert _spread(d[mesh].max(axis=-1)) <= LEVEL          # L constant: N·L the same everywhere
    assert _spread(p[mesh].max(axis=-1)) > 30 * LEVEL      # L changes across the plane


def test_spot_step_lights_a_disc_of_the_cones_size(draw, tours):
    scene = tours["en"].step("spot").scene
    light = scene.lights[0]
    pane, mesh = draw(scene, "diffuse")
    lit = (pane.max(axis=-1) > 0.0) & mesh
    # the cone meets the plane z = 0 in a disc of radius h·tan δ; the plane is [-1, 1]², seen head-on
    radius = light.position[2] * math.tan(math.radians(light.cutoff_deg))
    assert lit.sum() / mesh.sum() == pytest.approx(math.pi * radius ** 2 / 4.0, abs=0.02)


def test_shading_step_flat_paints_each_triangle_one_colour(draw, tours):
    flat, gouraud, phong = tours["en"].step("shading").pane_scenes
    triangles = 80   # builtin:icosphere:1
    colours = lambda scene: len(np.unique(np.round(draw(scene)[0][draw(scene)[1]] * 255), axis=0))
    assert colours(flat) <= triangles < 5 * triangles < colours(phong)


def test_gouraud_phong_step_gouraud_misses_the_highlight(draw, tours):
    gouraud, phong = tours["en"].step("gouraud_phong").pane_scenes
    assert draw(gouraud, "specular")[0].max() < 0.2 * draw(phong, "specular")[0].max()


# --- a broken tour file: one line naming the file and the key ---------------------

def english():
    text = resources.files("app.lecture").joinpath("tour/en.json").read_text(encoding="utf-8")
    return json.loads(text)


def broken(change):
    data = english()
    change(data)
    return data


BROKEN = [
    (lambda d: d["steps"][0]["view"].update(kind="wide"), "steps[0].view.kind", "expected one of"),
    (lambda d: d["steps"][1]["view"].update(pane="glow"), "steps[1].view.pane", "expected one of"),
    (lambda d: d["steps"][1]["view"].update(key="shading"), "steps[1].view.key", "not used by a terms view"),
    (lambda d: d["steps"][2]["scene"].update(set={"lights[0].cutoff_deg": 95}),
     "steps[2].scene.set.lights[0].cutoff_deg", "expected"),
    (lambda d: d["steps"][2]["scene"].update(set={"lights[3].ambient": [0, 0, 0]}),
     "steps[2].scene.set.lights[3].ambient", "out of range"),
    (lambda d: d["steps"][2]["scene"].update(figure="alpha-7"), "steps[2].scene.figure", "expected one of"),
    (lambda d: d["steps"][4].update(control="material.glow"), "steps[4].control", "names nothing"),
    (lambda d: d["steps"][0].pop("title"), "steps[0].title", "missing"),
    (lambda d: d["steps"][0].update(text="  "), "steps[0].text", "empty"),
    (lambda d: d["steps"][0].update(colour="red"), "steps[0].colour", "unknown key"),
    (lambda d: d["steps"][5]["view"].update(values=[3]), "steps[5].view.values", "2 to 4"),
    (lambda d: d["steps"][5]["view"].update(values=[3, -1]), "steps[5].view.values[1]", "material.shininess"),
    (lambda d: d["steps"][1].update(id="models"), "steps[1].id", "already steps[0]'s id"),
    (lambda d: d["steps"][1].update(equations=[7]), "steps[1].equations[0]", "1 to 6"),
    (lambda d: d.update(language="es"), "language", "the file's name"),
    (lambda d: d.update(steps=[]), "steps", "non-empty"),
]


@pytest.mark.parametrize("change, path, says", BROKEN, ids=[b[1] + ":" + b[2] for b in BROKEN])
def test_a_broken_tour_is_refused_naming_file_and_key(change, path, says):
    with pytest.raises(SceneError) as caught:
        tour_from_dict(broken(change), "tour/en.json", "en")
    error = caught.value
    assert (error.source, error.path) == ("tour/en.json", path)
    assert says in error.message
    assert "\n" not in str(error) and str(error).startswith(f"tour/en.json: {path}: ")


def test_a_translation_must_walk_the_same_steps():
    en = tour_from_dict(english(), "en.json", "en")
    reordered = broken(lambda d: d["steps"].reverse())
    with pytest.raises(SceneError, match=r"^es\.json: steps: expected the steps models, ambient"):
        check_same_steps(en, tour_from_dict({**reordered, "language": "es"}, "es.json", "es"), "es.json")
    moved = broken(lambda d: d["steps"][3]["view"].update(pane="specular"))
    with pytest.raises(SceneError, match=r"^es\.json: steps\[3\]\.view: differs from"):
        check_same_steps(en, tour_from_dict({**moved, "language": "es"}, "es.json", "es"), "es.json")


def test_an_unknown_language_is_refused():
    with pytest.raises(SceneError, match="language: expected one of en, es, got \"fr\""):
        load_tour("fr")


def test_numbers_beside_the_formula_are_the_scenes_live_values(tours):
    step = tours["es"].step("ambient")
    assert [(n.symbol, n.key) for n in step.numbers] == [("ka", "material.ambient"), ("La", "lights[0].ambient")]
    assert step.numbers[0].value(step.scene) == list(step.scene.material.ambient)
    moved = step.scene.with_(lights=(replace(step.scene.lights[0], ambient=(0.5, 0.25, 0.0)),))
    assert step.numbers[1].value(moved) == [0.5, 0.25, 0.0]
    with pytest.raises(SceneError) as caught:
        tour_from_dict(broken(lambda d: d["steps"][1]["numbers"][0].update(key="material.glow")), "en.json", "en")
    assert caught.value.path == "steps[1].numbers[0].key"
