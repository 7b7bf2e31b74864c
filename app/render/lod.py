"""Which level of detail a frame may draw: an error model, not a second render.

A level's picture differs from the full mesh's in two ways, each bounded
here from the level's measured deviation (app.mesh.levels: `distance`, the
largest distance of a full vertex from the level's surface, `mean_distance`,
its mean, and `normal_angle`, the largest angle between a full vertex's
normal and the level's interpolated normal there):

1. Shading, at every pixel of the mesh. In 8-bit levels, at most
   255 · s · Σ_lights att · [kd⊙Ld (θ + φL) + ks⊙Ls g(α) (2θ + φL + φV)
   + (kd⊙Ld + ks⊙Ls) g(e) φL] + 255 · s · (kd⊙Ld + ks⊙Ls) att' d,
   the largest channel, where θ is the normal angle (times the model
   matrix's condition number: a non-uniform scale bends normals), d the
   distance in eye space, φL = d / (distance to the light) and φV =
   d / (distance to the eye) the turns of the light and view directions when
   the point moves by d, att the largest attenuation over the mesh's
   bounding sphere and att' its largest slope, g(x) = max over angles of the
   slope of cos^x (√x (1-1/x)^((x-1)/2) for x ≥ 1, 0 for x = 0,
   unbounded between); the specular's
   reflected ray turns by 2θ), and s the output's largest slope (1 for
   linear, 12.92 for sRGB). The slope of max(0, cos) is at most 1.
   Two pictures whose unrounded values differ by less than LEVELS differ by
   at most LEVELS once rounded, so a level qualifies when this is < LEVELS.
2. Pixels that change hands: the silhouette (and a spot's hard cone edge)
   moves by about the mean distance on screen, flipping about
   perimeter × that many pixels. Against the budget of 0.1 % of the mesh's
   pixels, with the mesh's projected bounding circle of radius R (area over
   perimeter R / 2 for a disc) and half the budget kept for what the model
   does not see (occlusion inside the mesh, the rounding of ties), a level
   qualifies when its mean distance on screen is ≤ 0.001 · R / 4 pixels.

Only Phong shading (the normal interpolated per pixel) uses levels: flat
shading's face normals and Gouraud's per-vertex lighting change with every
triangle, which this model does not bound; those modes draw the full mesh.
tests/test_lod.py renders levels against the full mesh and checks the bound.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from app.mesh.levels import Level
from app.model.lighting import lights_in_eye_space
from app.render.frame import FrameMatrices
from app.scene.model import Scene

PIXEL_SHARE = 0.001     # the share of the mesh's pixels allowed past the bound
MODEL_SHARE = 0.5       # of that, what the silhouette term may use
SRGB_SLOPE = 12.92      # the sRGB encoding's steepest slope (at 0)


@dataclass(frozen=True)
class Choice:
    """What a frame drew: `level` None for the full mesh; `triangles`; the
    predicted bound in 8-bit levels (0 for the full mesh)."""
    level: Level | None
    triangles: int
    bound: float


def choose(scene: Scene, levels: tuple[Level, ...], full_triangles: int, matrices: FrameMatrices,
           viewport_height: int, max_error: float) -> Choice:
    """The coarsest level whose predicted error is within `max_error`, else the full mesh."""
    if max_error > 0 and levels and scene.shading == "phong":
        view = ViewGeometry.of(scene, levels[0], matrices, viewport_height)
        for level in levels:  # coarsest first
            bound = shading_bound(scene, level, view)
            if bound < max_error and silhouette_shift_px(level, view) <= silhouette_budget_px(view):
                return Choice(level, level.triangles, bound)
    return Choice(None, full_triangles, 0.0)


@dataclass(frozen=True)
class ViewGeometry:
    """The frame's geometry that the bound needs, in eye space."""
    scene: Scene
    centre: np.ndarray     # of the mesh's bounding sphere
    radius: float
    stretch: float         # largest singular value of the model-view's linear part
    condition: float       # largest over smallest
    nearest: float         # depth of the mesh's nearest point (at least the near plane)
    focal_px: float        # pixels per unit at depth 1
    view_matrix: np.ndarray

    @classmethod
    def of(cls, scene: Scene, level: Level, matrices: FrameMatrices, viewport_height: int) -> "ViewGeometry":
        mesh = level.mesh
        linear = matrices.model_view[:3, :3]
        singular = np.linalg.svd(linear, compute_uv=False)
        local_centre = (mesh.bounds_min + mesh.bounds_max) / 2
        centre = linear @ local_centre + matrices.model_view[:3, 3]
        radius = float(np.linalg.norm(mesh.bounds_max - mesh.bounds_min) / 2 * singular[0])
        nearest = max(scene.camera.near, float(-centre[2]) - radius)
        focal = float(matrices.projection[1, 1]) * viewport_height / 2
        condition = float(singular[0] / singular[-1]) if singular[-1] > 0 else math.inf
        return cls(scene, centre, radius, float(singular[0]), condition, nearest, focal, matrices.view)


def slope_of_power(exponent: float) -> float:
    """The largest slope of cos^x over angles in [0, π/2]: none for x = 0 (a
    constant), unbounded for 0 < x < 1 (steep at π/2: no level qualifies)."""
    if exponent == 0.0:
        return 0.0
    if exponent < 1.0:
        return math.inf
    return math.sqrt(exponent) * (1.0 - 1.0 / exponent) ** ((exponent - 1.0) / 2.0)


def shading_bound(scene: Scene, level: Level, view: ViewGeometry) -> float:
    """Item 1 of the module docstring: the largest change of a pixel's colour, 8-bit levels."""
    m = scene.material
    d = level.distance * view.stretch
    theta = level.normal_angle * view.condition
    phi_v = 0.0 if scene.lighting.viewer == "infinite" else d / view.nearest
    total = np.zeros(3)
    for eye_light in lights_in_eye_space(scene.lights, view.view_matrix):
        light = eye_light.light
        diffuse = np.multiply(m.diffuse, light.diffuse)
        specular = np.multiply(m.specular, light.specular)
        lit = diffuse + specular + (np.multiply(m.ambient, light.ambient) if scene.lighting.ambient_attenuated else 0)
        if light.type == "directional":
            att, att_slope, phi_l = 1.0, 0.0, 0.0
        else:
            att, att_slope, gap = _attenuation(light.attenuation, eye_light.position, view)
            phi_l = d / gap if gap > 0 else math.inf
        spot = slope_of_power(light.exponent) + _soft_edge_slope(light) if light.type == "spot" else 0.0
        total = total + att * (diffuse * (theta + phi_l)
                               + specular * slope_of_power(m.shininess) * (2 * theta + phi_l + phi_v)
                               + lit * spot * phi_l) + lit * att_slope * d
    slope = SRGB_SLOPE if scene.lighting.output == "srgb" else 1.0
    return float(255.0 * slope * total.max())


def _attenuation(coefficients, position: np.ndarray, view: ViewGeometry) -> tuple[float, float, float]:
    """(largest attenuation, its largest slope per unit distance, the
    light's least distance to the mesh's bounding sphere)."""
    c, lin, quad = coefficients
    centre_gap = float(np.linalg.norm(position - view.centre))
    gap = max(0.0, centre_gap - view.radius)
    farthest = centre_gap + view.radius
    denom = c + lin * gap + quad * gap * gap
    if denom <= 0:
        return math.inf, math.inf, gap
    att = 1.0 / denom
    return att, (lin + 2 * quad * farthest) * att * att, gap


def _soft_edge_slope(light) -> float:
    """A soft cone edge's smoothstep rises by 1 over edge_deg: slope 1.5 / edge (radians)."""
    return 1.5 / math.radians(light.edge_deg) if light.edge_deg > 0 else 0.0


def silhouette_shift_px(level: Level, view: ViewGeometry) -> float:
    """The level's mean deviation on screen, pixels (at the mesh's nearest depth)."""
    return level.mean_distance * view.stretch * view.focal_px / view.nearest


def silhouette_budget_px(view: ViewGeometry) -> float:
    """Item 2 of the module docstring: the mean shift the pixel budget allows."""
    centre_depth = max(float(-view.centre[2]), view.nearest)
    radius_px = view.focal_px * view.radius / centre_depth
    return PIXEL_SHARE * MODEL_SHARE * radius_px / 2
