"""Probe panel: every term of the lighting equation at the probed surface
point, per light, in float64 (app.model.probe). The numbers are the probe's
own, formatted; nothing is recomputed here."""
from __future__ import annotations

import numpy as np

from app.model.output import written_levels_at
from app.model.probe import LightProbe, Probe
from app.scene.light_types import has_soft_edge
from app.scene.lighting import active_mistakes
from app.scene.model import Light, Scene
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets, number_text

# (row label, key in LightProbe.terms), in the order the equation reads;
# with the Blinn specular the lobe's row R·V becomes N·H.
BLINN_LOBE_ROW = ("N·H", "n_dot_h")
TERM_ROWS = (("N·L", "n_dot_l"), ("R·V", "r_dot_v"), ("attenuation", "attenuation"), ("spot factor", "spot"),
             ("ambient", "ambient"), ("diffuse", "diffuse"), ("specular", "specular"),
             ("I_light", "total"))
# Mistakes the probe, evaluating one point per fragment, cannot show.
NOT_PROBED = {"lecture_interpolation": "the lecture's interpolation", "affine_interpolation": "affine interpolation"}
HINT = "Alt+click the mesh to probe a point."


def value_text(value) -> str:
    """A scalar as 0.1234; a vector or colour as (0.1234, 0.5678, 0.9012)."""
    array = np.asarray(value, dtype=np.float64)
    if array.ndim == 0:
        return number_text(float(array))
    return "(" + ", ".join(number_text(float(v)) for v in array) + ")"


def light_rows(ui: Widgets, index: int, scene_light: Light | None, light: LightProbe, specular: str) -> None:
    """One light's vectors and terms: R and R·V for Phong's lobe, H and N·H for
    Blinn's, the edge factor for a spot with a soft edge."""
    ui.text(f"Light {index + 1} ({scene_light.type if scene_light else '?'})")
    ui.key_row("L", value_text(light.L))
    ui.key_row(*(("H", value_text(light.H)) if specular == "blinn" else ("R", value_text(light.R))))
    ui.key_row("distance d", number_text(light.distance))
    for label, key in TERM_ROWS:
        if key == "r_dot_v" and specular == "blinn":
            label, key = BLINN_LOBE_ROW
        if key == "spot" and scene_light is not None and has_soft_edge(scene_light):
            ui.key_row("edge factor", value_text(light.terms["edge"]))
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


def constant_rows(ui: Widgets, probe: Probe) -> None:
    """The terms added once to the sum, where the scene has them."""
    if np.any(probe.emission):
        ui.key_row("emission", value_text(probe.emission))
    if np.any(probe.global_ambient):
        ui.key_row("ka×global ambient", value_text(probe.global_ambient))


def total_rows(ui: Widgets, probe: Probe, scene: Scene) -> None:
    """The sum, its clamp, the value after sRGB (for sRGB output) and the 8-bit
    value written at the probed pixel (with the Bayer offset there if dithered)."""
    lighting = scene.lighting
    ui.key_row("sum I (unclamped)", value_text(probe.unclamped))
    ui.key_row("clamp(I, 0, 1)", value_text(probe.colour))
    if lighting.output == "srgb":
        ui.key_row("after sRGB", value_text(probe.written))
    levels = written_levels_at(probe.written, *probe.pixel, lighting.dither)   # dither: indexed by the pixel
    ui.key_row("8-bit (dithered)" if lighting.dither else "8-bit", "(" + ", ".join(str(int(c)) for c in levels) + ")")
    missed = [NOT_PROBED[m] for m in active_mistakes(lighting, scene.shading) if m in NOT_PROBED]
    if missed:
        ui.text("The probe evaluates one point, so these numbers leave out " + " and ".join(missed) + ".",
                dim=True)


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
    scene = state.analysis.probed or state.scene   # a contrast pane probes its own scene
    point_rows(ui, probe, at.size)
    constant_rows(ui, probe)
    lights, specular = scene.lights, scene.lighting.specular
    for index, light in enumerate(probe.lights):
        ui.separator()
        light_rows(ui, index, lights[index] if index < len(lights) else None, light, specular)
    ui.separator()
    total_rows(ui, probe, scene)
    return state
