"""The terms view's picture: the panes ambient | diffuse | specular | sum side by
side, as `render --terms` writes it and the lecture's terms figure shows it."""
from __future__ import annotations

import numpy as np

from app.model.lighting import TERMS


def terms_strip(panes: dict[str, np.ndarray]) -> np.ndarray:
    """One H×4W image of the panes, left to right in TERMS order."""
    missing = [t for t in TERMS if t not in panes]
    if missing:
        raise ValueError(f"terms_strip: no pane for {', '.join(missing)}")
    return np.concatenate([panes[t] for t in TERMS], axis=1)


def pane_of(strip: np.ndarray, term: str) -> np.ndarray:
    """The pane `term` cut back out of a terms strip (its width is 4 panes)."""
    width = strip.shape[1] // len(TERMS)
    k = TERMS.index(term)
    return strip[:, k * width:(k + 1) * width]
