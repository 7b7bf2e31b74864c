"""The lecture's formula (6) with the numbers of the probed pixel put in:

    I = Σ_i [ ka⊙La,i + att_i · spot_i · (kd⊙Ld,i · max(N·L, 0) + ks⊙Ls,i · max(R·V, 0)^α) ]

one term per light, then the sum and its clamp. The numbers are the probe's
(app.model.probe, float64) and the scene's own colours; `FormulaTerm.value`
recomputes each light's I from exactly the numbers shown, so a test can hold
the substitution to the probe. As LaTeX for imgui_microtex, and as plain
lines where it cannot render."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.model.probe import Probe
from app.scene.light_types import has_soft_edge
from app.scene.model import Scene

DIGITS = 3
GENERAL_LATEX = (r"I = \sum_i \Big[ k_a \odot L_{a,i} + f_{att,i}\, f_{spot,i} \big(",
                 r"\qquad k_d \odot L_{d,i}\, \max(N\cdot L_i, 0) + k_s \odot L_{s,i}\, \max(R_i\cdot V, 0)^{\alpha}"
                 r" \big) \Big]")
GENERAL_TEXT = "I = sum_i [ ka*La + att*spot*( kd*Ld*max(N.L, 0) + ks*Ls*max(R.V, 0)^alpha ) ]   (6)"


@dataclass(frozen=True)
class FormulaTerm:
    """One light's numbers in formula (6)."""
    ambient: np.ndarray       # ka⊙La
    attenuation: float
    spot: float
    diffuse_colour: np.ndarray   # kd⊙Ld
    n_dot_l: float
    specular_colour: np.ndarray  # ks⊙Ls
    r_dot_v: float
    shininess: float

    @property
    def lobe(self) -> float:
        """max(R·V, 0)^α on the lit side (pow0: 0^α = 0 for α > 0, x^0 = 1), 0 on the dark side."""
        if self.n_dot_l <= 0.0:
            return 0.0
        base = max(self.r_dot_v, 0.0)
        return 1.0 if self.shininess == 0.0 else (base ** self.shininess if base > 0.0 else 0.0)

    @property
    def value(self) -> np.ndarray:
        """This light's I from the numbers above."""
        lit = self.diffuse_colour * max(self.n_dot_l, 0.0) + self.specular_colour * self.lobe
        return self.ambient + self.attenuation * self.spot * lit


def not_formula_six(scene: Scene) -> str | None:
    """Why the scene's model is not the lecture's formula (6) (None when it is):
    the lighting options and mistakes change it; output and dither only
    change how the clamped colour is written."""
    lighting, reasons = scene.lighting, []
    if lighting.specular != "phong":
        reasons.append(f"{lighting.specular} specular")
    if lighting.viewer != "local":
        reasons.append(f"{lighting.viewer} viewer")
    if lighting.ambient_attenuated:
        reasons.append("attenuated ambient")
    if any(lighting.global_ambient):
        reasons.append("a global ambient")
    if any(scene.material.emission):
        reasons.append("an emission")
    if lighting.mistakes:
        reasons.append("mistakes " + ", ".join(lighting.mistakes))
    if any(has_soft_edge(light) for light in scene.lights):
        reasons.append("a soft spot edge")
    return "; ".join(reasons) or None


def formula_terms(scene: Scene, probe: Probe) -> list[FormulaTerm]:
    m = scene.material
    terms = []
    for light, probed in zip(scene.lights, probe.lights):
        t = probed.terms
        terms.append(FormulaTerm(np.asarray(t["ambient"], dtype=np.float64), float(t["attenuation"]),
                                 float(t["spot"]), np.multiply(m.diffuse, light.diffuse), float(t["n_dot_l"]),
                                 np.multiply(m.specular, light.specular), float(t["r_dot_v"]), m.shininess))
    return terms


def _number(value: float) -> str:
    return f"{value:.{DIGITS}f}"


def _rgb(value) -> str:
    return "(" + ", ".join(_number(float(v)) for v in value) + ")"


def term_latex(i: int, term: FormulaTerm) -> tuple[str, ...]:
    """Light i's line of formula (6) with its numbers, as three lines of LaTeX
    (one line is too wide to read beside the source)."""
    lobe = rf"{_number(max(term.r_dot_v, 0.0))}^{{{term.shininess:g}}}" if term.n_dot_l > 0.0 else "0"
    return (rf"I_{{{i + 1}}} = {_rgb(term.ambient)} + {_number(term.attenuation)} \cdot {_number(term.spot)}"
            r" \cdot \big(",
            rf"\qquad {_rgb(term.diffuse_colour)} \cdot {_number(max(term.n_dot_l, 0.0))}"
            rf" + {_rgb(term.specular_colour)} \cdot {lobe} \big)",
            rf"\qquad = {_rgb(term.value)}")


def term_text(i: int, term: FormulaTerm) -> str:
    lobe = f"{_number(max(term.r_dot_v, 0.0))}^{term.shininess:g}" if term.n_dot_l > 0.0 else "0"
    return (f"I{i + 1} = {_rgb(term.ambient)} + {_number(term.attenuation)}*{_number(term.spot)}*"
            f"( {_rgb(term.diffuse_colour)}*{_number(max(term.n_dot_l, 0.0))} + {_rgb(term.specular_colour)}*{lobe} )"
            f" = {_rgb(term.value)}")


def total_latex(probe: Probe) -> str:
    return rf"I = {_rgb(probe.unclamped)}, \quad \mathrm{{clamp}}(I, 0, 1) = {_rgb(probe.colour)}"


def total_text(probe: Probe) -> str:
    return f"I = {_rgb(probe.unclamped)}   clamp(I, 0, 1) = {_rgb(probe.colour)}"
