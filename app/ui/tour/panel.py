"""The Lecture tour window: step n of N, Back / Next, the step's text, its
formula with the scene's live numbers, the control it points at (and that
control itself, to move right here), Listing 1 where the step shows it, and
English / Español. Closing it gives the user back their scene."""
from __future__ import annotations

from app.lecture.tour import LANGUAGES
from app.scene.errors import SceneError
from app.scene.model import LIGHT_TYPES, SHADING_MODES
from app.ui.layout import Layout
from app.ui.state.ui_state import UiState
from app.ui.tour.state import NAME, TourState
from app.ui.tour.steps import (control_labels, control_place, control_value, current_step, gone_to, in_language,
                               left, live_numbers, probe_numbers, started, step_count, tour_state, with_control)
from app.ui.widgets import Widgets

TITLE = "Lecture tour"   # stable in every language: the docking layout knows the window by it
LANGUAGE_LABELS = {"en": "English", "es": "Español"}
WORDS = {
    "en": {"back": "Back", "next": "Next", "step": "Step {n} of {count}", "control": "Control",
           "numbers": "Now", "listing": "Listing 1", "leave": "Leave the tour", "language": "Language"},
    "es": {"back": "Atrás", "next": "Siguiente", "step": "Paso {n} de {count}", "control": "Control",
           "numbers": "Ahora", "listing": "Listado 1", "leave": "Salir del recorrido", "language": "Idioma"},
}
CHOICES = {"shading": SHADING_MODES}
FIRST_SIZE = (400.0, 330.0)
MARGIN = 8.0


def window_rect(layout: Layout) -> tuple[float, float, float, float]:
    """First placed at the 3D view's bottom right: the lecture's highlights
    are lit from above, so the lower corner hides least of a step's panes."""
    x, y, w, h = layout.view_rect
    width, height = min(FIRST_SIZE[0], w - 2 * MARGIN), min(FIRST_SIZE[1], h - 2 * MARGIN)
    return x + w - width - MARGIN, y + h - height - MARGIN, width, height


def control_editor(state: UiState, ui: Widgets, key: str) -> UiState:
    """The step's control, editable here as in its panel."""
    value = control_value(state.scene, key)
    label = f"{key}##tour"
    if isinstance(value, bool) or value is None:
        return state
    if isinstance(value, (int, float)):
        edited = ui.drag(label, float(value), max(abs(float(value)) * 0.01, 0.01))
    elif isinstance(value, list) and len(value) == 3 and all(isinstance(v, (int, float)) for v in value):
        edited = list(ui.drag3(label, tuple(float(v) for v in value), 0.01))
    elif isinstance(value, str) and (key in CHOICES or key.endswith(".type")):
        edited = ui.combo(label, CHOICES.get(key, LIGHT_TYPES), value)
    else:
        return state
    if edited == value or (isinstance(value, list) and list(edited) == [float(v) for v in value]):
        return state
    try:
        return state.with_(scene=with_control(state.scene, key, edited))
    except SceneError as exc:
        return state.report(str(exc), True)


def tour_contents(state: UiState, ui: Widgets) -> UiState:
    tour = tour_state(state)
    words, step = WORDS[tour.language], current_step(tour)
    labels = [LANGUAGE_LABELS[l] for l in LANGUAGES]
    chosen = ui.radio(f"{words['language']}##tour", labels, LANGUAGE_LABELS[tour.language])
    language = LANGUAGES[labels.index(chosen)]
    if language != tour.language:
        return in_language(state, language)
    count = step_count(tour.language)
    if ui.button(f"{words['back']}##tour"):
        return gone_to(state, tour.step - 1)
    ui.same_line()
    ui.line(words["step"].format(n=tour.step + 1, count=count))
    ui.same_line()
    if ui.button(f"{words['next']}##tour"):
        return gone_to(state, tour.step + 1)
    ui.separator()
    ui.text(step.title)
    ui.text(step.text)
    ui.separator()
    ui.text(step.formula)
    numbers = live_numbers(step, state.scene)
    if numbers:
        ui.text(f"{words['numbers']}: " + ";  ".join(numbers), dim=True)
    at_point = probe_numbers(step, state.analysis.probe, tour.language)
    if at_point:
        ui.text(at_point, dim=True)
    ui.separator()
    ui.text(f"{words['control']}: {control_place(step.control, tour.language)}")
    state = control_editor(state, ui, step.control)
    if step.code:
        ui.separator()
        ui.line(words["listing"], dim=True)
        for line in step.code.splitlines():
            ui.line(line)
    ui.separator()
    if ui.button(f"{words['leave']}##tour"):
        return left(state)
    return state


def tour_window(state: UiState, ui: Widgets, layout: Layout) -> UiState:
    """The feature's window: drawn while the tour is open; the step's control
    framed in its panel (and scrolled to) while it is."""
    if not tour_state(state).open:
        ui.point_at(())
        return state
    ui.point_at(control_labels(current_step(tour_state(state)).control))
    visible, still_open = ui.begin_float(TITLE, window_rect(layout))
    if visible:
        state = tour_contents(state, ui)
    ui.end_window()
    return state if still_open else left(state)


def tour_help_item(state: UiState, ui: Widgets) -> UiState:
    """Help → Lecture tour: opens it (checked while open; again leaves it)."""
    open_now = tour_state(state).open
    if ui.menu_item("Lecture tour", selected=open_now):
        return left(state) if open_now else started(state)
    return state


def tour_feature_state() -> TourState:
    return TourState()


__all__ = ["NAME", "TITLE", "tour_window", "tour_help_item", "tour_feature_state"]
