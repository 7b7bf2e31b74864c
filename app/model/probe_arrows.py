"""The probed point's vectors as arrows, in eye space: N and V, then L and R
of each light, sized by the point's depth so they look the same at any
distance, and where an eye-space point lands in the view. Pure numpy: the GL
drawing is app.render.probe_overlay, the labels app.ui.analysis.labels."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.model.probe import Probe

ARROW_SIZE = 0.15      # × the point's eye-space distance
COLOURS = {"N": (0.35, 0.65, 1.0), "L": (1.0, 0.85, 0.2), "R": (1.0, 0.35, 0.8), "V": (0.35, 1.0, 0.55),
           "P": (1.0, 1.0, 1.0)}


@dataclass(frozen=True)
class Arrow:
    """One vector drawn from the probed point: its label ("N", "L1", …),
    eye-space origin and unit direction, and colour."""
    label: str
    origin: np.ndarray
    direction: np.ndarray
    colour: tuple[float, float, float]

    def tip(self, length: float) -> np.ndarray:
        return self.origin + self.direction * length


def arrow_length(probe: Probe) -> float:
    return ARROW_SIZE * float(np.linalg.norm(probe.position))


def probe_arrows(probe: Probe) -> list[Arrow]:
    """N and V, then L and R of each light (numbered from 1 when there are several)."""
    P = probe.position
    arrows = [Arrow("N", P, probe.normal, COLOURS["N"]), Arrow("V", P, probe.view, COLOURS["V"])]
    several = len(probe.lights) > 1
    for i, light in enumerate(probe.lights):
        suffix = str(i + 1) if several else ""
        arrows.append(Arrow("L" + suffix, P, light.L, COLOURS["L"]))
        arrows.append(Arrow("R" + suffix, P, light.R, COLOURS["R"]))
    return [a for a in arrows if np.linalg.norm(a.direction) > 0.0]


def eye_to_pixel(point: np.ndarray, projection: np.ndarray, width: int, height: int) -> tuple[float, float] | None:
    """Where an eye-space point lands in a width×height view: (column, row)
    in pixels from the top left (pixel (i, j) spans [i, i+1) × [j, j+1)), or
    None behind the eye."""
    clip = projection @ np.append(point, 1.0)
    if clip[3] <= 0.0:
        return None
    x_ndc, y_ndc = clip[0] / clip[3], clip[1] / clip[3]
    return (x_ndc + 1.0) * 0.5 * width, (1.0 - y_ndc) * 0.5 * height
