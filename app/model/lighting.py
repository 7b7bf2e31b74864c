"""The lighting model of docs/lighting-model.md, evaluated in float64 numpy.

This is the independent reference the GPU is checked against, and what the
pixel probe reports. Every function works on arrays of points: P (n, 3) and
N (n, 3), eye space. Degenerate inputs follow the spec's rules, so nothing
here ever returns NaN or Inf.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.scene.model import NO_CONE_DEG, Light, Material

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


def valid_normals(N: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(unit normals, mask of points that have one); others get ambient only."""
    N = np.asarray(N, dtype=np.float64)
    finite = np.all(np.isfinite(N), axis=-1)
    N = np.where(finite[:, None], N, 0.0)
    length = np.linalg.norm(N, axis=-1)
    ok = finite & (length > DEGENERATE_LENGTH)
    return np.where(ok[:, None], N / np.where(ok, length, 1.0)[:, None], 0.0), ok


def spot_factor(eye_light: EyeLight, L: np.ndarray) -> np.ndarray:
    """cosθ^e inside the cone, 0 outside; 1 everywhere for no cone (δ = 180)."""
    light = eye_light.light
    if light.type != "spot" or light.cutoff_deg == NO_CONE_DEG:
        return np.ones(L.shape[0])
    cos_theta = -L @ eye_light.direction
    inside = cos_theta >= cos_cutoff(light.cutoff_deg)
    return np.where(inside, pow0(np.maximum(cos_theta, 0.0), light.exponent), 0.0)


def light_vector(eye_light: EyeLight, P: np.ndarray, N: np.ndarray):
    """(L, attenuation, d) at each point; L is N where the light sits on the point."""
    light = eye_light.light
    if light.type == "directional":
        L = np.broadcast_to(-eye_light.direction, P.shape)
        return L, np.ones(P.shape[0]), np.full(P.shape[0], np.inf)
    to_light = eye_light.position - P
    d = np.linalg.norm(to_light, axis=-1)
    L = unit_or(to_light, N)
    a, b, c = light.attenuation
    denominator = np.maximum(a + b * d + c * d * d, MIN_ATTENUATION_DENOMINATOR)
    return L, 1.0 / denominator, d


def light_terms(eye_light: EyeLight, material: Material, P, N, V) -> dict:
    """Every term of one light's equation at unit normals N (rows of zeros are
    not allowed here: callers mask them). Returned arrays are per point."""
    light = eye_light.light
    L, att, d = light_vector(eye_light, P, N)
    n_dot_l = np.einsum("ij,ij->i", N, L)
    R = 2.0 * N * n_dot_l[:, None] - L
    r_dot_v = np.einsum("ij,ij->i", R, V)
    lobe = np.where(n_dot_l > 0.0, pow0(np.maximum(r_dot_v, 0.0), material.shininess), 0.0)
    spot = spot_factor(eye_light, L)
    ambient = np.multiply(material.ambient, light.ambient)
    diffuse = np.multiply(material.diffuse, light.diffuse) * np.maximum(n_dot_l, 0.0)[:, None]
    specular = np.multiply(material.specular, light.specular) * lobe[:, None]
    total = ambient + (att * spot)[:, None] * (diffuse + specular)
    return {"L": L, "R": R, "d": d, "n_dot_l": n_dot_l, "r_dot_v": r_dot_v,
            "attenuation": att, "spot": spot, "ambient": np.broadcast_to(ambient, P.shape),
            "diffuse": diffuse, "specular": specular, "total": total}


def ambient_only(material: Material, eye_lights, count: int) -> np.ndarray:
    amb = sum(np.multiply(material.ambient, el.light.ambient) for el in eye_lights)
    return np.broadcast_to(np.asarray(amb, dtype=np.float64), (count, 3)).copy()


def shade(P, N, material: Material, eye_lights) -> np.ndarray:
    """Unclamped intensity I = Σ I_light at eye-space points P with normals N."""
    P = np.asarray(P, dtype=np.float64).reshape(-1, 3)
    N, has_normal = valid_normals(np.asarray(N).reshape(-1, 3))
    V = unit_or(-P, N)
    total = np.zeros_like(P)
    for el in eye_lights:
        total += light_terms(el, material, P, N, V)["total"]
    return np.where(has_normal[:, None], total, ambient_only(material, eye_lights, len(P)))


def final_colour(intensity: np.ndarray) -> np.ndarray:
    """clamp(I, 0, 1), no gamma."""
    return np.clip(intensity, 0.0, 1.0)


def to_8bit(colour: np.ndarray) -> np.ndarray:
    return np.round(255.0 * final_colour(colour)).astype(np.uint8)
