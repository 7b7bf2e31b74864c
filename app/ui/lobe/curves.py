"""What the Lobe window plots, as plain arrays: each overlay's lobe in the
plane of incidence (app.model.lobe.lobe, the model's own float64 numbers) as
a polar curve x = I·sin φ, y = I·cos φ, and over the hemisphere as a 3D
surface; the light L and the mirror direction R. Kept apart from the window
so a test compares them with the model at the same angles."""
from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from app.model.lobe import hemisphere_lobe, lobe, luminance
from app.scene.materials import load_preset
from app.scene.model import Scene
from app.ui.lobe.state import CHANNELS, CURRENT, LobeState, Overlay

COLOURS = ((0.45, 0.75, 1.0), (1.0, 0.6, 0.2), (0.45, 0.9, 0.45), (0.95, 0.45, 0.75))   # overlay k's colour
SAMPLES = 181   # 1° steps
INCIDENCE_MAX = 90.0   # the plot's light stays above the surface


@dataclass(frozen=True)
class LobeCurve:
    label: str
    colour: tuple[float, float, float]
    angles_deg: np.ndarray   # φ, −90…90
    intensity: np.ndarray    # I(φ) in the chosen channel
    x: np.ndarray            # I·sin φ
    y: np.ndarray            # I·cos φ


def overlay_scene(scene: Scene, overlay: Overlay) -> Scene:
    """The scene with the overlay's material and specular model."""
    material = scene.material if overlay.material == CURRENT else _preset(overlay.material)
    return scene.with_(material=material, lighting=replace(scene.lighting, specular=overlay.specular))


@lru_cache(maxsize=64)
def _preset(name: str):
    return load_preset(name)


def overlay_label(scene: Scene, overlay: Overlay) -> str:
    name = (f"current ({scene.material.name})" if scene.material.name else "current") \
        if overlay.material == CURRENT else overlay.material.replace("_", " ")
    return f"{name}, {'Blinn' if overlay.specular == 'blinn' else 'Phong'}"


def channel_of(rgb: np.ndarray, channel: str) -> np.ndarray:
    """One channel of (…, 3) linear RGB, or its luminance."""
    if channel == "luminance":
        return luminance(rgb)
    return np.asarray(rgb)[..., CHANNELS.index(channel) - 1]


def usable_light(scene: Scene, index: int) -> int:
    return index if 0 <= index < len(scene.lights) else 0


def lobe_curves(scene: Scene, state: LobeState) -> list[LobeCurve]:
    """One polar curve per overlay, at SAMPLES outgoing angles."""
    if not scene.lights:
        return []
    light = usable_light(scene, state.light)
    curves = []
    for k, overlay in enumerate(state.overlays):
        result = lobe(overlay_scene(scene, overlay), state.incidence_deg, light, SAMPLES)
        value = channel_of(result.rgb, state.channel)
        phi = np.radians(result.angles_deg)
        curves.append(LobeCurve(overlay_label(scene, overlay), COLOURS[k % len(COLOURS)], result.angles_deg,
                                value, value * np.sin(phi), value * np.cos(phi)))
    return curves


def directions(incidence_deg: float, length: float) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The light L (on the negative side) and the mirror direction R as
    segments from the origin, `length` long: {name: (xs, ys)}."""
    theta = np.radians(incidence_deg)
    return {"L": (np.array([0.0, -np.sin(theta) * length]), np.array([0.0, np.cos(theta) * length])),
            "R": (np.array([0.0, np.sin(theta) * length]), np.array([0.0, np.cos(theta) * length]))}


def incidence_at(x: float, y: float) -> float:
    """θ for a point the user dragged L's tip to: the angle from the normal
    (the y axis) to the point, on the light's (negative) side, 0…90."""
    theta = np.degrees(np.arctan2(-x, max(y, 0.0)))
    return float(min(max(theta, 0.0), INCIDENCE_MAX))


@dataclass(frozen=True)
class LobeSurface:
    label: str
    x: np.ndarray   # (P, A) each
    y: np.ndarray
    z: np.ndarray


def lobe_surface(scene: Scene, state: LobeState, polar: int = 31, azimuth: int = 49) -> LobeSurface | None:
    """The first overlay's lobe over the hemisphere: each direction scaled by I."""
    if not scene.lights or not state.overlays:
        return None
    overlay = state.overlays[0]
    result = hemisphere_lobe(overlay_scene(scene, overlay), state.incidence_deg, usable_light(scene, state.light),
                             polar, azimuth)
    value = channel_of(result.rgb, state.channel)
    p, a = np.meshgrid(np.radians(result.polar_deg), np.radians(result.azimuth_deg), indexing="ij")
    return LobeSurface(overlay_label(scene, overlay), value * np.sin(p) * np.cos(a), value * np.sin(p) * np.sin(a),
                       value * np.cos(p))
