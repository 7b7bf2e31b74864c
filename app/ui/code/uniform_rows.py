"""The uniform table of the code view: one row per uniform (per array entry)
the frame writes, with the value it uploads (Renderer.frame_uniforms), and
for the values that are a scene parameter, the edit that changes the scene.

Editable: α (u_shininess), each light's attenuation (a, b, c), spot exponent
and cone (cos δ, edited as the cosine and stored as δ), and each light's
eye-space position (stored back in the light's own space: world through the
inverse view, camera as is). The premultiplied colours (kd⊙Ld…) and the
matrices are products of several parameters: shown, not edited here."""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from app.model.transforms import view_matrix
from app.scene.model import NO_CONE_DEG, Scene

MIN_CONE_DEG, MAX_CONE_DEG = 0.1, 90.0   # the Lights panel's range for δ

SHININESS, ATTENUATION, EXPONENT, CONE, POSITION = "shininess", "attenuation", "exponent", "cone", "position"
_PER_LIGHT = {"u_light_attenuation": ATTENUATION, "u_spot_exponent": EXPONENT,
              "u_spot_cos_cutoff": CONE, "u_light_position": POSITION}
MEANINGS = {
    "u_model_view": "mesh-local to eye", "u_projection": "eye to clip", "u_normal_matrix": "inverse transpose of model-view",
    "u_front_sign": "-1 when the model transform mirrors",
    "u_ambient": "emission + ka*global ambient + sum of ka*La (unless attenuated)",
    "u_shininess": "alpha", "u_light_diffuse": "kd*Ld", "u_light_specular": "ks*Ls",
    "u_light_position": "eye space", "u_light_direction": "eye space, unit", "u_light_attenuation": "(a, b, c)",
    "u_spot_cos_cutoff": "cos delta (below -1: no cone)", "u_spot_exponent": "spot exponent e",
    "u_light_ambient": "ka*La (attenuated ambient)", "u_spot_cos_inner": "cos of the soft edge's inner angle",
    "u_pixel_origin": "the viewport's corner (dither)", "u_image_height": "the viewport's height (dither)",
    "u_background": "the background colour",
}


@dataclass(frozen=True)
class UniformRow:
    label: str                 # u_shininess, u_light_attenuation[1]
    name: str                  # the uniform's name
    value: tuple               # the uploaded value, flattened; a matrix as its rows
    shape: tuple[int, ...]     # () scalar, (3,) vector, (4, 4) matrix
    param: str | None = None   # the scene parameter it edits (SHININESS…), None if read-only
    light: int | None = None

    @property
    def meaning(self) -> str:
        return MEANINGS.get(self.name, "")


def _matrix_rows(value) -> tuple[tuple, tuple[int, ...]]:
    """A column-major upload shown as the matrix it is (rows)."""
    array = np.asarray(value, dtype=np.float64)
    if array.ndim == 2:
        array = array.T
    return tuple(float(v) for v in array.reshape(-1)), array.shape


def uniform_rows(values: dict, scene: Scene) -> list[UniformRow]:
    """The rows of `values` (name -> uploaded value, as Renderer.frame_uniforms)."""
    rows = []
    for name, value in values.items():
        if isinstance(value, list):
            for i, entry in enumerate(value):
                param = _PER_LIGHT.get(name)
                if param == CONE and scene.lights[i].cutoff_deg == NO_CONE_DEG:
                    param = None   # no cone: nothing to drag
                flat, shape = _matrix_rows(entry)
                rows.append(UniformRow(f"{name}[{i}]", name, flat, shape, param, i))
            continue
        flat, shape = _matrix_rows(value)
        rows.append(UniformRow(name, name, flat, shape, SHININESS if name == "u_shininess" else None))
    return rows


def edited_scene(scene: Scene, row: UniformRow, new) -> Scene:
    """The scene with the parameter behind `row` set so the uniform becomes
    `new` (a number or a 3-tuple); the scene as is for an edit the scene
    cannot hold (all-zero attenuation, a negative value)."""
    if row.param == SHININESS:
        return replace(scene, material=replace(scene.material, shininess=max(0.0, float(new)), name=None))
    light = scene.lights[row.light]
    if row.param == ATTENUATION:
        abc = tuple(max(0.0, float(v)) for v in new)
        if not any(abc):
            return scene
        light = replace(light, attenuation=abc)
    elif row.param == EXPONENT:
        light = replace(light, exponent=max(0.0, float(new)))
    elif row.param == CONE:
        cutoff = math.degrees(math.acos(min(1.0, max(-1.0, float(new)))))
        light = replace(light, cutoff_deg=min(MAX_CONE_DEG, max(MIN_CONE_DEG, cutoff)))
    elif row.param == POSITION:
        light = replace(light, position=_stored_position(scene, light, new))
    else:
        return scene
    lights = list(scene.lights)
    lights[row.light] = light
    return replace(scene, lights=tuple(lights))


def _stored_position(scene: Scene, light, eye_position) -> tuple[float, float, float]:
    """An eye-space position in the light's own space."""
    eye = np.asarray(eye_position, dtype=np.float64)
    if light.space == "camera":
        return tuple(float(v) for v in eye)
    to_world = np.linalg.inv(view_matrix(scene.camera))
    return tuple(float(v) for v in to_world[:3, :3] @ eye + to_world[:3, 3])
