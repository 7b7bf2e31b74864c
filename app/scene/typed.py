"""A Scene, Light or Material built in Python is checked as a scene file's
would be: the same readers (validate.py, materials.py) read its JSON form,
so the same one-line SceneError names what is wrong ('Light: type: expected
one of point, directional, spot, got "spto"'). Attached to the dataclasses'
__post_init__ (model.CHECKS) when app.scene is imported."""
from __future__ import annotations

import dataclasses

from .checks import Where, describe
from .io import plain, scene_to_dict
from .light_types import type_has_cone
from .materials import material_from_dict, material_to_dict
from .model import CHECKS, Light, Material, Scene
from .validate import read_light, scene_from_dict

def check_scene(scene: Scene) -> None:
    _check_parts(scene)
    scene_from_dict(scene_to_dict(scene), source="Scene")  # image up to DEFAULT_MAX_SIZE, as a file's


def _check_parts(scene: Scene) -> None:
    """Each part of the type the Scene holds (a JSON form of a str or a dict
    is for load_scene): what the readers cannot tell apart."""
    where = Where("Scene")
    for part in dataclasses.fields(Scene):
        kind = type(part.default_factory()) if part.default_factory is not dataclasses.MISSING else None
        value = getattr(scene, part.name)
        if kind is not None and not isinstance(value, kind):
            where.key(part.name).fail(f"expected a {kind.__name__}, got {describe(value)}")
    if not isinstance(scene.lights, (tuple, list)):
        where.key("lights").fail(f"expected a tuple of Light, got {describe(scene.lights)}")
    for index, light in enumerate(scene.lights):
        if not isinstance(light, Light):
            where.key("lights").index(index).fail(f"expected a Light, got {describe(light)}")


def check_light(light: Light) -> None:
    data = plain(light)
    if not type_has_cone(light.type):
        # Another type may hold a spot's edge while it waits (the window keeps
        # it across a change of type); its file form leaves it out, as here.
        del data["edge_deg"]
    read_light(data, Where("Light"))


def check_material(material: Material) -> None:
    material_from_dict(material_to_dict(material), Where("Material"))


CHECKS.update({Scene: check_scene, Light: check_light, Material: check_material})
