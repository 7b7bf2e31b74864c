"""Material panel: ka, kd, ks, the exponent α, the emission, and presets."""
from __future__ import annotations

from dataclasses import replace

from app.scene.model import Material
from app.ui.panels.colour import colour_row
from app.ui.panels.edits import unless_same
from app.ui.state.ui_state import CHOOSE, LOAD_PRESET, SAVE_PRESET, UiState
from app.ui.widgets import Widgets

MAX_EMISSION = 1.0         # the strength slider's end; ctrl+click types more (emission may exceed 1)
MAX_SHININESS = 2048.0  # α beyond 1000 gives a pin-point highlight; the slider is logarithmic
CUSTOM = "(edited)"
TERMS = (("ambient", "Ambient ka"), ("diffuse", "Diffuse kd"), ("specular", "Specular ks"))


def shown_preset(state: UiState) -> str:
    """The material's preset name, or CUSTOM where the material is not that
    preset: edited (an edit drops the name), or a listed name with other values
    (a file of the same name from elsewhere). A preset from a file outside the
    list (Load preset..., a drop, the session) keeps its name."""
    material = state.scene.material
    listed = dict(state.preset_materials).get(material.name)
    if material.name is None or (listed is not None and replace(listed, name=material.name) != material):
        return CUSTOM
    return material.name


def preset_picker(state: UiState, ui: Widgets) -> UiState:
    """A combo over the shipped and the user's presets, and the current
    material's preset first when the list lacks it; picking one loads it."""
    names = [name for name, _ in state.presets]
    current = shown_preset(state)
    chosen = ui.combo("Preset", names if current in names else [current, *names], current)
    if chosen != current and chosen in names:
        state = state.ask(LOAD_PRESET, dict(state.presets)[chosen])
    if ui.button("Load preset..."):
        state = state.ask(CHOOSE, LOAD_PRESET)
    ui.same_line()
    if ui.button("Save preset..."):
        state = state.ask(CHOOSE, SAVE_PRESET)
    return state


def material_editors(state: UiState, ui: Widgets) -> tuple[UiState, Material]:
    material = state.scene.material
    colours = {}
    for term, label in TERMS:
        state, colours[term] = colour_row(state, ui, f"material.{term}", label,
                                          getattr(material, term), 1.0)
    shininess = ui.slider("Shininess α", material.shininess, 0.0, MAX_SHININESS, "%.1f", log=True)
    ui.tooltip("The Phong exponent (logarithmic; ctrl+click to type any value >= 0)")
    state, colours["emission"] = colour_row(state, ui, "material.emission", "Emission", material.emission,
                                            MAX_EMISSION, hdr=True)
    ui.tooltip("Emission: added once to the sum (a glowing surface), the same at every point")
    edited = unless_same(material, shininess=max(0.0, float(shininess)), **colours)
    return state, edited


def material_panel(state: UiState, ui: Widgets) -> UiState:
    """Presets first, then the four terms; an edit drops the preset's name."""
    if not ui.header("Material"):
        return state
    state = preset_picker(state, ui)
    state, edited = material_editors(state, ui)
    if edited == state.scene.material:
        return state
    return state.with_(scene=replace(state.scene, material=replace(edited, name=None)))
