"""Loading scene files: the spec's example, defaults, files, parse errors, paths."""
from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from app.scene import Material, Scene, SceneError, load_scene, save_preset
from repo_paths import ROOT

SPEC = ROOT / "docs" / "scene-format.md"


def spec_example() -> dict:
    """The first ```json block of docs/scene-format.md: the example (and default) scene."""
    assert SPEC.is_file(), f"the scene format is documented at {SPEC}"
    block = re.search(r"```json\n(.*?)```", SPEC.read_text(encoding="utf-8"), re.DOTALL)
    return json.loads(block.group(1))


def write(path: Path, text: str | bytes) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    return path


def test_spec_example_is_the_default_scene():
    assert load_scene(spec_example()) == Scene()


def test_empty_object_is_the_default_scene():
    assert load_scene({}) == Scene()


def test_defaults_hold_the_spec_values():
    scene = Scene()
    assert scene.material == Material((0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568),
                                      (0.633, 0.727811, 0.633), 76.8, "emerald")
    assert scene.lights[0].ambient == (0.2, 0.2, 0.2)
    assert (scene.image.width, scene.image.height) == (800, 600)
    assert scene.camera.near == 0.01 and scene.camera.far == 100.0


def test_spec_example_file_loads(tmp_path):
    path = write(tmp_path / "example.json", json.dumps(spec_example(), indent=2))
    assert load_scene(path) == Scene()
    assert load_scene(str(path)) == Scene()


def test_error_names_the_file_as_given(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write(tmp_path / "scene.json", '{"lights": [{"cutoff_deg": 95}]}')
    with pytest.raises(SceneError) as caught:
        load_scene("scene.json")
    assert str(caught.value) == ("scene.json: lights[0].cutoff_deg: "
                                 "expected a number in (0, 90] or exactly 180, got 95")


def test_malformed_json_names_line_and_column(tmp_path):
    path = write(tmp_path / "bad.json", '{\n  "shading": "phong",\n  "two_sided": true\n  "x": 1\n}')
    with pytest.raises(SceneError) as caught:
        load_scene(path)
    assert caught.value.source == str(path)
    assert "line 4 column 3" in caught.value.message


@pytest.mark.parametrize("text, expected", [
    # json's own messages end in "at", for a position it would append: ours comes first.
    (b'{"shading": "ph\x01ong"}', "line 1 column 16: invalid control character (U+0001) in a string "
                                   "(write it as \\u0001)"),
    (b'{"shading": "phong', "line 1 column 13: a string starts here and never ends (no closing quote)"),
])
def test_malformed_json_messages_read_to_the_end(tmp_path, text, expected):
    with pytest.raises(SceneError) as caught:
        load_scene(write(tmp_path / "bad.json", text))
    assert caught.value.message == f"invalid JSON at {expected}"


@pytest.mark.parametrize("literal", ["NaN", "Infinity", "-Infinity"])
def test_non_finite_literal_refused_with_its_position(tmp_path, literal):
    text = '{"mesh": {"source": "NaN Infinity.obj"},\n "background": [0, ' + literal + ', 0]}'
    path = write(tmp_path / "nan.json", text)
    with pytest.raises(SceneError) as caught:
        load_scene(path)
    assert caught.value.message.startswith(f"line 2 column 20: {literal} is not allowed")


def test_number_overflowing_to_infinity_refused(tmp_path):
    with pytest.raises(SceneError) as caught:
        load_scene(write(tmp_path / "big.json", '{"camera": {"far": 1e400}}'))
    assert caught.value.path == "camera.far"
    assert caught.value.message == "expected a finite number, got Infinity"


def test_duplicate_key_refused(tmp_path):
    with pytest.raises(SceneError) as caught:
        load_scene(write(tmp_path / "dup.json", '{"camera": {"near": 1, "near": 2}}'))
    assert caught.value.path == "camera.near"


def test_missing_file(tmp_path):
    missing = tmp_path / "nope.json"
    with pytest.raises(SceneError) as caught:
        load_scene(missing)
    assert caught.value.source == str(missing)
    assert caught.value.message.startswith("cannot read the file")


def test_folder_instead_of_file(tmp_path):
    with pytest.raises(SceneError) as caught:
        load_scene(tmp_path)
    assert caught.value.message.startswith("cannot read the file")


def test_bad_utf8(tmp_path):
    with pytest.raises(SceneError) as caught:
        load_scene(write(tmp_path / "latin1.json", b'{"material": "\xe9meraude"}'))
    assert caught.value.message == "not valid UTF-8 (byte 0xe9 at offset 14)"


def test_utf8_byte_order_mark_accepted(tmp_path):
    path = write(tmp_path / "bom.json", b'\xef\xbb\xbf{"shading": "flat"}')
    assert load_scene(path).shading == "flat"


def test_empty_file(tmp_path):
    with pytest.raises(SceneError) as caught:
        load_scene(write(tmp_path / "empty.json", ""))
    assert "line 1 column 1" in caught.value.message


def test_relative_mesh_path_is_relative_to_the_scene_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    path = write(tmp_path / "scenes" / "s.json", '{"mesh": {"source": "../meshes/box.obj"}}')
    assert load_scene(path).mesh.source == str(tmp_path / "meshes" / "box.obj")
    assert load_scene(Path("scenes/s.json")).mesh.source == str(tmp_path / "meshes" / "box.obj")


def test_relative_mesh_path_in_a_dict_is_relative_to_the_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert load_scene({"mesh": {"source": "box.obj"}}).mesh.source == str(tmp_path / "box.obj")


def test_absolute_mesh_path_kept(tmp_path):
    absolute = str(tmp_path / "m.obj")
    path = write(tmp_path / "sub" / "s.json", json.dumps({"mesh": {"source": absolute}}))
    assert load_scene(path).mesh.source == absolute


def test_material_by_preset_name():
    assert load_scene({"material": "ruby"}).material.name == "ruby"
    assert load_scene({"material": "ruby"}).material.shininess == 76.8


def test_material_by_path_relative_to_the_scene(tmp_path):
    mine = Material((0.1, 0.1, 0.1), (0.5, 0.5, 0.5), (1.0, 1.0, 1.0), 12.0, "mine")
    (tmp_path / "scenes" / "looks").mkdir(parents=True)
    save_preset(mine, tmp_path / "scenes" / "looks" / "mine.json")
    path = write(tmp_path / "scenes" / "s.json", '{"material": "looks/mine.json"}')
    assert load_scene(path).material == mine


def test_error_inside_a_referenced_preset_names_that_file(tmp_path):
    preset = write(tmp_path / "p.json", '{"ambient": [0,0,0], "diffuse": [0,0,0], '
                                        '"specular": [0,0,0], "shininess": "high"}')
    with pytest.raises(SceneError) as caught:
        load_scene(write(tmp_path / "s.json", '{"material": "p.json"}'))
    assert (caught.value.source, caught.value.path) == (str(preset), "shininess")
