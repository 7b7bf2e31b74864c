"""Probe panel: every term of the lighting equation at the probed surface
point, per light, in float64 (app.model.probe). The numbers are the probe's
own, formatted; nothing is recomputed here."""
from __future__ import annotations

import math

import numpy as np

from app.model.probe import LightProbe, Probe
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets

DIGITS = 4
# (row label, key in LightProbe.terms), in the order the equation reads.
TERM_ROWS = (("N·L", "n_dot_l"), ("R·V", "r_dot_v"), ("attenuation", "attenuation"), ("spot factor", "spot"),
             ("ambient", "ambient"), ("diffuse", "diffuse"), ("specular", "specular"),
             ("I_light", "total"))
HINT = "Alt+click the mesh to probe a point."


def number_text(value: float) -> str:
    if not math.isfinite(value):
        return "inf" if value > 0 else "-inf"
    return f"{value:.{DIGITS}f}"


def value_text(value) -> str:
    """A scalar as 0.1234; a vector or colour as (0.1234, 0.5678, 0.9012)."""
    array = np.asarray(value, dtype=np.float64)
    if array.ndim == 0:
        return number_text(float(array))
    return "(" + ", ".join(number_text(float(v)) for v in array) + ")"


def light_rows(ui: Widgets, index: int, kind: str, light: LightProbe) -> None:
    ui.text(f"Light {index + 1} ({kind})")
    ui.key_row("L", value_text(light.L))
    ui.key_row("R", value_text(light.R))
    ui.key_row("distance d", number_text(light.distance))
    for label, key in TERM_ROWS:
        ui.key_row(label, value_text(light.terms[key]))


def point_rows(ui: Widgets, probe: Probe, size) -> None:
    face = "front" if probe.front else "back"
    ui.text(f"Pixel {probe.pixel} of {size[0]}x{size[1]}, triangle {probe.triangle} ({face} face)")
    # The probe reports the model itself at this point (interpolated normal,
    # per fragment); flat and Gouraud pixels show their approximation of it.
    ui.text("Evaluated per fragment at this point (flat and Gouraud approximate it).", dim=True)
    ui.key_row("P (eye)", value_text(probe.position))
    ui.key_row("N", value_text(probe.normal))
    ui.key_row("V", value_text(probe.view))
    if not probe.has_normal:
        ui.text("No usable normal here: ambient only.", error=True)


def total_rows(ui: Widgets, probe: Probe) -> None:
    ui.key_row("sum I (unclamped)", value_text(probe.unclamped))
    ui.key_row("clamp(I, 0, 1)", value_text(probe.colour))
    ui.key_row("8-bit", "(" + ", ".join(str(int(round(255.0 * c))) for c in probe.colour) + ")")


def probe_tool_rows(state: UiState, ui: Widgets) -> UiState:
    """The probe tool switch (key P) and the Analysis window's."""
    analysis = state.analysis
    tool = ui.checkbox("Probe tool (left click probes)", analysis.probe_tool)
    ui.tooltip("Left click or drag in the view probes instead of orbiting (key P); Alt+click always probes")
    shown = ui.checkbox("Analysis window (probe, plots)", analysis.show_window)
    if (tool, shown) == (analysis.probe_tool, analysis.show_window):
        return state
    return state.with_(analysis=analysis.with_(probe_tool=tool, show_window=shown or (tool and not analysis.probe_tool)))


def probe_panel(state: UiState, ui: Widgets) -> UiState:
    """The probed point's numbers."""
    if not ui.header("Probe"):
        return state
    probe, at = state.analysis.probe, state.analysis.probe_at
    if at is None:
        ui.text(HINT, dim=True)
        return state
    if ui.button("Clear probe"):
        return state.with_(analysis=state.analysis.cleared_probe())
    if probe is None:
        ui.text(f"Pixel {at.pixel}: background, nothing to probe.", dim=True)
        return state
    point_rows(ui, probe, at.size)
    for index, light in enumerate(probe.lights):
        ui.separator()
        kind = state.scene.lights[index].type if index < len(state.scene.lights) else "?"
        light_rows(ui, index, kind, light)
    ui.separator()
    total_rows(ui, probe)
    return state
