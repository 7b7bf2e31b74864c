"""Plots panel: the selected light's attenuation against distance, its spot
factor against the angle θ off the axis, and the material's specular lobe
against the angle φ between R and V, each with the probed point marked.
The arrays come from app.model.curves; drawing is the widgets' job."""
from __future__ import annotations

import numpy as np

from app.model.curves import (attenuation_curve, attenuation_range, lobe_curve, probe_marks,
                                 spot_curve)
from app.model.lighting import lights_in_eye_space
from app.model.transforms import view_matrix
from app.scene.light_types import kind_of
from app.scene.model import NO_CONE_DEG
from app.ui.state.ui_state import UiState

Y_HEADROOM = 1.05


def marks_for(state: UiState, index: int):
    """ProbeMarks of light `index` at the probed point, or None without a probe."""
    probe = state.analysis.probe
    if probe is None or index >= len(probe.lights):
        return None
    scene = state.scene
    axis = lights_in_eye_space(scene.lights, view_matrix(scene.camera))[index].direction
    return probe_marks(probe, index, axis, scene.lighting.specular == "blinn")


def light_to_target(state: UiState, index: int) -> float:
    light, camera = state.scene.lights[index], state.scene.camera
    target = np.asarray(camera.target, dtype=np.float64)
    if light.space == "camera":  # the target as the eye sees it: straight ahead
        target = np.array([0.0, 0.0, -np.linalg.norm(np.subtract(camera.eye, camera.target))])
    return float(np.linalg.norm(np.subtract(light.position, target)))


def attenuation_plot(state: UiState, ui, index: int, marks) -> None:
    light = state.scene.lights[index]
    if not kind_of(light).has_position:
        ui.text("Attenuation: 1 (a directional light has no distance).", dim=True)
        return
    mark = marks.attenuation if marks else None
    d_max = attenuation_range(light_to_target(state, index), mark[0] if mark else None)
    curve = attenuation_curve(light.attenuation, d_max)
    a, b, c = light.attenuation
    ui.plot(f"1/({a:g} + {b:g}d + {c:g}d²)##attenuation", curve, "distance d", "attenuation", mark,
            Y_HEADROOM * float(curve.y.max()))


def spot_plot(state: UiState, ui, index: int, marks) -> None:
    light = state.scene.lights[index]
    cone = "no cone" if light.cutoff_deg == NO_CONE_DEG else f"δ = {light.cutoff_deg:g}°"
    mark = marks.spot if marks and kind_of(light).has_cone else None
    # The curve is drawn for the light's cone values whatever its type (see the note below).
    soft = light.edge_deg > 0.0 and light.cutoff_deg != NO_CONE_DEG
    title = f"spot: {'edge · ' if soft else ''}cos(θ)^{light.exponent:g}, {cone}"
    if soft:
        title += f", soft over {light.edge_deg:g}°"
    curve = spot_curve(light.cutoff_deg, light.exponent, edge_deg=light.edge_deg)
    ui.plot(f"{title}##spot", curve, "θ (degrees)", "spot factor", mark, Y_HEADROOM)
    if not kind_of(light).has_cone:
        ui.text("(Spot lights only: this light's spot factor is 1.)", dim=True)


def lobe_plot(state: UiState, ui, marks) -> None:
    alpha = state.scene.material.shininess
    vectors, power = (("N and H", "(N·H)^α") if state.scene.lighting.specular == "blinn"
                      else ("R and V", "(R·V)^α"))
    ui.plot(f"specular lobe: cos(φ)^{alpha:g}##lobe", lobe_curve(alpha), f"φ between {vectors} (degrees)",
            power, marks.lobe if marks else None, Y_HEADROOM)


def curves_panel(state: UiState, ui) -> UiState:
    """Three live plots for the selected light (ui: AnalysisWidgets)."""
    if not ui.header("Plots"):
        return state
    index = min(state.selected_light, len(state.scene.lights) - 1)
    marks = marks_for(state, index)
    ui.text(f"Light {index + 1}" + (", probed point marked" if marks else ""), dim=True)
    attenuation_plot(state, ui, index, marks)
    spot_plot(state, ui, index, marks)
    lobe_plot(state, ui, marks)
    return state
