"""Per-frame values of a scene: matrices, eye-space lights and the uniforms
that carry them. float64 throughout; cast to float32 only on upload."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.mesh.model import PreparedMesh
from app.model.lighting import cos_cutoff, cos_inner, lights_in_eye_space
from app.model.output import encode_output
from app.model.transforms import (mirrors, model_matrix, normal_matrix, projection_matrix,
                                  view_matrix)
from app.render.uniforms import column_major
from app.scene.model import NO_CONE_DEG, Scene

NO_CONE_COS = -2.0  # below any cosine: the shader's "no cone" marker


@dataclass(frozen=True)
class FrameMatrices:
    view: np.ndarray
    model_view: np.ndarray  # mesh-local -> eye (includes the float64 re-centring)
    projection: np.ndarray
    normal: np.ndarray

    @classmethod
    def of(cls, scene: Scene, mesh: PreparedMesh, width: int, height: int) -> "FrameMatrices":
        view = view_matrix(scene.camera)
        model_view = view @ model_matrix(scene.transform) @ mesh.to_object
        return cls(view, model_view, projection_matrix(scene.camera, width, height),
                   normal_matrix(model_view))


def constant_terms(scene: Scene) -> np.ndarray:
    """The part of the sum that is the same at every point: emission +
    ka⊙global_ambient, plus Σ ka⊙La unless the ambient is attenuated."""
    m, lighting = scene.material, scene.lighting
    constant = np.add(m.emission, np.multiply(m.ambient, lighting.global_ambient))
    if not lighting.ambient_attenuated:
        constant = constant + np.sum([np.multiply(m.ambient, l.ambient) for l in scene.lights], axis=0)
    return constant


def light_uniforms(scene: Scene, view: np.ndarray) -> dict:
    """Light and material uniforms, colours premultiplied in float64."""
    m = scene.material
    eye_lights = lights_in_eye_space(scene.lights, view)
    lights = [el.light for el in eye_lights]
    return {
        "u_ambient": constant_terms(scene),
        "u_light_ambient": [np.multiply(m.ambient, l.ambient) for l in lights],
        "u_shininess": m.shininess,
        "u_light_diffuse": [np.multiply(m.diffuse, l.diffuse) for l in lights],
        "u_light_specular": [np.multiply(m.specular, l.specular) for l in lights],
        "u_light_position": [el.position for el in eye_lights],
        "u_light_direction": [el.direction for el in eye_lights],
        "u_light_attenuation": [l.attenuation for l in lights],
        "u_spot_cos_cutoff": [NO_CONE_COS if l.cutoff_deg == NO_CONE_DEG else cos_cutoff(l.cutoff_deg)
                              for l in lights],
        "u_spot_exponent": [l.exponent for l in lights],
        "u_spot_cos_inner": [cos_inner(l) for l in lights],
    }


def output_uniforms(scene: Scene, viewport: tuple[int, int, int, int]) -> dict:
    """What the dither needs to index pixels from the top-left of the saved
    image (the viewport), and the background for the background pass."""
    return {"u_pixel_origin": viewport[:2], "u_image_height": float(viewport[3]),
            "u_background": scene.background}


def background_defines(scene: Scene) -> dict[str, str]:
    """The #defines of the dithered background pass (app/shaders/background.glsl);
    export-glsl writes the same pass for a dithered scene."""
    return {"DITHER": "1", **({"OUTPUT_SRGB": "1"} if scene.lighting.output == "srgb" else {})}


def clear_colour(scene: Scene) -> tuple[float, float, float]:
    """The background as written to the picture (sRGB-encoded for srgb output)."""
    return tuple(float(c) for c in encode_output(np.asarray(scene.background, dtype=np.float64),
                                                 scene.lighting.output))


def frame_uniforms(scene: Scene, matrices: FrameMatrices, viewport: tuple[int, int, int, int] | None = None) -> dict:
    """Every uniform the mesh program may read (the unused ones are skipped)."""
    values = {
        "u_model_view": column_major(matrices.model_view),
        "u_projection": column_major(matrices.projection),
        "u_normal_matrix": column_major(matrices.normal),
        "u_front_sign": -1.0 if mirrors(matrices.model_view) else 1.0,
    }
    values.update(light_uniforms(scene, matrices.view))
    if viewport is not None:
        values.update(output_uniforms(scene, viewport))
    return values


def cull_mode(scene: Scene, mesh: PreparedMesh, matrices: FrameMatrices) -> str | None:
    """'back' (or 'front' under a mirroring transform) when no back face can be
    seen: a closed, consistently oriented mesh with the eye and the whole near
    plane outside its bounding box. None when every face must be drawn."""
    if not mesh.closed:
        return None
    to_local = np.linalg.inv(matrices.model_view)
    eye_local = to_local[:3, 3]
    gap = np.maximum(np.maximum(mesh.bounds_min - eye_local, eye_local - mesh.bounds_max), 0.0)
    reach = _near_reach(scene, matrices.projection)
    # The Frobenius norm bounds how far eye-space lengths stretch in local space
    # (it is at least the spectral norm, and needs no SVD).
    if np.linalg.norm(gap) <= reach * np.linalg.norm(to_local[:3, :3]):
        return None
    return "front" if mirrors(matrices.model_view) else "back"


def _near_reach(scene: Scene, projection: np.ndarray) -> float:
    """Distance from the eye to the near plane's farthest corner (eye space)."""
    half_h = 1.0 / projection[1, 1]
    half_w = 1.0 / projection[0, 0]
    return scene.camera.near * np.sqrt(1.0 + half_h ** 2 + half_w ** 2)
