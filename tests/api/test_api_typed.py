"""The scripting API's typed values: a Scene, Light or Material built in
Python (or changed by with_) is refused with the JSON loader's own message."""
from __future__ import annotations

import math

import pytest

import app
from app.scene import load_scene

# (typed build, the same value as a scene file, the key path the file's error names)
CASES = {
    "shading name": (lambda: app.Scene(shading="bogus"), {"shading": "bogus"}, "shading"),
    "light type": (lambda: app.Light(type="spto"), {"lights": [{"type": "spto"}]}, "lights[0].type"),
    "nine lights": (lambda: app.Scene(lights=(app.Light(),) * 9), {"lights": [{}] * 9}, "lights"),
    "no light": (lambda: app.Scene().with_(lights=()), {"lights": []}, "lights"),
    "NaN shininess": (lambda: app.Material(shininess=math.nan),
                      {"material": {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "specular": [0, 0, 0],
                                    "shininess": math.nan}}, "material.shininess"),
    "cutoff out of range": (lambda: app.Light(type="spot").with_(cutoff_deg=95),
                            {"lights": [{"type": "spot", "cutoff_deg": 95}]}, "lights[0].cutoff_deg"),
    "edge wider than the cone": (lambda: app.Light(type="spot", cutoff_deg=20.0, edge_deg=25.0),
                                 {"lights": [{"type": "spot", "cutoff_deg": 20.0, "edge_deg": 25.0}]},
                                 "lights[0].edge_deg"),
    "colour above 1": (lambda: app.Material().with_(diffuse=(1.5, 0, 0)),
                       {"material": {"ambient": [0, 0, 0], "diffuse": [1.5, 0, 0], "specular": [0, 0, 0],
                                     "shininess": 1}}, "material.diffuse[0]"),
    "background NaN": (lambda: app.Scene().with_(background=(math.nan, 0, 0)),
                       {"background": [math.nan, 0, 0]}, "background[0]"),
    "camera at its target": (lambda: app.Scene(camera=app.Camera(eye=(0, 0, 0))),
                             {"camera": {"eye": [0, 0, 0]}}, "camera.target"),
    "zero image": (lambda: app.Scene(image=app.ImageSize(0, 10)), {"image": {"width": 0, "height": 10}},
                   "image.width"),
}


@pytest.mark.parametrize("case", CASES)
def test_a_bad_typed_value_gets_the_loaders_message(case):
    build, as_file, file_path = CASES[case]
    with pytest.raises(app.SceneError) as from_file:
        load_scene(as_file)
    with pytest.raises(app.SceneError) as typed:
        build()
    assert from_file.value.path == file_path
    assert typed.value.message == from_file.value.message
    assert str(typed.value).count("\n") == 0
    # Named from the typed value down: "Light: type: ...", "Scene: lights: ...".
    assert typed.value.source in ("Scene", "Light", "Material")
    assert file_path.endswith(typed.value.path)


def test_scene_error_is_a_value_error():
    assert issubclass(app.SceneError, ValueError)
    with pytest.raises(ValueError, match=r'^Scene: shading: expected one of "flat", "gouraud", "phong", '
                                         r'got "toon"$'):
        app.Scene().with_(shading="toon")


@pytest.mark.parametrize("build, message", [
    (lambda: app.Scene(material="gold"), 'Scene: material: expected a Material, got "gold"'),
    (lambda: app.Scene(lights=app.Light()), "Scene: lights: expected a tuple of Light, got Light"),
    (lambda: app.Scene(lights=(app.Light(), 3)), "Scene: lights[1]: expected a Light, got 3"),
])
def test_a_part_of_the_wrong_type_is_named(build, message):
    with pytest.raises(app.SceneError) as error:
        build()
    assert str(error.value) == message


def test_good_typed_values_pass_and_equal_the_loaded_ones():
    scene = app.Scene(shading="gouraud", lights=(app.Light(type="spot", cutoff_deg=25.0, edge_deg=5.0),),
                      material=app.Material(shininess=10.0, name=None))
    loaded = load_scene({"shading": "gouraud", "lights": [{"type": "spot", "cutoff_deg": 25.0, "edge_deg": 5.0}],
                         "material": {"ambient": list(app.Material().ambient),
                                      "diffuse": list(app.Material().diffuse),
                                      "specular": list(app.Material().specular), "shininess": 10.0}})
    assert scene == loaded
    assert scene.with_(shading="flat").shading == "flat"
    assert app.Light().with_(type="directional").type == "directional"
    # A spot's soft edge waits while the light is of another type (as the window keeps it).
    assert app.Light(type="spot", edge_deg=5.0).with_(type="point").edge_deg == 5.0


@pytest.mark.parametrize("value, key, names", [
    (app.Scene(), "shininess", "format, mesh, transform, shading"),
    (app.Material(), "alpha", "ambient, diffuse, specular, shininess, name, emission"),
    (app.Light(), "colour", "type, space, position, direction"),
])
def test_with_an_unknown_field_is_a_scene_error(value, key, names):
    """A typo in with_ gets the one line a scene file's unknown key gets
    ("KEY: unknown key (expected one of: …)"), as a SceneError, not a TypeError."""
    with pytest.raises(app.SceneError) as caught:
        value.with_(**{key: 1})
    message = str(caught.value)
    assert message.startswith(f"{type(value).__name__}: {key}: unknown key (expected one of: {names}")
    assert "\n" not in message
