"""The Model panel's one-click switches, with what OpenGL 1.x takes kept:
switching to OpenGL 1.x sets every light's ambient La to 0 (OpenGL's lights
have none) and the window keeps the values it took (UiState.taken_ambients);
Lecture gives them back to the lights whose La is still 0, and says so."""
from __future__ import annotations

from dataclasses import replace

from app.scene.lighting import switch_to_lecture, switch_to_opengl1
from app.ui.state.ui_state import UiState


def _rgb(value) -> str:
    return "(" + ", ".join(f"{c:g}" for c in value) + ")"


def to_opengl1(state: UiState) -> UiState:
    """OpenGL 1.x's model; the lights' La values kept for Lecture (unless all are 0 already)."""
    scene, note = switch_to_opengl1(state.scene)
    ambients = tuple(light.ambient for light in state.scene.lights)
    kept = ambients if any(any(a) for a in ambients) else state.taken_ambients
    if any(any(a) for a in kept):
        note = note.removesuffix(".") + "; Lecture gives them back."
    return state.with_(scene=scene, highlight_offer=None, taken_ambients=kept).report(note)


def to_lecture(state: UiState) -> UiState:
    """The lecture's model, each light still at La 0 given back the value OpenGL 1.x took."""
    scene, note = switch_to_lecture(state.scene)
    taken, given = state.taken_ambients, []
    lights = list(scene.lights)
    for i, light in enumerate(lights):
        if i < len(taken) and not any(light.ambient) and any(taken[i]):
            lights[i] = replace(light, ambient=taken[i])
            given.append(f"lights[{i}] {_rgb(taken[i])}")
    if given:
        scene = scene.with_(lights=tuple(lights))
        note = "Lighting set to the lecture's model; ambient La given back (as before OpenGL 1.x): " \
            + ", ".join(given) + "."
    return state.with_(scene=scene, highlight_offer=None, taken_ambients=()).report(note)
