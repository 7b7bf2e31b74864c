"""The specular lobe of the scene's material: the reflected intensity against
the outgoing direction for a light at a given incidence, in float64, through
the lighting model's own surface_terms (app.model.lighting), so the plotted
numbers are the model's.

In the plane of incidence (spec: `lighting-explorer lobe`): N = (0, 0, 1),
L = (−sin θ, 0, cos θ) for the incidence θ, V = (sin φ, 0, cos φ) for the
outgoing angle φ in −90…90, so the mirror direction R is at φ = θ, and
  I = ka⊙La + kd⊙Ld·max(cos θ, 0) + ks⊙Ls·max(R·V, 0)^α   (N·H under Blinn),
with attenuation and spot factor 1, no emission and no global ambient. The
specular term is 0 where N·L ≤ 0 unless the scene has the specular_everywhere
mistake. The viewer option does not apply: V is the outgoing direction itself.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.model.lighting import surface_terms
from app.scene.lighting import active_mistakes
from app.scene.model import Scene

DEFAULT_SAMPLES = 181          # 1° steps over −90…90
MAX_SAMPLES = 100_001
INCIDENCE_RANGE = (0.0, 180.0)  # beyond 90° the light is below the surface


class LobeError(ValueError):
    """A lobe asked for with an argument out of range; the message names it."""


@dataclass(frozen=True)
class Lobe:
    """The lobe in the plane of incidence: outgoing angles and RGB intensity."""
    angles_deg: np.ndarray   # (K,) from −90 to 90
    rgb: np.ndarray          # (K, 3) float64, unclamped
    incidence_deg: float
    mirror_deg: float        # where R points: φ = θ


@dataclass(frozen=True)
class HemisphereLobe:
    """The lobe over the whole hemisphere of outgoing directions, for a 3D plot:
    V = (sin φ cos ψ, sin φ sin ψ, cos φ), φ the polar angle from N, ψ the
    azimuth from the plane of incidence (ψ = 0 is the side R is on)."""
    polar_deg: np.ndarray    # (P,) from 0 to 90
    azimuth_deg: np.ndarray  # (A,) from 0 to 360, both ends included (a closed surface)
    rgb: np.ndarray          # (P, A, 3) float64, unclamped
    incidence_deg: float

    def surface(self, channel: int | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(X, Y, Z), each (P, A): each direction scaled by the intensity (one
        channel, or the mean of the three), the lobe as a polar surface."""
        value = self.rgb.mean(axis=-1) if channel is None else self.rgb[..., channel]
        polar, azimuth = np.meshgrid(np.radians(self.polar_deg), np.radians(self.azimuth_deg), indexing="ij")
        return (value * np.sin(polar) * np.cos(azimuth), value * np.sin(polar) * np.sin(azimuth),
                value * np.cos(polar))


def check_arguments(scene: Scene, incidence_deg: float, light: int, samples: int | None = None) -> None:
    """Refuse an incidence, light index or sample count out of range (LobeError)."""
    low, high = INCIDENCE_RANGE
    if not (isinstance(incidence_deg, (int, float)) and np.isfinite(incidence_deg) and low <= incidence_deg <= high):
        raise LobeError(f"incidence: expected degrees from {low:g} to {high:g}, got {incidence_deg!r}")
    if isinstance(light, bool) or not isinstance(light, int) or not 0 <= light < len(scene.lights):
        raise LobeError(f"light: expected a light index from 0 to {len(scene.lights) - 1} "
                        f"(the scene has {len(scene.lights)}), got {light!r}")
    if samples is not None and (isinstance(samples, bool) or not isinstance(samples, int)
                                or not 2 <= samples <= MAX_SAMPLES):
        raise LobeError(f"samples: expected a whole number from 2 to {MAX_SAMPLES}, got {samples!r}")


def incident_direction(incidence_deg: float) -> np.ndarray:
    """L = (−sin θ, 0, cos θ): the light on the negative side of the plane."""
    theta = np.radians(incidence_deg)
    return np.array([-np.sin(theta), 0.0, np.cos(theta)])


def intensity(scene: Scene, light: int, L: np.ndarray, V: np.ndarray) -> np.ndarray:
    """I at N = (0, 0, 1) for unit L (3,) and outgoing directions V (n, 3),
    attenuation and spot 1: ka⊙La + kd⊙Ld·max(N·L, 0) + ks⊙Ls·lobe."""
    mistakes = active_mistakes(scene.lighting, scene.shading)
    n = V.shape[0]
    N = np.broadcast_to(np.array([0.0, 0.0, 1.0]), (n, 3))
    terms = surface_terms(scene.lights[light], scene.material, N, np.broadcast_to(L, (n, 3)), V,
                          np.ones(n), scene.lighting, mistakes,
                          normalize_r="lecture_interpolation" in mistakes)
    return terms["total"]


def lobe(scene: Scene, incidence_deg: float, light: int = 0, samples: int = DEFAULT_SAMPLES) -> Lobe:
    """The lobe in the plane of incidence at `samples` outgoing angles from −90 to 90."""
    check_arguments(scene, incidence_deg, light, samples)
    angles = np.linspace(-90.0, 90.0, samples)
    phi = np.radians(angles)
    V = np.stack([np.sin(phi), np.zeros_like(phi), np.cos(phi)], axis=1)
    rgb = intensity(scene, light, incident_direction(incidence_deg), V)
    return Lobe(angles, rgb, float(incidence_deg), float(incidence_deg))


def hemisphere_lobe(scene: Scene, incidence_deg: float, light: int = 0, polar_samples: int = 46,
                    azimuth_samples: int = 73) -> HemisphereLobe:
    """The lobe over the hemisphere: a (polar, azimuth) grid of intensities."""
    check_arguments(scene, incidence_deg, light)
    for name, count in (("polar_samples", polar_samples), ("azimuth_samples", azimuth_samples)):
        if isinstance(count, bool) or not isinstance(count, int) or not 2 <= count <= 10_001:
            raise LobeError(f"{name}: expected a whole number from 2 to 10001, got {count!r}")
    polar = np.linspace(0.0, 90.0, polar_samples)
    azimuth = np.linspace(0.0, 360.0, azimuth_samples)
    p, a = np.meshgrid(np.radians(polar), np.radians(azimuth), indexing="ij")
    V = np.stack([np.sin(p) * np.cos(a), np.sin(p) * np.sin(a), np.cos(p)], axis=-1).reshape(-1, 3)
    rgb = intensity(scene, light, incident_direction(incidence_deg), V)
    return HemisphereLobe(polar, azimuth, rgb.reshape(polar_samples, azimuth_samples, 3), float(incidence_deg))


# Relative luminance of linear RGB (ITU-R BT.709 primaries, as sRGB's): the
# lobe plotted as one curve instead of three.
LUMINANCE_WEIGHTS = (0.2126, 0.7152, 0.0722)


def luminance(rgb: np.ndarray) -> np.ndarray:
    """Y = 0.2126 R + 0.7152 G + 0.0722 B of each row of linear RGB (…, 3)."""
    return np.asarray(rgb, dtype=np.float64) @ np.array(LUMINANCE_WEIGHTS)


def lobe_csv(result: Lobe) -> str:
    """`angle_deg,r,g,b`, one row an angle, every number exact (repr of the float64)."""
    rows = ["angle_deg,r,g,b"]
    rows += [",".join(repr(float(x)) for x in (angle, *rgb)) for angle, rgb in zip(result.angles_deg, result.rgb)]
    return "\n".join(rows) + "\n"
