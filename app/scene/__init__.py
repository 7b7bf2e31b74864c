"""Scene description: plain data (model), its JSON files (io), presets."""
from .errors import SceneError
from .io import (list_presets, load_preset, load_scene, preset_to_dict, presets_dir,
                 save_preset, save_scene, scene_from_dict, scene_to_dict)
from .model import Camera, ImageSize, Light, Material, MeshSpec, Scene, Transform
from . import typed  # noqa: F401  (attaches the checks of typed Scene, Light and Material)

__all__ = ["SceneError", "load_scene", "save_scene", "scene_from_dict", "scene_to_dict",
           "load_preset", "save_preset", "preset_to_dict", "list_presets", "presets_dir",
           "Scene", "Material", "Light", "Camera", "Transform", "MeshSpec", "ImageSize"]
