"""Materials: inline objects, preset files, and presets found by name.

A preset file is {"format": 1, "name": ..., "ambient": ..., "diffuse": ...,
"specular": ..., "shininess": ...}; a scene's inline material has the same
form. Colours are RGB or RGBA in [0, 1] (alpha checked, then dropped);
shininess is the Phong exponent itself.

A name is looked up first in the user's presets folder (app.userdirs), then
among the shipped presets (the repository's top-level presets/, which the
wheel carries inside the package as app/presets/): a preset the user saved
under a shipped name is the one that name means on their machine, in the
window, on the command line and in scene files alike.
"""
from __future__ import annotations

import os
from collections.abc import Iterable, Mapping
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any

from app import userdirs
from app.messages import quoted, shown

from .checks import (Where, check_file_name, describe, read_number, read_object, read_string,
                     read_vector, read_whole)
from .errors import SceneError
from .jsonfile import dumps, read_json, write_atomic
from .model import Material, checked_elsewhere

PRESET_KEYS = ("format", "name", "ambient", "diffuse", "specular", "shininess", "emission")
REQUIRED_KEYS = ("ambient", "diffuse", "specular", "shininess")


def presets_dir() -> Traversable:
    """The shipped presets: `app/presets/` inside an installed package (the
    wheel maps the repository's presets/ there, setup.py), else the checkout's
    top-level `presets/` beside `app/`. The package is asked first: beside an
    installed `app` lies site-packages, whose `presets` is no folder of ours."""
    packaged = resources.files("app") / "presets"
    if packaged.is_dir():
        return packaged
    return Path(__file__).resolve().parents[2] / "presets"


def preset_folders(extra_dirs: Iterable[str | os.PathLike] = ()) -> list[Path | Traversable]:
    """Where a preset name is looked up, in order, the first match winning:
    the user's presets folder, then `extra_dirs`, then the shipped presets."""
    return [userdirs.user_presets_dir(), *map(Path, extra_dirs), presets_dir()]


def looks_like_path(text: str) -> bool:
    """Whether a `material` string names a file rather than a preset."""
    return text.lower().endswith(".json") or "/" in text or os.sep in text


def _read_colour(value: Any, where: Where) -> tuple[float, float, float]:
    rgba = read_vector(value, where, lambda c: 0.0 <= c <= 1.0, "a number in [0, 1]", (3, 4))
    return rgba[:3]  # alpha is accepted for compatibility but has no meaning here


def material_from_dict(value: Any, where: Where, default_name: str | None = None) -> Material:
    """A Material from an object of the preset form (all four terms required)."""
    obj = read_object(value, where, PRESET_KEYS)
    for key in REQUIRED_KEYS:
        if key not in obj:
            where.key(key).fail("missing (ambient, diffuse, specular and shininess are all required)")
    if "format" in obj:
        read_whole(obj["format"], where.key("format"), lambda n: n == 1, "1 (the only format version)")
    name = read_string(obj["name"], where.key("name")) if "name" in obj else default_name
    with checked_elsewhere():
        return _material(obj, where, name)


def _material(obj: Mapping, where: Where, name: str | None) -> Material:
    return Material(
        ambient=_read_colour(obj["ambient"], where.key("ambient")),
        diffuse=_read_colour(obj["diffuse"], where.key("diffuse")),
        specular=_read_colour(obj["specular"], where.key("specular")),
        shininess=read_number(obj["shininess"], where.key("shininess"),
                              lambda a: a >= 0.0, "a number >= 0"),
        name=name,
        emission=_read_emission(obj["emission"], where.key("emission")) if "emission" in obj else (0.0, 0.0, 0.0),
    )


def _read_emission(value: Any, where: Where) -> tuple[float, float, float]:
    """Emission is a light the surface gives off: RGB >= 0, it may exceed 1."""
    return read_vector(value, where, lambda c: c >= 0.0, "a number >= 0")


def _preset_names(folder: Traversable) -> dict[str, Traversable]:
    try:
        entries = sorted(folder.iterdir(), key=lambda p: p.name)
    except OSError:  # a user folder that does not exist (yet) has no presets
        return {}
    return {p.name.removesuffix(".json"): p for p in entries
            if p.name.endswith(".json") and not p.name.startswith(".") and p.is_file()}


def list_presets(extra_dirs: Iterable[str | os.PathLike] = ()) -> list[tuple[str, Traversable]]:
    """(name, path) of every preset a name reaches, sorted by name.

    A name in several folders is listed once, with the file `load_preset(name)`
    reads: the user's own before `extra_dirs` before the shipped one.
    """
    found: dict[str, Traversable] = {}
    for folder in preset_folders(extra_dirs):
        for name, path in _preset_names(folder).items():
            found.setdefault(name, path)
    return sorted(found.items())


def load_preset_file(path: Path | Traversable, source: str | None = None) -> Material:
    """A Material from a preset file; a file without `name` is named by its file name."""
    source = str(path) if source is None else source
    data = read_json(path, source, regular_only=True)
    return material_from_dict(data, Where(source), default_name=Path(path.name).stem)


def _named_preset(name: str, where: Where) -> Material:
    check_file_name(name, where)  # a name is a file name too: NAME.json in the presets folder
    for folder in preset_folders():
        path = _preset_names(folder).get(name)
        if path is not None:
            return load_preset_file(path)
    where.fail(f"no preset named {quoted(name, json_spelling=True)} in {userdirs.user_presets_dir()} "
               "or among the shipped presets")


def material_from_value(value: Any, where: Where, base_dir: Path) -> Material:
    """A scene's `material`: a preset name, a preset file path, or an inline object."""
    if isinstance(value, Mapping):
        return material_from_dict(value, where)
    if not isinstance(value, str):
        where.fail(f"expected a preset name, a preset file path or an object, got {describe(value)}")
    if not value:  # else looked up as the preset named ""
        where.fail("expected a preset name, a preset file path or an object, got an empty string")
    if looks_like_path(value):
        check_file_name(value, where)
        return _preset_file_named(base_dir / value, where)
    return _named_preset(value, where)


def _preset_file_named(path: Path, where: Where) -> Material:
    """The preset file at `path`, which a scene names at `where`. A problem
    with the file as a whole (missing, unreadable, not JSON) is said as the
    scene's too: the typo may be in the scene. One inside the preset names
    the preset's file and key, where it is to be fixed."""
    try:
        return load_preset_file(path)
    except SceneError as exc:
        if exc.path or exc.source != str(path):
            raise
        where.fail(f"{shown(exc.source)}: {exc.message}")


def load_preset(name_or_path: str | os.PathLike) -> Material:
    """A preset by name (the user's presets folder, then the shipped ones) or
    by file path (relative to the cwd)."""
    if isinstance(name_or_path, str) and not looks_like_path(name_or_path):
        return _named_preset(name_or_path, Where("<preset>"))
    return load_preset_file(Path(name_or_path), str(name_or_path))


def preset_to_dict(material: Material) -> dict:
    """The preset-file form of a material (JSON-ready; `name` left out if None)."""
    return {"format": 1, **material_to_dict(material)}


def material_to_dict(material: Material) -> dict:
    """The inline form used inside a scene: name (if any), then the four terms,
    and the emission where there is one (files without it mean black)."""
    terms = {"ambient": list(material.ambient), "diffuse": list(material.diffuse),
             "specular": list(material.specular), "shininess": material.shininess}
    if any(material.emission):
        terms["emission"] = list(material.emission)
    return ({"name": material.name} if material.name is not None else {}) | terms


def save_preset(material: Material, path: str | os.PathLike) -> None:
    """Write a preset file atomically, after checking it would load back."""
    data = preset_to_dict(material)
    checked = material_from_dict(data, Where("<material>"))
    write_atomic(path, dumps(preset_to_dict(checked)))
