"""The curves the Plots panel draws, as numpy arrays: attenuation against
distance, the spot factor (its soft edge included) against the angle θ off
the spot's axis, and the specular lobe cos(φ)^α against the angle φ between
R and V ((R·V)^α), or between N and H under Blinn-Phong ((N·H)^α).

Each curve is evaluated by the model's own functions (app.model.lighting),
so a plot shows exactly what the renderer's reference computes; the marks
place the probed point on each curve."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from app.model.lighting import EyeLight, light_vector, pow0, spot_factor
from app.model.probe import Probe
from app.scene.model import NO_CONE_DEG, Light

SAMPLES = 241
AXIS = np.array([0.0, 0.0, -1.0])   # the test light's direction in its own frame
MIN_RANGE = 1.0                      # shortest distance axis of the attenuation plot
EDGE_STEP = 1e-6                     # × δ: the sample just outside the cone (its cosine is below cos δ)


@dataclass(frozen=True)
class Curve:
    """y against x (float64 arrays of equal length)."""
    x: np.ndarray
    y: np.ndarray


def attenuation_curve(attenuation, d_max: float, samples: int = SAMPLES) -> Curve:
    """1 / (a + b·d + c·d²) for d in [0, d_max]."""
    d = np.linspace(0.0, max(float(d_max), 1e-9), samples)
    light = EyeLight(Light(type="point", attenuation=tuple(attenuation)), np.zeros(3), AXIS)
    points = np.stack([np.zeros_like(d), np.zeros_like(d), -d], axis=1)
    _, att, _ = light_vector(light, points, np.tile(-AXIS, (samples, 1)))
    return Curve(d, att)


def spot_angles(cutoff_deg: float, samples: int = SAMPLES, edge_deg: float = 0.0) -> np.ndarray:
    """θ in degrees from 0 past δ (to 180 without a cone), with δ itself and
    a sample just outside it, so the plot drops straight down at the edge,
    and with a soft edge the angle δ - edge where it starts."""
    if cutoff_deg == NO_CONE_DEG:
        return np.linspace(0.0, 180.0, samples)
    end = min(180.0, max(1.25 * cutoff_deg, cutoff_deg + 5.0))
    edge = [cutoff_deg, cutoff_deg * (1.0 + EDGE_STEP)] + ([cutoff_deg - edge_deg] if edge_deg > 0.0 else [])
    return np.unique(np.concatenate([np.linspace(0.0, end, samples), edge]))


def spot_curve(cutoff_deg: float, exponent: float, samples: int = SAMPLES, edge_deg: float = 0.0) -> Curve:
    """edge · cos(θ)^e inside the cone (θ ≤ δ), 0 outside; 1 everywhere for
    δ = 180. The edge factor is 1 without a soft edge (edge_deg 0)."""
    theta = spot_angles(cutoff_deg, samples, edge_deg)
    light = EyeLight(Light(type="spot", cutoff_deg=cutoff_deg, exponent=exponent, edge_deg=edge_deg),
                     np.zeros(3), AXIS)
    radians = np.radians(theta)
    # L points from the lit point back to the light: θ off the axis -z.
    towards_light = np.stack([np.sin(radians), np.zeros_like(radians), np.cos(radians)], axis=1)
    return Curve(theta, spot_factor(light, towards_light))


def lobe_curve(shininess: float, samples: int = SAMPLES) -> Curve:
    """cos(φ)^α for φ in [-90°, 90°] (0 beyond: the cosine < 0): (R·V)^α, or
    (N·H)^α under Blinn-Phong with φ between N and H."""
    phi = np.linspace(-90.0, 90.0, samples)
    return Curve(phi, pow0(np.maximum(np.cos(np.radians(phi)), 0.0), shininess))


def attenuation_range(light_to_target: float, probe_distance: float | None) -> float:
    """The distance axis: twice the light's distance to the camera's target,
    and far enough to show the probed point."""
    reach = 2.0 * light_to_target
    if probe_distance is not None and math.isfinite(probe_distance):
        reach = max(reach, 1.25 * probe_distance)
    return max(reach, MIN_RANGE)


@dataclass(frozen=True)
class ProbeMarks:
    """Where the probed point sits on each curve of one light: (x, y) pairs,
    None where the curve does not apply (no distance for a directional light)."""
    attenuation: tuple[float, float] | None
    spot: tuple[float, float]
    lobe: tuple[float, float]


def angle_deg(cosine: float) -> float:
    return math.degrees(math.acos(max(-1.0, min(1.0, float(cosine)))))


def probe_marks(probe: Probe, light_index: int, spot_axis: np.ndarray, blinn: bool = False) -> ProbeMarks:
    """The probed point's distance/attenuation, θ/spot factor and φ/lobe for a
    light; `spot_axis` is the light's unit direction in eye space. `blinn`:
    φ is the angle of N·H, not of R·V. The lobe is the model's own at the
    point (app.model.lighting.surface_terms: cut where the point is unlit,
    as the scene's mistakes say), so the mark cannot drift from the picture."""
    light = probe.lights[light_index]
    terms = light.terms
    distance = light.distance
    attenuation = (distance, float(terms["attenuation"])) if math.isfinite(distance) else None
    theta = angle_deg(-np.dot(light.L, spot_axis))
    cosine = float(terms["n_dot_h" if blinn else "r_dot_v"])
    lobe = float(terms["lobe"])
    return ProbeMarks(attenuation, (theta, float(terms["spot"])), (angle_deg(cosine), lobe))
