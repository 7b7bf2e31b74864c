"""What the compare and error views set side by side: the three shading modes
(the default), "correct | this mistake" or "lecture | this option". Each pair
is two scenes that differ in that one thing, so the compare panes and the
error view's difference show exactly its effect.

- correct | mistake: the scene with no mistakes, and with only this one (the
  scene's shading mode; a mistake that does not act there gives two equal
  pictures, and the note says why).
- lecture | option: the scene with this option at the lecture's value, and
  with it on: the scene's own value where it has one, else OpenGL 1.x's
  (global ambient 0.2) or the option's other value. Emission and the soft
  edge have no such value: the scene's own is used and the note asks for one.
  "OpenGL 1.x" is the whole switch (app.scene.lighting).
- vary: 2–4 panes, each the scene with one key set to one value (materials
  side by side: the key `material`, presets by name or the current one; the
  tour's α = 3, 10, 100), as `sweep --vary` sets it."""
from __future__ import annotations

from dataclasses import replace
from functools import lru_cache

from app.scene.errors import SceneError
from app.scene.io import scene_from_dict, scene_to_dict
from app.scene.lighting import active_mistakes, switch_to_lecture, switch_to_opengl1
from app.scene.light_types import has_soft_edge
from app.scene.materials import load_preset
from app.scene.mistakes import MISTAKE_TITLES, ignored_text
from app.scene.model import LECTURE, OPENGL1, Scene
from app.sweep.keys import with_value
from app.ui.state.analysis import CONTRASTS, CURRENT, MISTAKE, OPTION, SHADING, VARY

CONTRAST_LABELS = {SHADING: "Shading modes", MISTAKE: "Correct | this mistake", OPTION: "Lecture | this option",
                   VARY: "Materials side by side"}
KEY_SYMBOLS = {"material.shininess": "α", "shading": "", "material": ""}   # how a pane's label names its key
OPTION_LABELS = {
    "opengl1": "OpenGL 1.x (all of it)", "specular": "Blinn specular", "viewer": "Infinite viewer",
    "ambient_attenuated": "Ambient attenuated", "global_ambient": "Global ambient", "emission": "Emission",
    "soft_edge": "Soft spot edge", "output": "sRGB output", "dither": "Dither",
}
OPTIONS = tuple(OPTION_LABELS)


def _lighting(scene: Scene, **changes) -> Scene:
    return scene.with_(lighting=replace(scene.lighting, **changes))


def _soft_edges(scene: Scene) -> bool:
    return any(has_soft_edge(l) for l in scene.lights)


def _lighting_values(scene: Scene) -> dict:
    """The 'on' value of each lighting-key option: the scene's if it differs from the lecture's."""
    own, on = scene.lighting, {"specular": "blinn", "viewer": "infinite", "ambient_attenuated": True,
                               "global_ambient": OPENGL1.global_ambient, "output": "srgb", "dither": True}
    return {k: (getattr(own, k) if getattr(own, k) != getattr(LECTURE, k) else v) for k, v in on.items()}


def option_pair(scene: Scene, name: str) -> tuple[Scene, Scene]:
    """(the lecture's value, the option on) of one option, all else as in `scene`."""
    if name == "opengl1":
        return switch_to_lecture(scene)[0], switch_to_opengl1(scene)[0]
    if name == "emission":
        return scene.with_(material=replace(scene.material, emission=(0.0, 0.0, 0.0))), scene
    if name == "soft_edge":
        return scene.with_(lights=tuple(replace(l, edge_deg=0.0) for l in scene.lights)), scene
    return (_lighting(scene, **{name: getattr(LECTURE, name)}),
            _lighting(scene, **{name: _lighting_values(scene)[name]}))


def mistake_pair(scene: Scene, name: str) -> tuple[Scene, Scene]:
    """(no mistakes, only this one)."""
    return _lighting(scene, mistakes=()), _lighting(scene, mistakes=(name,))


def material_label(name: str, scene: Scene) -> str:
    if name == CURRENT:
        return f"Current ({scene.material.name})" if scene.material.name else "Current material"
    return name.replace("_", " ").capitalize()


def value_label(key: str, value, scene: Scene) -> str:
    """A VARY pane's label: the material's name, the shading mode, or key = value."""
    if key == "material":
        return material_label(value, scene) if isinstance(value, str) else "material"
    if isinstance(value, str):
        return value.replace("_", " ").capitalize()
    symbol = KEY_SYMBOLS.get(key, key.rpartition(".")[2])
    return f"{symbol} = {value:g}" if isinstance(value, (int, float)) else f"{symbol} = {value}"


@lru_cache(maxsize=16)
def _varied(scene: Scene, key: str, value) -> Scene:
    """The scene with `key` set to `value` (a preset by name, for the material)."""
    if key == "material":
        return scene if value == CURRENT else scene.with_(material=load_preset(value))
    data = with_value(scene_to_dict(scene), key, list(value) if isinstance(value, tuple) else value, source="compare")
    return scene_from_dict(data, source="compare")


def vary_scenes(scene: Scene, key: str, values: tuple) -> tuple[tuple[str, Scene], ...]:
    """((label, scene), …) one per value; a value the scene refuses shows the
    scene itself, labelled with why (the View panel offers only good ones)."""
    panes = []
    for value in values:
        try:
            panes.append((value_label(key, value, scene), _varied(scene, key, value)))
        except (SceneError, OSError) as exc:
            panes.append((f"{value}: {exc}", scene))
    return tuple(panes)


def contrast_pair(scene: Scene, contrast: str, mistake: str, option: str, vary=None):
    """((label, scene), (label, scene)) to set side by side (2–4 of them for
    VARY, `vary` = (key, values)); None for the shading modes."""
    if contrast == VARY and vary is not None:
        return vary_scenes(scene, *vary)
    if contrast == MISTAKE:
        correct, mistaken = mistake_pair(scene, mistake)
        return ("Correct", correct), (MISTAKE_TITLES[mistake], mistaken)
    if contrast == OPTION:
        lecture, on = option_pair(scene, option)
        return ("Lecture", lecture), (OPTION_LABELS[option], on)
    return None


def contrast_note(scene: Scene, contrast: str, mistake: str, option: str) -> str | None:
    """Why the two sides are the same picture, where they must be."""
    if contrast == MISTAKE and not active_mistakes(replace(scene.lighting, mistakes=(mistake,)), scene.shading):
        return ignored_text(mistake, scene.shading)
    if contrast == OPTION and option == "emission" and not any(scene.material.emission):
        return "This material has no emission: set one in the Material panel."
    if contrast == OPTION and option == "soft_edge" and not _soft_edges(scene):
        return "No spot light here has a soft edge: set one in the Lights panel."
    return None

def pair_of(scene: Scene, analysis):
    """contrast_pair for the analysis state's choices (an AnalysisState)."""
    return contrast_pair(scene, analysis.contrast, analysis.contrast_mistake, analysis.contrast_option,
                         (analysis.vary_key, analysis.vary_values))


def note_of(scene: Scene, analysis) -> str | None:
    return contrast_note(scene, analysis.contrast, analysis.contrast_mistake, analysis.contrast_option)
