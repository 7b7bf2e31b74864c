"""The Lobe window's state (state.feature("lobe")): open or not, the
incidence θ and the light, the channel plotted, the overlays (material and
specular model each), and where in the sphere's picture plane the light lies."""
from __future__ import annotations

from dataclasses import dataclass, replace

NAME = "lobe"
CURRENT = "current"                   # the scene's own material
CHANNELS = ("luminance", "red", "green", "blue")
MODELS = ("phong", "blinn")
MAX_OVERLAYS = 4


@dataclass(frozen=True)
class Overlay:
    material: str = CURRENT   # a preset's name, or CURRENT
    specular: str = "phong"   # MODELS: (R·V)^α or (N·H)^α


@dataclass(frozen=True)
class LobeState:
    show: bool = False
    incidence_deg: float = 45.0
    light: int = 0
    channel: str = "luminance"
    overlays: tuple[Overlay, ...] = (Overlay(),)
    azimuth: tuple[float, float] = (-1.0, 0.0)   # the light's side in the sphere's picture (unit x, y up)

    def with_(self, **changes) -> "LobeState":
        return replace(self, **changes)
