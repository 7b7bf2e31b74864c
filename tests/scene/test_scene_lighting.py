"""The `lighting` key, material emission and spot edge_deg: read, refused at
their key paths, stored expanded, and the window's OpenGL 1.x / Lecture switches."""
from __future__ import annotations

import json

import pytest

from app.scene import SceneError, load_scene, save_scene, scene_to_dict
from app.scene.lighting import active_mistakes, switch_to_lecture, switch_to_opengl1
from app.scene.model import LECTURE, OPENGL1, Lighting, Light, Scene

SPOT = {"type": "spot", "cutoff_deg": 30}
MATERIAL = {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "specular": [0, 0, 0], "shininess": 1}
NAN = float("nan")

REFUSED = [
    ({"lighting": {"specular": "cook-torrance"}}, "lighting.specular"),
    ({"lighting": {"gamma": 2.2}}, "lighting.gamma"),
    ({"lighting": "opengl2"}, "lighting"),
    ({"lighting": 1}, "lighting"),
    ({"lighting": []}, "lighting"),   # unhashable: once a TypeError (found by test_fuzz_scene)
    ({"lighting": ["lecture"]}, "lighting"),
    ({"lighting": {"mistakes": ["no_normalize"]}}, "lighting.mistakes[0]"),
    ({"lighting": {"mistakes": ["no_renormalize", "no_renormalize"]}}, "lighting.mistakes[1]"),
    ({"lighting": {"mistakes": "no_renormalize"}}, "lighting.mistakes"),
    ({"lighting": {"global_ambient": [0.2, -0.1, 0.2]}}, "lighting.global_ambient[1]"),
    ({"lighting": {"global_ambient": [0.2, NAN, 0.2]}}, "lighting.global_ambient[1]"),
    ({"lighting": {"dither": 1}}, "lighting.dither"),
    ({"lights": [{**SPOT, "edge_deg": 31}]}, "lights[0].edge_deg"),
    ({"lights": [{**SPOT, "edge_deg": -1}]}, "lights[0].edge_deg"),
    ({"lights": [{"type": "point", "edge_deg": 5}]}, "lights[0].edge_deg"),
    ({"lights": [{"type": "directional", "edge_deg": 0}]}, "lights[0].edge_deg"),
    ({"material": {**MATERIAL, "emission": [0, float("inf"), 0]}}, "material.emission[1]"),
    ({"material": {**MATERIAL, "emission": [-0.5, 0, 0]}}, "material.emission[0]"),
]


@pytest.mark.parametrize("fragment, path", REFUSED, ids=[p for _, p in REFUSED])
def test_bad_lighting_input_names_its_key_path(fragment, path):
    with pytest.raises(SceneError) as caught:
        load_scene(fragment)
    assert caught.value.path == path
    assert "\n" not in str(caught.value)


def test_shorthands_are_the_spec_objects():
    assert load_scene({"lighting": "lecture"}).lighting == LECTURE == Lighting()
    gl = load_scene({"lighting": "opengl1"}).lighting
    assert (gl.specular, gl.viewer, gl.ambient_attenuated, gl.global_ambient) == \
        ("blinn", "infinite", True, (0.2, 0.2, 0.2))
    assert (gl.output, gl.dither, gl.mistakes) == ("linear", False, ())


def test_shorthand_is_stored_expanded(tmp_path):
    path = tmp_path / "s.json"
    save_scene(load_scene({"lighting": "opengl1"}), path)
    stored = json.loads(path.read_text())["lighting"]
    assert stored == {"specular": "blinn", "viewer": "infinite", "ambient_attenuated": True,
                      "global_ambient": [0.2, 0.2, 0.2], "output": "linear", "dither": False,
                      "mistakes": []}
    assert load_scene(path).lighting == OPENGL1


def test_new_keys_round_trip(tmp_path):
    data = {"lights": [{**SPOT, "edge_deg": 12.5}, {"type": "point"}],
            "material": {**MATERIAL, "emission": [0.1, 2.0, 0]},
            "lighting": {"output": "srgb", "dither": True, "mistakes": ["specular_everywhere"]}}
    scene = load_scene(data)
    assert scene.lights[0].edge_deg == 12.5
    assert scene.material.emission == (0.1, 2.0, 0.0)
    path = tmp_path / "s.json"
    save_scene(scene, path)
    stored = json.loads(path.read_text())
    assert "edge_deg" not in stored["lights"][1]  # only spot lights carry an edge
    assert stored["lights"][0]["edge_deg"] == 12.5
    assert load_scene(path) == scene


def test_black_emission_is_not_written():
    assert "emission" not in scene_to_dict(Scene())["material"]


def test_mistakes_act_only_where_they_apply():
    every = Lighting(mistakes=("affine_interpolation", "specular_everywhere", "lecture_interpolation",
                               "no_renormalize", "model_view_normals"))
    assert active_mistakes(every, "flat") == ("specular_everywhere",)
    assert active_mistakes(every, "gouraud") == ("model_view_normals", "specular_everywhere",
                                                 "affine_interpolation")
    assert len(active_mistakes(every, "phong")) == 5


def test_switch_to_opengl1_zeroes_light_ambients_and_says_so():
    scene = Scene(lights=(Light(), Light(type="directional", ambient=(0.0, 0.0, 0.0))),
                  lighting=Lighting(output="srgb", mistakes=("no_renormalize",)))
    switched, note = switch_to_opengl1(scene)
    assert switched.lighting == Lighting(specular="blinn", viewer="infinite", ambient_attenuated=True,
                                         global_ambient=(0.2, 0.2, 0.2), output="srgb")
    assert all(light.ambient == (0.0, 0.0, 0.0) for light in switched.lights)
    assert "lights[0]" in note and "lights[1]" not in note
    back, note = switch_to_lecture(switched)
    assert back.lighting == Lighting(output="srgb")
    assert "ambient is 0" in note
