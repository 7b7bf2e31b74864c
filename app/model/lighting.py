"""The lighting model of docs/lighting-model.md, evaluated in float64 numpy.

This is the independent reference the GPU is checked against, and what the
pixel probe reports. Every function works on arrays of points: P (n, 3) and
N (n, 3), eye space. Degenerate inputs follow the spec's rules, so nothing
here ever returns NaN or Inf.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.scene.light_types import has_active_cone, has_soft_edge, kind_of
from app.scene.model import LECTURE, Light, Lighting, Material

# Below this length a vector has no direction (a normal through zero, a light
# or eye at the point itself). The GPU uses the same threshold.
DEGENERATE_LENGTH = 1e-12
# Floor of the attenuation denominator: with a = 0 at d = 0 the light saturates
# (the final clamp) instead of dividing by zero.
MIN_ATTENUATION_DENOMINATOR = 1e-30


@dataclass(frozen=True)
class EyeLight:
    """A light with its position and unit direction moved to eye space."""
    light: Light
    position: np.ndarray
    direction: np.ndarray


def cos_cutoff(cutoff_deg: float) -> float:
    """cos δ, exact at 90° (where cos would leave 6e-17 and let the back half leak)."""
    return 0.0 if cutoff_deg == 90.0 else float(np.cos(np.radians(cutoff_deg)))


def cos_inner(light: Light) -> float:
    """cos γ, γ = cutoff_deg − edge_deg: where a soft edge reaches full
    strength (cos δ itself for a hard edge)."""
    if not has_soft_edge(light):
        return cos_cutoff(light.cutoff_deg)
    return float(np.cos(np.radians(light.cutoff_deg - light.edge_deg)))


def lights_in_eye_space(lights, view: np.ndarray) -> list[EyeLight]:
    """World-space lights through the view matrix; `camera` lights as they are."""
    out = []
    for light in lights:
        pos = np.asarray(light.position, dtype=np.float64)
        d = np.asarray(light.direction, dtype=np.float64)
        if light.space == "world":
            pos = view[:3, :3] @ pos + view[:3, 3]
            d = view[:3, :3] @ d
        norm = np.linalg.norm(d)
        out.append(EyeLight(light, pos, d / norm if norm > 0 else d))
    return out


def pow0(x: np.ndarray, alpha: float) -> np.ndarray:
    """x**alpha for x >= 0 with 0**alpha = 0 for alpha > 0 and anything**0 = 1."""
    x = np.asarray(x, dtype=np.float64)
    if alpha == 0.0:
        return np.ones_like(x)
    with np.errstate(divide="ignore", under="ignore"):
        return np.where(x > 0.0, np.power(np.maximum(x, 0.0), alpha), 0.0)


def unit_or(v: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """v normalised per row; rows shorter than DEGENERATE_LENGTH become fallback."""
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    ok = length > DEGENERATE_LENGTH
    return np.where(ok, v / np.where(ok, length, 1.0), fallback)


def valid_normals(N: np.ndarray, renormalize: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """(unit normals, mask of points that have one); others get ambient only
    (zero rows). `renormalize=False` (the no_renormalize mistake) keeps the
    length of the normals that have a direction."""
    N = np.asarray(N, dtype=np.float64)
    finite = np.all(np.isfinite(N), axis=-1)
    N = np.where(finite[:, None], N, 0.0)
    length = np.linalg.norm(N, axis=-1)
    ok = finite & (length > DEGENERATE_LENGTH)
    scale = np.where(ok, length, 1.0)[:, None] if renormalize else 1.0
    return np.where(ok[:, None], N / scale, 0.0), ok


def edge_factor(light: Light, cos_theta: np.ndarray) -> np.ndarray:
    """1 inside the cone and 0 outside (hard edge, edge_deg = 0), or the
    smoothstep t²(3 − 2t) of t = clamp((cosθ − cos δ)/(cos γ − cos δ), 0, 1)."""
    cos_delta, cos_gamma = cos_cutoff(light.cutoff_deg), cos_inner(light)
    if not cos_gamma > cos_delta:
        return np.where(cos_theta >= cos_delta, 1.0, 0.0)
    t = np.clip((cos_theta - cos_delta) / (cos_gamma - cos_delta), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def spot_terms(eye_light: EyeLight, L: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(spot factor, edge factor): edge · cosθ^e; both 1 everywhere without a cone."""
    light = eye_light.light
    if not has_active_cone(light):
        return np.ones(L.shape[0]), np.ones(L.shape[0])
    cos_theta = -L @ eye_light.direction
    edge = edge_factor(light, cos_theta)
    return edge * pow0(np.maximum(cos_theta, 0.0), light.exponent), edge


def spot_factor(eye_light: EyeLight, L: np.ndarray) -> np.ndarray:
    """edge · cosθ^e inside the cone, 0 outside; 1 everywhere for no cone (δ = 180)."""
    return spot_terms(eye_light, L)[0]


def light_vector(eye_light: EyeLight, P: np.ndarray, N: np.ndarray):
    """(L, attenuation, d) at each point; L is N where the light sits on the point."""
    light = eye_light.light
    if not kind_of(light).has_position:
        L = np.broadcast_to(-eye_light.direction, P.shape)
        return L, np.ones(P.shape[0]), np.full(P.shape[0], np.inf)
    to_light = eye_light.position - P
    d = np.linalg.norm(to_light, axis=-1)
    L = unit_or(to_light, N)
    a, b, c = light.attenuation
    denominator = np.maximum(a + b * d + c * d * d, MIN_ATTENUATION_DENOMINATOR)
    return L, 1.0 / denominator, d


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("ij,ij->i", a, b)


def surface_terms(light: Light, material: Material, N, L, V, att_spot, lighting: Lighting = LECTURE,
                  mistakes=(), normalize_r: bool = False) -> dict:
    """One light's diffuse, specular and total given N, L, V and att·spot per
    point. Zero rows of N light nothing but the ambient. `mistakes` are the
    ones active in the shading mode; `normalize_r` is the lecture's listing 1."""
    n_dot_l = _dot(N, L)
    R = 2.0 * N * n_dot_l[:, None] - L
    if normalize_r:
        R = unit_or(R, np.zeros_like(R))
    H = unit_or(L + V, N)
    r_dot_v, n_dot_h = _dot(R, V), _dot(N, H)
    lobe = pow0(np.maximum(n_dot_h if lighting.specular == "blinn" else r_dot_v, 0.0), material.shininess)
    has_normal = np.any(N != 0.0, axis=-1)
    lit_side = has_normal if "specular_everywhere" in mistakes else n_dot_l > 0.0
    lobe = np.where(lit_side, lobe, 0.0)
    ambient = np.broadcast_to(np.multiply(material.ambient, light.ambient), N.shape)
    diffuse = np.multiply(material.diffuse, light.diffuse) * np.maximum(n_dot_l, 0.0)[:, None]
    specular = np.multiply(material.specular, light.specular) * lobe[:, None]
    # This light's share of each pane of the terms view (TERMS); they add up to its total.
    panes = {"ambient": att_spot[:, None] * ambient if lighting.ambient_attenuated else ambient,
             "diffuse": att_spot[:, None] * diffuse, "specular": att_spot[:, None] * specular}
    total = panes["ambient"] + panes["diffuse"] + panes["specular"]
    return {"R": R, "H": H, "n_dot_l": n_dot_l, "r_dot_v": r_dot_v, "n_dot_h": n_dot_h, "lobe": lobe,
            "ambient": ambient, "diffuse": diffuse, "specular": specular, "total": total,
            "panes": panes}


def light_terms(eye_light: EyeLight, material: Material, P, N, V, lighting: Lighting = LECTURE,
                mistakes=()) -> dict:
    """Every term of one light's equation at normals N (unit, or zero rows for
    points without one, which get the ambient only). Arrays are per point."""
    L, att, d = light_vector(eye_light, P, N)
    spot, edge = spot_terms(eye_light, L)
    terms = surface_terms(eye_light.light, material, N, L, V, att * spot, lighting, mistakes)
    return {"L": L, "d": d, "attenuation": att, "spot": spot, "edge": edge, **terms}


def constant_terms(material: Material, lighting: Lighting) -> np.ndarray:
    """emission + ka⊙global_ambient: added once to the sum."""
    return np.add(material.emission, np.multiply(material.ambient, lighting.global_ambient))


def view_vectors(P: np.ndarray, N: np.ndarray, lighting: Lighting) -> np.ndarray:
    """V = normalize(−P) (N where the eye is at the point), or (0, 0, 1) for the infinite viewer."""
    if lighting.viewer == "infinite":
        return np.broadcast_to(np.array([0.0, 0.0, 1.0]), P.shape)
    return unit_or(-P, N)


# The panes of the terms view, in order: each is one term of the sum; "sum" is all of them.
TERMS = ("ambient", "diffuse", "specular", "sum")


def light_term(terms: dict, term: str) -> np.ndarray:
    """One light's part of the pane `term` from its light_terms/surface_terms:
    ka⊙La (times att·spot when the ambient is attenuated), att·spot·kd⊙Ld·(N·L),
    att·spot·ks⊙Ls·lobe, or their total."""
    return terms["total"] if term == "sum" else terms["panes"][term]


def pane_constant(material: Material, lighting: Lighting, term: str) -> np.ndarray:
    """The constant terms (emission + ka⊙global_ambient) in the panes that hold them."""
    return constant_terms(material, lighting) if term in ("ambient", "sum") else np.zeros(3)


def shade(P, N, material: Material, eye_lights, lighting: Lighting = LECTURE, mistakes=(),
          term: str = "sum") -> np.ndarray:
    """Unclamped intensity I = emission + ka⊙global_ambient + Σ I_light at
    eye-space points P with normals N; `mistakes` are those active in the mode.
    A point without a normal gets the ambient terms only. `term` (TERMS): one
    pane of the terms view alone; the four add up: ambient + diffuse + specular = sum."""
    P = np.asarray(P, dtype=np.float64).reshape(-1, 3)
    N, _ = valid_normals(np.asarray(N).reshape(-1, 3), renormalize="no_renormalize" not in mistakes)
    V = view_vectors(P, N, lighting)
    total = np.broadcast_to(pane_constant(material, lighting, term), P.shape).copy()
    for el in eye_lights:
        total += light_term(light_terms(el, material, P, N, V, lighting, mistakes), term)
    return total


def ambient_only(material: Material, eye_lights, count: int, lighting: Lighting = LECTURE,
                 P: np.ndarray | None = None) -> np.ndarray:
    """What a point without a normal gets: the constant terms and each light's
    ambient (attenuated and cut by the cone when the ambient is attenuated)."""
    P = np.zeros((count, 3)) if P is None else np.asarray(P, dtype=np.float64).reshape(-1, 3)
    return shade(P, np.zeros_like(P), material, eye_lights, lighting)


def final_colour(intensity: np.ndarray) -> np.ndarray:
    """clamp(I, 0, 1), no gamma."""
    return np.clip(intensity, 0.0, 1.0)


def to_8bit(colour: np.ndarray) -> np.ndarray:
    return np.round(255.0 * final_colour(colour)).astype(np.uint8)
