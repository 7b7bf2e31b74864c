"""Public API for scene and preset files: load, save, convert.

    load_scene(path_or_dict, *, max_size=16384) -> Scene
    scene_from_dict(data, *, source, base_dir, max_size) -> Scene
    scene_to_dict(scene) -> dict
    save_scene(scene, path)
    load_preset(name_or_path) -> Material, save_preset(material, path),
    preset_to_dict(material), list_presets(extra_dirs=()), presets_dir()

Every problem with the input is a SceneError naming the file and key path.
"""
from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .errors import SceneError
from .jsonfile import dumps, read_json, write_atomic
from .light_types import type_has_cone
from .materials import (list_presets, load_preset, material_to_dict, preset_to_dict,
                        presets_dir, save_preset)
from .model import Scene
from .validate import DEFAULT_MAX_SIZE, scene_from_dict

__all__ = ["SceneError", "load_scene", "scene_from_dict", "scene_to_dict", "save_scene",
           "load_preset", "save_preset", "preset_to_dict", "list_presets", "presets_dir",
           "DEFAULT_MAX_SIZE"]


def load_scene(path_or_dict: str | os.PathLike | Mapping, *, max_size: int = DEFAULT_MAX_SIZE) -> Scene:
    """Load and validate a scene from a .json file or an already-parsed dict.

    Relative paths inside are relative to the file's folder (the cwd for a
    dict). Errors name the path as given, or '<scene>' for a dict.
    """
    if isinstance(path_or_dict, Mapping):
        return scene_from_dict(path_or_dict, max_size=max_size)
    if not isinstance(path_or_dict, (str, os.PathLike)):
        raise TypeError(f"load_scene takes a path or a dict, not {type(path_or_dict).__name__}")
    path = Path(path_or_dict)
    source = str(path_or_dict)
    return scene_from_dict(read_json(path, source), source=source,
                           base_dir=path.absolute().parent, max_size=max_size)


def plain(value: Any) -> Any:
    """Dataclasses to dicts and tuples to lists, recursively (JSON-ready)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, (tuple, list)):
        return [plain(v) for v in value]
    return value


def scene_to_dict(scene: Scene) -> dict:
    """The scene as a JSON-ready dict, self-contained: the material written inline.

    The mesh source is written as stored (absolute for files), so the dict
    means the same wherever it is saved or embedded.
    """
    data = plain(scene)
    data["material"] = material_to_dict(scene.material)
    for light in data["lights"]:
        if not type_has_cone(light["type"]):
            del light["edge_deg"]  # a soft edge belongs to spot lights only
    return data


def save_scene(scene: Scene, path: str | os.PathLike) -> None:
    """Write the scene to `path` atomically, after checking it would load back.

    An invalid scene raises SceneError (source '<scene>') and writes nothing;
    an OSError from writing leaves any existing file as it was.
    """
    checked = scene_from_dict(scene_to_dict(scene))
    write_atomic(path, dumps(scene_to_dict(checked)))
