"""Round trips (dict and file) and atomic saving."""
from __future__ import annotations

import json
import os
import random

import pytest

from app.scene import (Camera, ImageSize, Light, Material, MeshSpec, Scene, SceneError,
                       Transform, load_scene, save_scene, scene_to_dict)
from app.scene.model import checked_elsewhere


def unit3(rng: random.Random) -> tuple[float, float, float]:
    return tuple(rng.random() for _ in range(3))


def random_light(rng: random.Random) -> Light:
    return Light(type=rng.choice(["point", "directional", "spot"]),
                 space=rng.choice(["world", "camera"]),
                 position=tuple(rng.uniform(-5, 5) for _ in range(3)),
                 direction=(rng.uniform(-1, 1), rng.uniform(0.1, 1), rng.uniform(-1, 1)),
                 ambient=unit3(rng), diffuse=tuple(3 * c for c in unit3(rng)), specular=unit3(rng),
                 attenuation=(1.0, rng.random(), rng.random()),
                 cutoff_deg=rng.choice([180.0, rng.uniform(0.5, 90)]), exponent=rng.uniform(0, 64))


def random_scene(seed: int) -> Scene:
    """A valid scene with every field away from its default."""
    rng = random.Random(seed)
    return Scene(
        mesh=MeshSpec(rng.choice(["builtin:cube", "/abs/model.obj"]), rng.random() < 0.5,
                      rng.uniform(0, 180)),
        transform=Transform(unit3(rng), tuple(rng.uniform(-360, 360) for _ in range(3)),
                            (rng.uniform(0.1, 2), -rng.uniform(0.1, 2), 1.0)),
        shading=rng.choice(["flat", "gouraud", "phong"]), two_sided=rng.random() < 0.5,
        camera=Camera((rng.uniform(1, 9), 1.0, 5.0), unit3(rng), (0.0, 1.0, 0.0),
                      rng.uniform(1, 179), 0.1, rng.uniform(1, 1e4)),
        lights=tuple(random_light(rng) for _ in range(rng.randint(1, 8))),
        material=Material(unit3(rng), unit3(rng), unit3(rng), rng.uniform(0, 200),
                          rng.choice([None, "custom"])),
        background=unit3(rng), image=ImageSize(rng.randint(1, 4096), rng.randint(1, 4096)),
    )


SCENES = [Scene()] + [random_scene(seed) for seed in range(40)]


@pytest.mark.parametrize("scene", SCENES)
def test_dict_round_trip(scene):
    assert load_scene(scene_to_dict(scene)) == scene


@pytest.mark.parametrize("scene", SCENES[:8])
def test_file_round_trip(scene, tmp_path):
    save_scene(scene, tmp_path / "s.json")
    assert load_scene(tmp_path / "s.json") == scene


def test_dict_is_json_ready_and_self_contained():
    data = scene_to_dict(Scene())
    assert json.loads(json.dumps(data, allow_nan=False)) == data  # lists, not tuples
    assert data["camera"]["eye"] == [0.0, 0.0, 3.0]
    assert data["material"] == {"name": "emerald", "ambient": [0.0215, 0.1745, 0.0215],
                                "diffuse": [0.07568, 0.61424, 0.07568],
                                "specular": [0.633, 0.727811, 0.633], "shininess": 76.8}


def test_unnamed_material_written_without_name():
    scene = Scene(material=Material(name=None))
    assert "name" not in scene_to_dict(scene)["material"]


def test_saved_scene_loads_from_anywhere(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    scene = load_scene({"mesh": {"source": "meshes/box.obj"}})
    (tmp_path / "elsewhere").mkdir()
    save_scene(scene, tmp_path / "elsewhere" / "s.json")
    loaded = load_scene(tmp_path / "elsewhere" / "s.json")
    assert loaded.mesh.source == str(tmp_path / "meshes" / "box.obj")


def test_save_leaves_no_temporary_file(tmp_path):
    save_scene(Scene(), tmp_path / "s.json")
    save_scene(Scene(shading="flat"), tmp_path / "s.json")
    assert os.listdir(tmp_path) == ["s.json"]
    assert load_scene(tmp_path / "s.json").shading == "flat"


def test_invalid_scene_is_not_saved_and_does_not_clobber(tmp_path):
    path = tmp_path / "s.json"
    save_scene(Scene(), path)
    before = path.read_bytes()
    with pytest.raises(SceneError):  # a typed Scene is checked as it is made...
        Scene(camera=Camera(near=5.0, far=1.0))
    with checked_elsewhere():  # ...and save_scene checks again what got past that
        bad = Scene(camera=Camera(near=5.0, far=1.0))
    with pytest.raises(SceneError) as caught:
        save_scene(bad, path)
    assert caught.value.path == "camera.far"
    assert path.read_bytes() == before
    assert os.listdir(tmp_path) == ["s.json"]


def test_nan_scene_is_not_saved(tmp_path):
    with checked_elsewhere():
        bad = Scene(background=(float("nan"), 0.0, 0.0))
    with pytest.raises(SceneError):
        save_scene(bad, tmp_path / "s.json")
    assert os.listdir(tmp_path) == []


def test_failed_rename_keeps_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "s.json"
    save_scene(Scene(), path)
    before = path.read_bytes()

    def broken_replace(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError):
        save_scene(Scene(shading="flat"), path)
    assert path.read_bytes() == before
    assert os.listdir(tmp_path) == ["s.json"]


def test_failed_write_leaves_no_file(tmp_path, monkeypatch):
    def broken_fsync(fd):
        raise OSError(5, "Input/output error")

    monkeypatch.setattr(os, "fsync", broken_fsync)
    with pytest.raises(OSError):
        save_scene(Scene(), tmp_path / "s.json")
    assert os.listdir(tmp_path) == []


def test_non_utf8_mesh_name_round_trips(tmp_path):
    """Python spells such a name with lone surrogates, which UTF-8 cannot
    hold: the save once raised UnicodeEncodeError; now they are JSON escapes."""
    mesh = os.fsdecode(bytes(tmp_path) + b"/t\xffx.obj")
    assert "\udcff" in mesh
    with open(os.fsencode(mesh), "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    path = tmp_path / "s.json"
    save_scene(Scene(mesh=MeshSpec(mesh)), path)
    assert "\\udcff" in path.read_text(encoding="ascii", errors="strict")  # plain ASCII, the name escaped
    assert load_scene(path).mesh.source == mesh
