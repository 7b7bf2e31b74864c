"""What a file the user opens or drops is, and reading it without touching
the window: a mesh, a scene JSON, a preset JSON or one of our PNGs.

Every failure is a SceneError, MeshError or OSError with a one-line message;
the caller shows it and keeps the scene as it was.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from app.api import load_scene
from app.mesh.errors import MeshError
from app.mesh.foreign import FOREIGN_SUFFIXES
from app.scene.errors import SceneError
from app.scene.jsonfile import read_json
from app.scene.materials import PRESET_KEYS, load_preset_file
from app.scene.model import Material, Scene

MESH_SUFFIXES = (".obj", *sorted(FOREIGN_SUFFIXES))
SCENE_SUFFIXES = (".json", ".png")
USER_ERRORS = (SceneError, MeshError, OSError)


@dataclass(frozen=True)
class Opened:
    """A file read: exactly one of scene, material, mesh_source is set."""
    path: str
    scene: Scene | None = None
    material: Material | None = None
    mesh_source: str | None = None

    @property
    def kind(self) -> str:
        return "scene" if self.scene else "preset" if self.material else "mesh"


def is_preset_data(data) -> bool:
    """A preset file has the four material terms at the top and nothing a
    scene has; a scene's keys (lights, camera, mesh...) never overlap them."""
    return isinstance(data, dict) and "shininess" in data and set(data) <= set(PRESET_KEYS)


def open_file(path: str | os.PathLike) -> Opened:
    """Read `path` by its type and, for JSON, by its content."""
    path = Path(os.path.abspath(os.path.expanduser(str(path))))
    suffix = path.suffix.lower()
    if path.is_dir():
        raise OSError(f"{path}: is a folder, not a file")
    if suffix in MESH_SUFFIXES:
        if not path.is_file():
            raise MeshError(str(path), "no such file")
        return Opened(str(path), mesh_source=str(path))
    if suffix == ".json" and is_preset_data(read_json(path)):
        return Opened(str(path), material=load_preset_file(path))
    if suffix in SCENE_SUFFIXES:
        return Opened(str(path), scene=load_scene(path))
    known = ", ".join((*MESH_SUFFIXES, *SCENE_SUFFIXES))
    raise SceneError(str(path), "", f"cannot open {suffix or 'a file without extension'} files "
                                    f"(known: {known})")
