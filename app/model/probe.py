"""The pixel probe: every term of the lighting equation at the surface point
under one pixel, in float64, exactly as the spec defines it. The numbers the
window shows when the user clicks the mesh."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.mesh.model import PreparedMesh
from app.model.lighting import (constant_terms, light_terms, lights_in_eye_space, valid_normals,
                                view_vectors)
from app.model.output import encode_output
from app.model.raycast import interpolated_normals, pixel_rays, surface_hits
from app.scene.lighting import active_mistakes
from app.scene.model import Scene

TERM_NAMES = ("ambient", "diffuse", "specular", "attenuation", "spot", "edge", "n_dot_l", "r_dot_v",
              "n_dot_h", "lobe", "total")


@dataclass(frozen=True)
class LightProbe:
    """One light's terms at the probed point (colours are RGB arrays)."""
    L: np.ndarray             # towards the light, eye space, unit
    R: np.ndarray             # mirror reflection of L about N
    H: np.ndarray             # halfway vector normalize(L + V) (Blinn's), N where L + V has none
    distance: float           # inf for a directional light
    terms: dict               # TERM_NAMES -> float or RGB array


@dataclass(frozen=True)
class Probe:
    """The model evaluated per fragment at the surface point under a pixel.

    position, normal, view are eye space (normal already flipped for a back
    face when the scene is two-sided); `world_*` are the same in world space,
    for drawing N, L, V, R in the view. `unclamped` is Σ I_light, `colour`
    the final clamp(…, 0, 1), `written` that value as written to the picture
    (sRGB-encoded for `output: "srgb"`, else equal to `colour`). `emission`
    and `global_ambient` (ka⊙global ambient) are the terms added once to the
    sum. `has_normal` is False where the normal has no direction (then the
    point gets the ambient terms only). The lighting options and the per-
    fragment mistakes of the scene's mode (specular_everywhere,
    no_renormalize, model_view_normals) apply; the probe evaluates the model
    per fragment, as Phong shading does."""
    pixel: tuple[int, int]
    triangle: int
    front: bool
    position: np.ndarray
    normal: np.ndarray
    view: np.ndarray
    has_normal: bool
    lights: tuple[LightProbe, ...]
    unclamped: np.ndarray
    colour: np.ndarray
    world_position: np.ndarray
    world_normal: np.ndarray
    emission: np.ndarray
    global_ambient: np.ndarray
    written: np.ndarray


def probe_pixel(scene: Scene, mesh: PreparedMesh, width: int, height: int, x: int, y: int) -> Probe | None:
    """Probe pixel column x, row y (row 0 at the top); None if it shows background."""
    ray = pixel_rays(width, height, scene.camera.fov_y_deg)[y, x][None]
    hits = surface_hits(scene, mesh, ray)
    if not hits.hit[0]:
        return None
    return _evaluate(scene, hits.view, (x, y), int(hits.triangle[0]), bool(hits.front[0]),
                     hits.points[0], interpolated_normals(hits)[0])


def _evaluate(scene, view, pixel, triangle, front, point, normal) -> Probe:
    m, lighting = scene.material, scene.lighting
    # Per fragment: the lecture's per-vertex interpolation has no meaning at one point.
    mistakes = tuple(x for x in active_mistakes(lighting, scene.shading) if x != "lecture_interpolation")
    P = point[None]
    N, has = valid_normals(normal[None], renormalize="no_renormalize" not in mistakes)
    V = view_vectors(P, N, lighting)
    eye_lights = lights_in_eye_space(scene.lights, view)
    probes = []
    total = constant_terms(m, lighting).copy()
    for el in eye_lights:
        t = light_terms(el, m, P, N, V, lighting, mistakes)
        terms = {name: (t[name][0] if np.ndim(t[name]) else t[name]) for name in TERM_NAMES}
        probes.append(LightProbe(t["L"][0].copy(), t["R"][0], t["H"][0], float(t["d"][0]), terms))
        total += t["total"][0]
    to_world = np.linalg.inv(view)
    colour = np.clip(total, 0.0, 1.0)
    return Probe(pixel, triangle, front, point, N[0], V[0], bool(has[0]), tuple(probes), total, colour,
                 to_world[:3, :3] @ point + to_world[:3, 3], to_world[:3, :3] @ N[0],
                 np.asarray(m.emission, dtype=np.float64), np.multiply(m.ambient, lighting.global_ambient),
                 encode_output(colour, lighting.output))
