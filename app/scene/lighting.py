"""The scene's `lighting` key: options beyond the lecture and classic mistakes.

Reading (strict, like every other section), which mistakes act in a shading
mode, and the one-click switches to "OpenGL 1.x" and "Lecture" that the window
offers: pure functions from a scene to a new scene and a note for the user.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import Any

from .checks import Where, choice, describe, read_bool, read_list, read_record, vec3
from .model import (LIGHTING_SHORTHANDS, MISTAKE_MODES, MISTAKES, OPENGL1, OUTPUTS, SPECULAR_MODELS,
                    VIEWERS, Lighting, Scene)

_NON_NEGATIVE = (lambda x: x >= 0.0, "a number >= 0")


def read_mistakes(value: Any, where: Where) -> tuple[str, ...]:
    """A list of distinct mistake names."""
    items = read_list(value, where, range(len(MISTAKES) + 1), f"a list of at most {len(MISTAKES)} names")
    names: list[str] = []
    for i, item in enumerate(items):
        if item not in MISTAKES:
            where.index(i).fail(f"unknown mistake {describe(item)} (expected one of: " + ", ".join(MISTAKES) + ")")
        if item in names:
            where.index(i).fail(f'"{item}" is given more than once')
        names.append(item)
    return tuple(names)


def read_lighting(value: Any, where: Where) -> Lighting:
    """An object of options, or the shorthand "lecture" / "opengl1"."""
    if isinstance(value, str) or not isinstance(value, Mapping):
        if isinstance(value, str) and value in LIGHTING_SHORTHANDS:   # a list is not a key: no TypeError
            return LIGHTING_SHORTHANDS[value]
        names = " or ".join(f'"{name}"' for name in LIGHTING_SHORTHANDS)
        where.fail(f"expected an object or {names}, got {describe(value)}")
    return read_record(value, where, Lighting, {
        "specular": choice(SPECULAR_MODELS), "viewer": choice(VIEWERS),
        "ambient_attenuated": read_bool, "global_ambient": vec3(*_NON_NEGATIVE),
        "output": choice(OUTPUTS), "dither": read_bool, "mistakes": read_mistakes,
    })


def active_mistakes(lighting: Lighting, shading: str) -> tuple[str, ...]:
    """The scene's mistakes that act in this shading mode, in spec order. The
    others stay in the scene (switching back to a mode where they act brings
    them back) but change nothing: e.g. flat shading interpolates nothing, so
    `affine_interpolation` has nothing to act on there."""
    return tuple(m for m in MISTAKES if m in lighting.mistakes and shading in MISTAKE_MODES[m])


def switch_to_opengl1(scene: Scene) -> tuple[Scene, str]:
    """The scene with OpenGL 1.x's lighting model (output and dither kept, no
    mistakes) and every light's ambient set to 0, as OpenGL's lights have none:
    the global ambient 0.2 stands in for it (the classic materials look as in
    teapots.c). Returns the note that tells the user what changed."""
    lighting = replace(OPENGL1, output=scene.lighting.output, dither=scene.lighting.dither)
    changed = [i for i, light in enumerate(scene.lights) if any(light.ambient)]
    lights = tuple(replace(light, ambient=(0.0, 0.0, 0.0)) for light in scene.lights)
    note = "Lighting set to OpenGL 1.x (Blinn, infinite viewer, attenuated ambient, global ambient 0.2)"
    if changed:
        note += "; ambient of " + ", ".join(f"lights[{i}]" for i in changed) + \
            " set to 0 (OpenGL lights have none: the global ambient 0.2 stands in)"
    return scene.with_(lighting=lighting, lights=lights), note + "."


def switch_to_lecture(scene: Scene) -> tuple[Scene, str]:
    """The scene with the lecture's model (output and dither kept, no
    mistakes). Light ambients are left as they are; the note says so when they
    are all 0 (as after switching to OpenGL 1.x), since the lecture's lights
    stand in for the global ambient with their own (0.2 by default)."""
    lighting = replace(Lighting(), output=scene.lighting.output, dither=scene.lighting.dither)
    note = "Lighting set to the lecture's model"
    if not any(any(light.ambient) for light in scene.lights):
        note += "; every light's ambient is 0 (the lecture's default is 0.2)"
    return scene.with_(lighting=lighting), note + "."
