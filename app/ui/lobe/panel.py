"""The Lobe window: (UiState, LobeWidgets) -> UiState. The controls (θ,
the light, the channel, the overlays), the polar plot (drag L's tip to move
the light), the lit sphere (drag on it: the light follows the mouse) and the
3D lobe. The numbers plotted are app.ui.lobe.curves'."""
from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from typing import Protocol

from app.scene.materials import list_presets
from app.ui.layout import Layout
from app.ui.lobe.curves import (INCIDENCE_MAX, LobeCurve, LobeSurface, directions, incidence_at, lobe_curves,
                                lobe_surface)
from app.ui.lobe.sphere import pointed_light
from app.ui.lobe.state import CHANNELS, CURRENT, MAX_OVERLAYS, MODELS, NAME, LobeState, Overlay
from app.ui.plots import AnalysisWidgets
from app.ui.state.ui_state import UiState

TITLE = "Lobe"   # stable: the docking layout knows the window by it
FIRST_SIZE = (640.0, 720.0)
MARGIN = 8.0
SPHERE_SIZE = 220
MIN_3D_WIDTH = 240.0
MODEL_LABELS = {"phong": "Phong (R·V)^α", "blinn": "Blinn (N·H)^α"}
MODEL_NAMES = {"phong": "Phong", "blinn": "Blinn"}
SPARE = ("gold", "chrome", "jade", "ruby")   # what "Add overlay" offers first
Render = Callable[[UiState, int], int]   # (state, size) -> the lit sphere's texture


class LobeWidgets(AnalysisWidgets, Protocol):
    def polar_plot(self, title: str, curves: list[LobeCurve], arrows: dict, light_tip: tuple[float, float]
                   ) -> tuple[float, float] | None: ...   # where L's tip was dragged to, or None
    def lobe_3d(self, title: str, surface: LobeSurface | None, curves: list[LobeCurve]) -> None: ...
    def sphere(self, label: str, texture: int, size: int) -> tuple[float, float] | None: ...  # (u, v) dragged


def lobe_state(state: UiState) -> LobeState:
    return state.feature(NAME)


def window_rect(layout: Layout) -> tuple[float, float, float, float]:
    x, y, w, h = layout.view_rect
    width, height = min(FIRST_SIZE[0], w - 2 * MARGIN), min(FIRST_SIZE[1], h - 2 * MARGIN)
    return x + w - width - MARGIN, y + MARGIN, width, height


def _choice(ui, label: str, labels: dict, current: str) -> str:
    names = list(labels)
    shown = ui.combo(label, [labels[n] for n in names], labels.get(current, current))
    return names[[labels[n] for n in names].index(shown)]


def overlay_rows(state: UiState, lobe: LobeState, ui) -> LobeState:
    """Each overlay's material and specular model; add one (up to 4) or remove one."""
    materials = {CURRENT: "current material", **{n: n.replace("_", " ") for n, _ in list_presets()}}
    overlays, removed = [], None
    for k, overlay in enumerate(lobe.overlays):
        material = _choice(ui, f"Overlay {k + 1}##overlay{k}", materials, overlay.material)
        names = list(MODEL_NAMES.values())
        model = MODELS[names.index(ui.radio(f"##model{k}", names, MODEL_NAMES[overlay.specular]))]
        if len(lobe.overlays) > 1:
            ui.same_line()
            if ui.button(f"Remove##overlay{k}"):
                removed = k
        overlays.append(Overlay(material, model))
    if removed is not None:
        del overlays[removed]
    if len(overlays) < MAX_OVERLAYS and ui.button("Add overlay"):
        used = {o.material for o in overlays}
        overlays.append(Overlay(next((m for m in SPARE if m not in used), CURRENT), "phong"))
    return lobe.with_(overlays=tuple(overlays))


def controls(state: UiState, lobe: LobeState, ui) -> LobeState:
    theta = ui.slider("Incidence θ (°)", lobe.incidence_deg, 0.0, INCIDENCE_MAX, "%.1f")
    lights = [f"{i + 1}: {l.type}" for i, l in enumerate(state.scene.lights)]
    light = lobe.light if 0 <= lobe.light < len(lights) else 0
    if len(lights) > 1:
        light = lights.index(ui.combo("Light##lobe", lights, lights[light]))
    channel = ui.combo("Channel##lobe", list(CHANNELS), lobe.channel)
    lobe = lobe.with_(incidence_deg=float(theta), light=light, channel=channel)
    return overlay_rows(state, lobe, ui)


@lru_cache(maxsize=4)
def plotted(scene, lobe: LobeState) -> tuple[tuple[LobeCurve, ...], LobeSurface | None]:
    """The curves and the surface, worked out once per scene and lobe state
    (the window draws every frame it is active; they change only with these)."""
    return tuple(lobe_curves(scene, lobe)), lobe_surface(scene, lobe)


def plots(state: UiState, lobe: LobeState, ui: LobeWidgets, render: Render) -> LobeState:
    curves, surface = plotted(state.scene, lobe)
    curves = list(curves)
    if not curves:
        ui.text("The scene has no light: add one in the Lights panel.", dim=True)
        return lobe
    length = max([float(c.intensity.max()) for c in curves] + [0.05]) * 1.05
    arrows = directions(lobe.incidence_deg, length)
    tip = (float(arrows["L"][0][1]), float(arrows["L"][1][1]))
    dragged = ui.polar_plot("Lobe in the plane of incidence##lobe", curves, arrows, tip)
    if dragged is not None:
        lobe = lobe.with_(incidence_deg=incidence_at(*dragged), azimuth=(-1.0, 0.0))
    pointer = ui.sphere("##lit sphere", render(state.with_feature(NAME, lobe), SPHERE_SIZE), SPHERE_SIZE)
    if pointer is not None:
        theta, azimuth = pointed_light(*pointer)
        lobe = lobe.with_(incidence_deg=theta, azimuth=azimuth)
    if ui.avail_width() >= SPHERE_SIZE + MIN_3D_WIDTH:   # beside the sphere where the window is wide enough
        ui.same_line()
    ui.lobe_3d("Lobe over the hemisphere##lobe3d", surface, curves)   # this frame's, as the polar plot
    return lobe


def lobe_window(state: UiState, ui: LobeWidgets, layout: Layout, render: Render) -> UiState:
    """The window, while open; `render` draws the lit sphere (app.ui.lobe.draw)."""
    lobe = lobe_state(state)
    if not lobe.show:
        return state
    visible, still_open = ui.begin_float(TITLE, window_rect(layout))
    if visible:
        lobe = plots(state, controls(state, lobe, ui), ui, render)
    ui.end_window()
    lobe = lobe if still_open else lobe.with_(show=False)
    return state if lobe == lobe_state(state) else state.with_feature(NAME, lobe)


def lobe_menu_item(state: UiState, ui) -> UiState:
    """View → Lobe, checked while open."""
    lobe = lobe_state(state)
    if ui.menu_item("Lobe", selected=lobe.show):
        state = state.with_feature(NAME, lobe.with_(show=not lobe.show))
    return state


def lobe_feature_state() -> LobeState:
    return LobeState()
