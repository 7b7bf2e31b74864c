"""Light panel: up to eight lights, each point, directional or spot, in world
or camera space (a headlight), with its colours, attenuation and cone."""
from __future__ import annotations

from dataclasses import replace

from app.scene.light_types import LIGHT_KINDS, kind_of
from app.scene.model import LIGHT_SPACES, LIGHT_TYPES, MAX_LIGHTS, NO_CONE_DEG, Light, Scene
from app.ui.panels.colour import colour_row
from app.ui.panels.new_light import aimed_at_target, new_light
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets

MAX_LIGHT_STRENGTH = 10.0
MAX_SPOT_EXPONENT = 128.0  # the slider's end; ctrl+click types larger values
MIN_CUTOFF_DEG = 0.1       # scenes refuse a cone of 0°
DEFAULT_CONE_DEG = 30.0
SPACE_LABELS = {"world": "world", "camera": "camera (headlight)"}


def light_label(index: int, light: Light) -> str:
    space = ", headlight" if light.space == "camera" else ""
    return f"{index + 1}: {light.type}{space}##light{index}"


def light_list(state: UiState, ui: Widgets) -> UiState:
    """Select, add (app.ui.panels.new_light: aimed at the target) and remove."""
    lights, selected = state.scene.lights, min(state.selected_light, len(state.scene.lights) - 1)
    for i, light in enumerate(lights):
        if ui.selectable(light_label(i, light), i == selected):
            selected = i
    if len(lights) >= MAX_LIGHTS:
        ui.line(f"{MAX_LIGHTS} lights, the most a scene has", dim=True)
    elif ui.button("Add light"):
        lights = (*lights, new_light(lights[selected], state.scene))
        selected = len(lights) - 1
    if len(lights) > 1:
        ui.same_line()
        if ui.button("Remove light"):
            lights = lights[:selected] + lights[selected + 1:]
            selected = min(selected, len(lights) - 1)
    scene = state.scene if lights is state.scene.lights else replace(state.scene, lights=lights)
    return state.with_(scene=scene, selected_light=selected)


def placement(light: Light, scene: Scene, ui: Widgets, key: str) -> Light:
    kind = ui.combo(f"Type##{key}", LIGHT_TYPES, light.type)
    labels = [SPACE_LABELS[s] for s in LIGHT_SPACES]
    space = LIGHT_SPACES[labels.index(ui.combo(f"Space##{key}", labels, SPACE_LABELS[light.space]))]
    new, old = LIGHT_KINDS[kind], kind_of(light)
    turned_spot = new.has_cone and not old.has_cone
    light = replace(light, type=kind, space=space)
    if turned_spot:  # a new spot points at the target, not along whatever direction it had
        light = replace(light, direction=aimed_at_target(light, scene))
    if new.has_position:
        light = replace(light, position=ui.drag3(f"Position##{key}", light.position, 0.02))
    if new.has_direction:
        direction = ui.drag3(f"Direction##{key}", light.direction, 0.01)
        ui.tooltip("The way the light travels (need not be unit length)")
        if any(c != 0.0 for c in direction):  # a zero direction means nothing
            light = replace(light, direction=direction)
        if new.has_cone and ui.button(f"Aim at target##{key}"):
            light = replace(light, direction=aimed_at_target(light, scene))
    ui.text("Ctrl or Shift + drag in the view moves this light around the target.", dim=True)
    return light


def colours(state: UiState, light: Light, ui: Widgets, key: str) -> tuple[UiState, Light]:
    values = {}
    for term, label in (("ambient", "Ambient La"), ("diffuse", "Diffuse Ld"), ("specular", "Specular Ls")):
        state, values[term] = colour_row(state, ui, f"{key}.{term}", label, getattr(light, term),
                                         MAX_LIGHT_STRENGTH, hdr=True)
    return state, replace(light, **values)


def falloff(light: Light, ui: Widgets, key: str) -> Light:
    """Attenuation 1/(a + b·d + c·d²) and, for a spot, the cone δ and exponent."""
    if kind_of(light).has_position:  # attenuated with distance
        terms = [ui.drag(f"{name}##{key}", value, 0.005, 0.0, 1000.0, "%.4f")
                 for name, value in zip(("Constant a", "Linear b", "Quadratic c"), light.attenuation)]
        terms = tuple(max(0.0, float(t)) for t in terms)
        if any(terms):  # all zero would be an infinitely bright light
            light = replace(light, attenuation=terms)
    if kind_of(light).has_cone:
        cutoff = cone(light, ui, key)  # a narrower cone takes the soft edge with it, at once
        light = replace(light, cutoff_deg=cutoff, edge_deg=min(light.edge_deg, cutoff))
        exponent = ui.slider(f"Spot exponent##{key}", light.exponent, 0.0, MAX_SPOT_EXPONENT, "%.1f")
        ui.tooltip("cos(θ)^e falloff inside the cone; ctrl+click to type values above 128")
        light = replace(light, exponent=max(0.0, float(exponent)))
        light = replace(light, edge_deg=soft_edge(light, ui, key))
    return light


def soft_edge(light: Light, ui: Widgets, key: str) -> float:
    """The soft edge's width, 0 (hard) to δ; kept within a cone made narrower.
    Without a cone there is no edge to soften: the value waits unchanged."""
    edge = min(light.edge_deg, light.cutoff_deg)
    if light.cutoff_deg == NO_CONE_DEG:
        return edge
    moved = ui.slider(f"Soft edge##{key}", edge, 0.0, light.cutoff_deg, "%.1f°")
    ui.tooltip("Smoothstep from δ - edge to δ; 0 is the lecture's hard cutoff")
    return edge if moved == edge else max(0.0, min(light.cutoff_deg, float(moved)))


def cone(light: Light, ui: Widgets, key: str) -> float:
    """δ in (0, 90], or 180 for no cone; leaving the no-cone box restores a 30° cone."""
    no_cone = ui.checkbox(f"No cone (δ = 180°)##{key}", light.cutoff_deg == NO_CONE_DEG)
    if no_cone:
        return NO_CONE_DEG
    cutoff = DEFAULT_CONE_DEG if light.cutoff_deg == NO_CONE_DEG else light.cutoff_deg
    moved = ui.slider(f"Cone δ##{key}", cutoff, MIN_CUTOFF_DEG, 90.0, "%.1f°")
    return cutoff if moved == cutoff else max(MIN_CUTOFF_DEG, min(90.0, float(moved)))


def light_panel(state: UiState, ui: Widgets) -> UiState:
    if not ui.header("Lights"):
        return state
    state = light_list(state, ui)
    index = state.selected_light
    light, key = state.scene.lights[index], f"light{index}"
    ui.separator()
    edited = placement(light, state.scene, ui, key)
    state, edited = colours(state, edited, ui, key)
    edited = falloff(edited, ui, key)
    if edited == light:
        return state
    lights = tuple(edited if i == index else l for i, l in enumerate(state.scene.lights))
    return state.with_(scene=replace(state.scene, lights=lights))
