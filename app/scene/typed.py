"""A Scene, Light or Material built in Python is checked as a scene file's
would be: the same readers (validate.py, materials.py) read its JSON form,
so the same one-line SceneError names what is wrong ('Light: type: expected
one of point, directional, spot, got "spto"'). Attached to the dataclasses'
__post_init__ (model.CHECKS) when app.scene is imported."""
from __future__ import annotations

import dataclasses

from .checks import Where, describe
from .io import plain, scene_fields_to_dict
from .light_types import type_has_cone
from .materials import material_from_dict, material_to_dict
from .model import CHECKS, Light, Material, Scene
from .validate import read_light, scene_from_dict

# The parts of the last Scene that passed its check, by field name (the
# objects themselves, kept alive so that `is` means "this very object").
# The scene reader checks each field on its own (nothing in scene_from_dict
# reads two fields together), so a field whose value is the very object an
# earlier Scene passed with needs no second check: the parts are frozen
# dataclasses and tuples, and only one that hashes (nothing mutable, such as
# a list, anywhere inside) is remembered. What the window's drags make every
# frame (Scene.with_(camera=...), a new material while a slider moves) is
# then checked for the one part that changed, not the whole scene turned to
# JSON and read back. Only a passed check writes it: a thread that races
# another remembers one checked scene or the other.
_PASSED: dict[str, object] = {}
_FIELDS = tuple(f.name for f in dataclasses.fields(Scene))
_KINDS = {f.name: type(f.default_factory()) for f in dataclasses.fields(Scene)
          if f.default_factory is not dataclasses.MISSING}


def check_scene(scene: Scene) -> None:
    global _PASSED
    passed = _PASSED
    values = {name: getattr(scene, name) for name in _FIELDS}
    changed = [name for name in _FIELDS if name not in passed or passed[name] is not values[name]]
    if not changed:
        return
    _check_parts(scene)
    # image up to DEFAULT_MAX_SIZE, as a file's; absent fields are not read
    scene_from_dict(scene_fields_to_dict(scene, changed), source="Scene")
    _PASSED = {name: value for name, value in values.items() if name not in changed or _frozen(value)}


def _frozen(value: object) -> bool:
    """Whether nothing inside `value` can change (it hashes: no list in it)."""
    try:
        hash(value)
    except TypeError:
        return False
    return True


def _check_parts(scene: Scene) -> None:
    """Each part of the type the Scene holds (a JSON form of a str or a dict
    is for load_scene): what the readers cannot tell apart."""
    where = Where("Scene")
    for name in _FIELDS:
        kind = _KINDS.get(name)
        value = getattr(scene, name)
        if kind is not None and not isinstance(value, kind):
            where.key(name).fail(f"expected a {kind.__name__}, got {describe(value)}")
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
