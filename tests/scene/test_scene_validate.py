"""Scene validation: each kind of bad input is refused at the right key path."""
from __future__ import annotations

import pytest

from app.scene import Light, Material, SceneError, load_scene, scene_from_dict
from app.scene.model import Camera, ImageSize

NAN, INF = float("nan"), float("inf")

# (scene fragment, key path the error must name)
REFUSED = [
    ({"colour": 1}, "colour"),
    ({"lights": [{"colour": [1, 1, 1]}]}, "lights[0].colour"),
    ({"camera": {"eye": [0, 0, 3], "zoom": 2}}, "camera.zoom"),
    ({"shading": 1}, "shading"),
    ({"shading": "smooth"}, "shading"),
    ({"mesh": []}, "mesh"),
    ({"camera": {"eye": "0,0,3"}}, "camera.eye"),
    ({"camera": {"eye": [0, 3]}}, "camera.eye"),
    ({"camera": {"eye": [0, 0, 3, 1]}}, "camera.eye"),
    ({"camera": {"fov_y_deg": "45"}}, "camera.fov_y_deg"),
    ({"camera": {"fov_y_deg": True}}, "camera.fov_y_deg"),
    ({"lights": [{"position": [True, 0, 0]}]}, "lights[0].position[0]"),
    ({"two_sided": 1}, "two_sided"),
    ({"mesh": {"normalize": "yes"}}, "mesh.normalize"),
    ({"background": [NAN, 0, 0]}, "background[0]"),
    ({"camera": {"far": INF}}, "camera.far"),
    ({"transform": {"translate": [0, -INF, 0]}}, "transform.translate[1]"),
    ({"camera": {"near": 10 ** 400}}, "camera.near"),
    ({"format": 2}, "format"),
    ({"format": True}, "format"),
    ({"lights": [{"cutoff_deg": 0}]}, "lights[0].cutoff_deg"),
    ({"lights": [{"cutoff_deg": 95}]}, "lights[0].cutoff_deg"),
    ({"lights": [{"cutoff_deg": 179}]}, "lights[0].cutoff_deg"),
    ({"lights": [{"cutoff_deg": -30}]}, "lights[0].cutoff_deg"),
    ({"lights": [{}, {"attenuation": [0, 0, 0]}]}, "lights[1].attenuation"),
    ({"lights": [{"attenuation": [1, 0, -0.5]}]}, "lights[0].attenuation[2]"),
    ({"lights": [{}] * 9}, "lights"),
    ({"lights": []}, "lights"),
    ({"lights": {"type": "point"}}, "lights"),
    ({"lights": [{"type": "area"}]}, "lights[0].type"),
    ({"lights": [{"space": "eye"}]}, "lights[0].space"),
    ({"lights": [{"exponent": -1}]}, "lights[0].exponent"),
    ({"lights": [{"diffuse": [-0.1, 1, 1]}]}, "lights[0].diffuse[0]"),
    ({"lights": [{"type": "directional", "direction": [0, 0, 0]}]}, "lights[0].direction"),
    ({"lights": [{"type": "spot", "direction": [0, -0.0, 0]}]}, "lights[0].direction"),
    ({"camera": {"near": 1, "far": 1}}, "camera.far"),
    ({"camera": {"near": 2, "far": 1}}, "camera.far"),
    ({"camera": {"near": 0}}, "camera.near"),
    ({"camera": {"fov_y_deg": 0}}, "camera.fov_y_deg"),
    ({"camera": {"fov_y_deg": 180}}, "camera.fov_y_deg"),
    ({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}}, "camera.target"),
    ({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 0, 5]}}, "camera.up"),
    ({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 0, -1e-200]}}, "camera.up"),
    ({"camera": {"up": [0, 0, 0]}}, "camera.up"),
    ({"camera": {"eye": [1e308, 0, 0], "target": [-1e308, 0, 0]}}, "camera.target"),
    ({"transform": {"scale": [1, 0, 1]}}, "transform.scale[1]"),
    ({"mesh": {"crease_angle_deg": 181}}, "mesh.crease_angle_deg"),
    ({"mesh": {"source": 5}}, "mesh.source"),
    ({"mesh": {"source": "builtin:"}}, "mesh.source"),
    ({"mesh": {"source": ""}}, "mesh.source"),
    ({"image": {"width": 0}}, "image.width"),
    ({"image": {"width": 16385}}, "image.width"),
    ({"image": {"height": 1.5}}, "image.height"),
    ({"image": {"height": "600"}}, "image.height"),
    ({"background": [0, 0, 1.5]}, "background[2]"),
    ({"material": {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "specular": [0, 0, 0]}},
     "material.shininess"),
    ({"material": "unobtainium"}, "material"),
    ({"material": 5}, "material"),
    ({"material": {"ambient": [0, 0, 0], "diffuse": [1.5, 0, 0], "specular": [0, 0, 0],
                   "shininess": 1}}, "material.diffuse[0]"),
    ({"material": {"ambient": [0, 0, 0, 2], "diffuse": [0, 0, 0], "specular": [0, 0, 0],
                   "shininess": 1}}, "material.ambient[3]"),
    ({"material": {"ambient": [0, 0, 0, 1, 1], "diffuse": [0, 0, 0], "specular": [0, 0, 0],
                   "shininess": 1}}, "material.ambient"),
    ({"material": {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "specular": [0, 0, 0],
                   "shininess": -1}}, "material.shininess"),
    ({"material": {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "specular": [0, 0, 0],
                   "shininess": 1, "emission": [0, -1, 0]}}, "material.emission[1]"),
    ({"material": {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "specular": [0, 0, 0],
                   "shininess": 1, "name": 7}}, "material.name"),
]


@pytest.mark.parametrize("fragment, path", REFUSED, ids=[p for _, p in REFUSED])
def test_bad_input_names_its_key_path(fragment, path):
    with pytest.raises(SceneError) as caught:
        load_scene(fragment)
    assert caught.value.path == path
    assert caught.value.source == "<scene>"
    assert str(caught.value).startswith(f"<scene>: {path}: ")


def test_message_is_the_documented_one_line():
    with pytest.raises(SceneError) as caught:
        load_scene({"lights": [{"cutoff_deg": 95}]})
    assert caught.value.message == "expected a number in (0, 90] or exactly 180, got 95"
    assert "\n" not in str(caught.value)


@pytest.mark.parametrize("fragment, path, message", [
    # Finite, but past what the GPU holds: these once rendered an empty picture with exit 0.
    ({"transform": {"scale": [1, -1e308, 1]}}, "transform.scale[1]",
     "expected a number of either sign from 1.1754944e-38 to 1e+38 in size (the GPU's float32 holds no "
     "more than 3.4e+38, and a smaller scale makes a matrix it cannot invert), got -1e+308"),
    # Below float32's smallest normal number the model matrix is singular on the
    # GPU: 1e-320 once rendered ambient light only, with exit 0.
    ({"transform": {"scale": [1, 1, 1e-320]}}, "transform.scale[2]",
     "expected a number of either sign from 1.1754944e-38 to 1e+38 in size (the GPU's float32 holds no "
     "more than 3.4e+38, and a smaller scale makes a matrix it cannot invert), got 1e-320"),
    ({"transform": {"scale": [-1e-38, 1, 1]}}, "transform.scale[0]", None),  # a float32 denormal
    ({"transform": {"scale": [1e-300, 1, 1]}}, "transform.scale[0]", None),
    ({"camera": {"near": 1e-300, "far": 1e300}}, "camera.near",
     "expected a number at least |target - eye| / 2^24 (1.7881393432617188e-07: a 24-bit depth buffer "
     "tells nothing 3.0 away from the background with a nearer near plane), got 1e-300"),
    ({"camera": {"near": 1e-8}}, "camera.near",
     "expected a number at least |target - eye| / 2^24 (1.7881393432617188e-07: a 24-bit depth buffer "
     "tells nothing 3.0 away from the background with a nearer near plane), got 1e-08"),
])
def test_values_beyond_the_gpu_refused(fragment, path, message):
    """Values beyond what the gpu draws are refused with the range."""
    with pytest.raises(SceneError) as caught:
        load_scene(fragment)
    assert caught.value.path == path
    assert caught.value.message == message or message is None and "cannot invert" in caught.value.message


@pytest.mark.parametrize("fragment", [{"transform": {"scale": [1e38, -1e38, 2.0 ** -126]}},
                                      {"transform": {"scale": [-1.2e-38, 1, 1]}},
                                      {"camera": {"near": 3.0 / 2 ** 24, "far": 1e300}},
                                      {"camera": {"near": 0.001, "far": 1e5}},
                                      {"camera": {"near": 1e30, "far": 1e37, "eye": [0, 0, 1e31]}}])
def test_values_at_the_edge_of_what_the_gpu_draws_are_taken(fragment):
    load_scene(fragment)


def test_top_level_must_be_an_object():
    with pytest.raises(SceneError) as caught:
        scene_from_dict([])
    assert caught.value.path == ""
    assert "expected an object" in caught.value.message


@pytest.mark.parametrize("cutoff", [180, 90, 0.001, 45.5])
def test_accepted_cutoffs(cutoff):
    assert load_scene({"lights": [{"cutoff_deg": cutoff}]}).lights[0].cutoff_deg == cutoff


def test_eight_lights_and_bright_colours_accepted():
    scene = load_scene({"lights": [{"diffuse": [2, 3, 0]}] * 8})
    assert len(scene.lights) == 8
    assert scene.lights[7].diffuse == (2.0, 3.0, 0.0)


def test_point_light_may_have_a_zero_direction():
    scene = load_scene({"lights": [{"type": "point", "direction": [0, 0, 0]}]})
    assert scene.lights[0].direction == (0.0, 0.0, 0.0)


def test_up_nearly_but_not_parallel_is_accepted():
    camera = load_scene({"camera": {"up": [1e-6, 0, 1]}}).camera
    assert camera.up == (1e-6, 0.0, 1.0)


def test_numbers_become_floats_and_sizes_ints():
    scene = load_scene({"camera": {"fov_y_deg": 60}, "image": {"width": 1024.0, "height": 2}})
    assert type(scene.camera.fov_y_deg) is float and scene.camera.fov_y_deg == 60.0
    assert scene.image == ImageSize(1024, 2)
    assert type(scene.image.width) is int


def test_max_size_comes_from_the_caller():
    assert load_scene({"image": {"width": 1024}}, max_size=1024).image.width == 1024
    with pytest.raises(SceneError) as caught:
        load_scene({"image": {"width": 1025}}, max_size=1024)
    assert caught.value.path == "image.width"
    assert caught.value.message == "expected a whole number from 1 to 1024, got 1025"


def test_rgba_material_accepted_and_alpha_dropped():
    material = load_scene({"material": {"ambient": [0.1, 0.2, 0.3, 0.5], "diffuse": [1, 1, 1],
                                        "specular": [0, 0, 0, 1], "shininess": 0}}).material
    assert material == Material((0.1, 0.2, 0.3), (1.0, 1.0, 1.0), (0.0, 0.0, 0.0), 0.0, None)


def test_inline_material_keeps_its_name():
    material = load_scene({"material": {"name": "mine", "ambient": [0, 0, 0], "diffuse": [0, 0, 0],
                                        "specular": [0, 0, 0], "shininess": 5, "format": 1}}).material
    assert material.name == "mine" and material.shininess == 5.0


def test_partial_sections_keep_the_other_defaults():
    scene = load_scene({"camera": {"fov_y_deg": 30}, "lights": [{"type": "spot"}]})
    assert scene.camera == Camera(fov_y_deg=30.0)
    assert scene.lights == (Light(type="spot"),)


def test_builtin_source_kept_as_written():
    assert load_scene({"mesh": {"source": "builtin:icosphere:3"}}).mesh.source == "builtin:icosphere:3"
