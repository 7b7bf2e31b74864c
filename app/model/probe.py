"""The pixel probe: every term of the lighting equation at the surface point
under one pixel, in float64, exactly as the spec defines it. The numbers the
window shows when the user clicks the mesh."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.mesh.model import PreparedMesh
from app.model.lighting import ambient_only, light_terms, lights_in_eye_space, unit_or, valid_normals
from app.model.raycast import interpolated_normals, pixel_rays, surface_hits
from app.scene.model import Scene

TERM_NAMES = ("ambient", "diffuse", "specular", "attenuation", "spot", "n_dot_l", "r_dot_v", "total")


@dataclass(frozen=True)
class LightProbe:
    """One light's terms at the probed point (colours are RGB arrays)."""
    L: np.ndarray             # towards the light, eye space, unit
    R: np.ndarray             # mirror reflection of L about N
    distance: float           # inf for a directional light
    terms: dict               # TERM_NAMES -> float or RGB array


@dataclass(frozen=True)
class Probe:
    """The model evaluated per fragment at the surface point under a pixel.

    position, normal, view are eye space (normal already flipped for a back
    face when the scene is two-sided); `world_*` are the same in world space,
    for drawing N, L, V, R in the view. `unclamped` is Σ I_light, `colour`
    the final clamp(…, 0, 1). `has_normal` is False where the normal has no
    direction (then the point gets ambient only)."""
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


def probe_pixel(scene: Scene, mesh: PreparedMesh, width: int, height: int, x: int, y: int) -> Probe | None:
    """Probe pixel column x, row y (row 0 at the top); None if it shows background."""
    ray = pixel_rays(width, height, scene.camera.fov_y_deg)[y, x][None]
    hits = surface_hits(scene, mesh, ray)
    if not hits.hit[0]:
        return None
    return _evaluate(scene, hits.view, (x, y), int(hits.triangle[0]), bool(hits.front[0]),
                     hits.points[0], interpolated_normals(hits)[0])


def _evaluate(scene, view, pixel, triangle, front, point, normal) -> Probe:
    P = point[None]
    N, has = valid_normals(normal[None])
    V = unit_or(-P, N)
    eye_lights = lights_in_eye_space(scene.lights, view)
    probes = []
    total = np.zeros(3)
    for el in eye_lights:
        t = light_terms(el, scene.material, P, N, V)
        terms = {name: (t[name][0] if np.ndim(t[name]) else t[name]) for name in TERM_NAMES}
        probes.append(LightProbe(t["L"][0].copy(), t["R"][0], float(t["d"][0]), terms))
        total += t["total"][0]
    if not has[0]:
        total = ambient_only(scene.material, eye_lights, 1)[0]
    to_world = np.linalg.inv(view)
    return Probe(pixel, triangle, front, point, N[0], V[0], bool(has[0]), tuple(probes), total,
                 np.clip(total, 0.0, 1.0), to_world[:3, :3] @ point + to_world[:3, 3], to_world[:3, :3] @ N[0])
