"""Undo and redo as plain data: the scenes the user went through, each with
the name of the change that made it ("Diffuse Ld", "Add light").

The scene is immutable, so a step is a snapshot. The window records one at
the end of a frame in which the scene changed and nothing is being dragged
(app.ui.window.app), so a slider's or a gizmo's whole drag is one step."""
from __future__ import annotations

from dataclasses import dataclass, fields

from app.scene.model import LECTURE, OPENGL1, Scene

HISTORY_LIMIT = 200     # steps kept; older ones are forgotten
CAMERA_MERGE_S = 1.0    # wheel ticks and key nudges of the camera this close are one step

# What a change is called: the panels' own labels (app.ui.panels.*).
LIGHT_FIELDS = {"ambient": "Ambient La", "diffuse": "Diffuse Ld", "specular": "Specular Ls",
                "position": "Light position", "direction": "Light direction", "type": "Light type",
                "space": "Light space", "attenuation": "Attenuation", "cutoff_deg": "Cone δ",
                "exponent": "Spot exponent", "edge_deg": "Soft edge"}
MATERIAL_FIELDS = {"ambient": "Ambient ka", "diffuse": "Diffuse kd", "specular": "Specular ks",
                   "shininess": "Shininess α", "emission": "Emission", "name": "Material name"}
LIGHTING_FIELDS = {"specular": "Specular", "viewer": "Viewer", "ambient_attenuated": "Ambient attenuated",
                   "global_ambient": "Global ambient", "output": "Output", "dither": "Dither",
                   "mistakes": "Mistakes"}
SCENE_FIELDS = {"mesh": "Mesh", "transform": "Transform", "shading": "Shading", "two_sided": "Two-sided",
                "camera": "Camera", "background": "Background", "image": "Image size", "format": "Format"}


def _changed(old, new) -> list[str]:
    return [f.name for f in fields(old) if getattr(old, f.name) != getattr(new, f.name)]


def _material_label(old, new) -> str:
    changed = _changed(old, new)
    if len([n for n in changed if n != "name"]) > 1 and new.name:
        return f"Preset {new.name}"
    named = [n for n in changed if n != "name"] or changed
    return MATERIAL_FIELDS[named[0]] if len(named) == 1 else "Material"


def _lighting_label(old_scene: Scene, new_scene: Scene) -> str:
    old, new = old_scene.lighting, new_scene.lighting
    if new != old:
        plain = new.__class__(**{**{f.name: getattr(new, f.name) for f in fields(new)},
                                 "output": "linear", "dither": False, "mistakes": ()})
        if plain == OPENGL1:
            return "OpenGL 1.x"
        if plain == LECTURE:
            return "Lecture"
    changed = _changed(old, new)
    return LIGHTING_FIELDS[changed[0]] if len(changed) == 1 else "Model options"


def _lights_label(old: tuple, new: tuple) -> str:
    if len(new) > len(old):
        return "Add light"
    if len(new) < len(old):
        return "Remove light"
    changed = {name for a, b in zip(old, new) if a != b for name in _changed(a, b)}
    return LIGHT_FIELDS[changed.pop()] if len(changed) == 1 else "Lights"


def change_label(old: Scene, new: Scene) -> str:
    """What the user did to go from `old` to `new`, in the panels' words."""
    changed = _changed(old, new)
    if changed == ["lights"]:
        return _lights_label(old.lights, new.lights)
    if set(changed) == {"lights", "lighting"} and _lighting_label(old, new) in ("OpenGL 1.x", "Lecture"):
        return _lighting_label(old, new)  # the switch that also sets the lights' ambient
    if len(changed) != 1:
        return "Scene"
    name = changed[0]
    if name == "material":
        return _material_label(old.material, new.material)
    if name == "lighting":
        return _lighting_label(old, new)
    return SCENE_FIELDS.get(name, name)


@dataclass(frozen=True)
class Step:
    label: str       # the change that led to `scene` ("" for the first)
    scene: Scene
    at_s: float = 0.0  # when it was recorded (merging camera moves)


@dataclass(frozen=True)
class History:
    """steps[at] is the scene shown; steps before it can be undone, after it redone."""
    steps: tuple[Step, ...] = ()
    at: int = 0

    @property
    def undo_label(self) -> str | None:
        return self.steps[self.at].label if self.steps and self.at > 0 else None

    @property
    def redo_label(self) -> str | None:
        return self.steps[self.at + 1].label if self.at + 1 < len(self.steps) else None


def recorded(history: History, scene: Scene, now_s: float = 0.0, limit: int = HISTORY_LIMIT) -> History:
    """The history with `scene` as the newest step (the redo steps dropped),
    unless it is the scene shown already. The first scene is the start."""
    if not history.steps:
        return History((Step("", scene, now_s),), 0)
    shown = history.steps[history.at]
    if scene == shown.scene:
        return history
    label, kept = change_label(shown.scene, scene), history.steps[:history.at + 1]
    if label == "Camera" and shown.label == "Camera" and history.at > 0 and now_s - shown.at_s < CAMERA_MERGE_S:
        kept = kept[:-1]  # one zoom or nudge of the camera, many ticks
    steps = (*kept, Step(label, scene, now_s))[-(limit + 1):]
    return History(steps, len(steps) - 1)


def undone(history: History) -> History:
    return History(history.steps, history.at - 1) if history.undo_label is not None else history


def redone(history: History) -> History:
    return History(history.steps, history.at + 1) if history.redo_label is not None else history


def shown_scene(history: History) -> Scene | None:
    return history.steps[history.at].scene if history.steps else None
