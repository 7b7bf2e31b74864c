"""Model panel: the lighting model's options beyond the lecture, the one-click
"OpenGL 1.x" and "Lecture" switches, and the classic mistakes as a checklist
(docs/lighting-model.md describes each). Material emission and a spot's soft
edge live in the Material and Lights panels."""
from __future__ import annotations

from dataclasses import replace

from app.scene.mistakes import MISTAKE_TITLES, MISTAKE_WRONGS, ignored_text
from app.scene.model import LECTURE, MISTAKE_MODES, MISTAKES, OPENGL1, Lighting, Scene
from app.ui.panels.colour import colour_row
from app.ui.panels.model_switch import to_lecture, to_opengl1
from app.ui.state.highlight import offer_for, still_open
from app.ui.state.ui_state import UiState
from app.ui.widgets import Widgets

SPECULAR_LABELS = {"phong": "Phong (R·V)", "blinn": "Blinn (N·H)"}
VIEWER_LABELS = {"local": "local", "infinite": "infinite"}
OUTPUT_LABELS = {"linear": "linear", "srgb": "sRGB"}
MAX_GLOBAL_AMBIENT = 1.0   # the slider's end; ctrl+click types more


def model_name(lighting: Lighting) -> str:
    """Which named model the options make, if any."""
    plain = replace(lighting, output="linear", dither=False, mistakes=())
    name = {LECTURE: "the lecture's", OPENGL1: "OpenGL 1.x"}.get(plain, "custom")
    return f"Model: {name}" + (" (with mistakes)" if lighting.mistakes else "")


def _pick(ui: Widgets, label: str, labels: dict, current: str) -> str:
    """A labelled row of radio buttons."""
    ui.text(f"{label}:")
    ui.same_line()
    names = list(labels)
    shown = ui.radio(label, [labels[n] for n in names], labels[current])
    return names[[labels[n] for n in names].index(shown)]


def switch_buttons(state: UiState, ui: Widgets) -> UiState:
    """One click each; the status line says what else changed (light ambients)."""
    ui.text(model_name(state.scene.lighting), dim=True)
    opengl1 = ui.button("OpenGL 1.x")
    ui.tooltip("Blinn, infinite viewer, attenuated ambient, global ambient 0.2, and every light's "
               "ambient set to 0 (OpenGL's lights have none; Lecture gives them back)")
    ui.same_line()
    lecture = ui.button("Lecture")
    ui.tooltip("The lecture's model: every option at its default (output and dither kept, no mistakes); "
               "the lights' ambient La that OpenGL 1.x set to 0 given back")
    if not (opengl1 or lecture):
        return state
    return to_opengl1(state) if opengl1 else to_lecture(state)


def highlight_rows(state: UiState, ui: Widgets) -> UiState:
    """The α conversion on offer after a switch, applied only on a click."""
    offer, scene = state.highlight_offer, state.scene
    if not still_open(offer, scene):
        return state if offer is None else state.with_(highlight_offer=None)
    wider = "wider" if offer.specular == "blinn" else "narrower"
    ui.text(f"At the same α the highlight is {wider} now.", dim=True)
    if ui.button(f"Match the highlight: α {offer.alpha:g} to {offer.suggested:g}"):
        material = replace(scene.material, shininess=offer.suggested, name=None)
        return state.with_(scene=scene.with_(material=material), highlight_offer=None).report(
            f"Shininess α set to {offer.suggested:g} (was {offer.alpha:g}) to match the highlight.")
    ui.same_line()
    if ui.button("Keep α"):
        return state.with_(highlight_offer=None)
    return state


def specular_rows(state: UiState, ui: Widgets) -> UiState:
    scene = state.scene
    specular = _pick(ui, "Specular", SPECULAR_LABELS, scene.lighting.specular)
    ui.tooltip("Phong: pow(R·V, α) (the lecture). Blinn: pow(N·H, α), H = normalize(L + V) (OpenGL 1.x)")
    if specular != scene.lighting.specular:
        edited = scene.with_(lighting=replace(scene.lighting, specular=specular))
        state = state.with_(scene=edited, highlight_offer=offer_for(scene, edited))
    return highlight_rows(state, ui)


def option_rows(state: UiState, ui: Widgets) -> tuple[UiState, Lighting]:
    lighting = state.scene.lighting
    viewer = _pick(ui, "Viewer", VIEWER_LABELS, lighting.viewer)
    ui.tooltip("local: V = normalize(-P) (the lecture). infinite: V = (0, 0, 1) in eye space (OpenGL 1.x)")
    attenuated = ui.checkbox("Ambient attenuated", lighting.ambient_attenuated)
    ui.tooltip("A light's ambient is attenuated and cut by the spot cone with the rest (OpenGL 1.x)")
    state, global_ambient = colour_row(state, ui, "lighting.global_ambient", "Global ambient",
                                       lighting.global_ambient, MAX_GLOBAL_AMBIENT, hdr=True)
    output = _pick(ui, "Output", OUTPUT_LABELS, lighting.output)
    ui.tooltip("sRGB: the clamped value is sRGB-encoded before it is written (colours stay linear)")
    dither = ui.checkbox("Dither (8x8 Bayer)", lighting.dither)
    ui.tooltip("Ordered dither before the 8-bit rounding: bands go, the brightness stays")
    return state, replace(lighting, viewer=viewer, ambient_attenuated=attenuated,
                          global_ambient=global_ambient, output=output, dither=dither)


def mistake_rows(scene: Scene, ui: Widgets) -> tuple[str, ...]:
    """The checklist; a mistake that cannot act in this shading mode is greyed, with why."""
    ui.separator()
    ui.text("Classic mistakes, on purpose")
    chosen = []
    for name in MISTAKES:
        acts = scene.shading in MISTAKE_MODES[name]
        if ui.checkbox(f"{MISTAKE_TITLES[name]}##mistake.{name}", name in scene.lighting.mistakes, enabled=acts):
            chosen.append(name)
        ui.tooltip(f'"{name}" in the scene file')
        ui.text(MISTAKE_WRONGS[name], dim=True)
        if not acts:
            ui.text(ignored_text(name, scene.shading), dim=True)
    kept = scene.lighting.mistakes
    return kept if set(kept) == set(chosen) else tuple(chosen)   # the file's order, if unchanged


def model_panel(state: UiState, ui: Widgets) -> UiState:
    """The options of the lighting model, then the mistakes."""
    if not ui.header("Model"):
        return state
    state = switch_buttons(state, ui)
    state = specular_rows(state, ui)
    state, lighting = option_rows(state, ui)
    lighting = replace(lighting, mistakes=mistake_rows(state.scene, ui))
    if lighting == state.scene.lighting:
        return state
    return state.with_(scene=state.scene.with_(lighting=lighting))
