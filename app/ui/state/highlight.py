"""The "match the highlight" offer made when the specular model changes.

For the same α Blinn's lobe is wider than Phong's; about 4α gives a
highlight of the same size (exact for small angles in the plane of
incidence), α/4 going back. The window offers that conversion after a
switch and applies it only when the user says so: α is never changed
silently."""
from __future__ import annotations

from dataclasses import dataclass

from app.scene.model import Scene

BLINN_ALPHA_FACTOR = 4.0


@dataclass(frozen=True)
class HighlightOffer:
    """After switching to `specular` with α = `alpha`: α = `suggested` would
    keep the highlight's size."""
    specular: str
    alpha: float
    suggested: float


def matching_alpha(alpha: float, to_specular: str) -> float:
    """The α in `to_specular` whose highlight is about the size of α's in the other model."""
    return alpha * BLINN_ALPHA_FACTOR if to_specular == "blinn" else alpha / BLINN_ALPHA_FACTOR


def offer_for(before: Scene, after: Scene) -> HighlightOffer | None:
    """The offer to make when the specular model went from `before`'s to `after`'s."""
    to = after.lighting.specular
    if to == before.lighting.specular or after.material.shininess == 0.0:
        return None   # α = 0 has no lobe to match
    alpha = after.material.shininess
    return HighlightOffer(to, alpha, matching_alpha(alpha, to))


def still_open(offer: HighlightOffer | None, scene: Scene) -> bool:
    """An offer stands while the model and α are as they were when it was made."""
    return (offer is not None and offer.specular == scene.lighting.specular
            and offer.alpha == scene.material.shininess)
