"""What a tour step does to the window: the scene and view it sets up
(app.lecture.tour.Step), where the control it points at is, and its live
numbers read from the scene as the user has it now. Plain functions of
UiState; the tour window (panel.py) calls them."""
from __future__ import annotations

import re
from functools import lru_cache

from app.lecture.tour import LANGUAGES, Step, Tour, load_tours
from app.scene.errors import SceneError
from app.scene.io import scene_to_dict
from app.scene.model import Scene
from app.sweep.keys import get_value
from app.ui.state.analysis import COMPARE, SIDE_BY_SIDE, SINGLE, TERMS, VARY
from app.ui.state.ui_state import UiState
from app.ui.tour.state import NAME, Before, TourState

_LIGHT = re.compile(r"lights\[(\d+)\]")


@lru_cache(maxsize=1)
def tours() -> dict[str, Tour]:
    """Every language's tour, loaded and checked once (they ship with the program)."""
    return load_tours()


def tour_state(state: UiState) -> TourState:
    return state.feature(NAME)


def current_step(tour: TourState) -> Step:
    steps = tours()[tour.language].steps
    return steps[min(tour.step, len(steps) - 1)]


def step_count(language: str = LANGUAGES[0]) -> int:
    return len(tours()[language].steps)


def shown(state: UiState, step: Step) -> UiState:
    """The state with the step's scene and view: the picture, the terms view
    with its pane picked, or one compare pane per value of its key."""
    analysis = state.analysis.cleared_probe()
    view = step.view
    if view.kind == "terms":
        analysis = analysis.with_(view_mode=TERMS, terms_pane=view.pane)
    elif view.kind == "compare":
        analysis = analysis.with_(view_mode=COMPARE, contrast=VARY, compare_layout=SIDE_BY_SIDE,
                                  vary_key=view.key, vary_values=tuple(view.values))
    else:
        analysis = analysis.with_(view_mode=SINGLE)
    return state.with_(scene=step.scene, analysis=analysis, selected_light=0)


def started(state: UiState, language: str | None = None) -> UiState:
    """The tour opened at its first step, what the user had kept to give back."""
    tour = tour_state(state)
    if tour.open:
        return state
    before = Before(state.scene, state.analysis, state.selected_light)
    tour = tour.with_(step=0, before=before, language=language or tour.language)
    return shown(state.with_feature(NAME, tour), current_step(tour))


def gone_to(state: UiState, index: int) -> UiState:
    """Step `index` (clamped to the tour), its scene and view set up."""
    tour = tour_state(state)
    tour = tour.with_(step=max(0, min(index, step_count(tour.language) - 1)))
    return shown(state.with_feature(NAME, tour), current_step(tour))


def left(state: UiState) -> UiState:
    """The tour closed: the scene, view and selected light the user had before it."""
    tour = tour_state(state)
    if not tour.open:
        return state
    before = tour.before
    state = state.with_(scene=before.scene, analysis=before.analysis, selected_light=before.selected_light)
    return state.with_feature(NAME, tour.with_(before=None))


def in_language(state: UiState, language: str) -> UiState:
    """The same step in another language: only the words change, the scene the user has stays."""
    return state.with_feature(NAME, tour_state(state).with_(language=language))


@lru_cache(maxsize=4)
def _scene_dict(scene: Scene) -> dict:
    return scene_to_dict(scene)


def value_text(value) -> str:
    if isinstance(value, bool) or value is None:
        return str(value)
    if isinstance(value, (int, float)):
        return f"{value:.4g}"
    if isinstance(value, (list, tuple)):
        return "(" + ", ".join(value_text(v) for v in value) + ")"
    return str(value)


def live_numbers(step: Step, scene: Scene) -> list[str]:
    """'ka = (0.0215, 0.1745, 0.0215)', … as the scene has them now; a key the
    user's changes took away (a light removed) shows as '—'."""
    rows = []
    for number in step.numbers:
        try:
            rows.append(f"{number.symbol} = {value_text(get_value(_scene_dict(scene), number.key))}")
        except SceneError:
            rows.append(f"{number.symbol} = —")
    return rows


# The panels' headers as the window shows them (English in both languages: the
# Spanish text names the controls the user sees).
PANELS = {"material": "Material", "lights": "Lights", "shading": "Shading", "lighting": "Model", "mesh": "Mesh"}
FIELDS = {"ambient": "ambient", "diffuse": "diffuse", "specular": "specular", "shininess": "shininess α",
          "position": "position", "attenuation": "attenuation a, b, c", "cutoff_deg": "cone δ",
          "exponent": "spot exponent", "type": "type", "direction": "direction", "edge_deg": "soft edge"}
PLACE_WORDS = {
    "en": {"panel": "{name} panel", "light": "light {n}", "drag": " (or Ctrl + drag in the view)"},
    "es": {"panel": "panel {name}", "light": "luz {n}", "drag": " (o Ctrl + arrastrar en la vista)"},
}


def control_place(key: str, language: str = "en") -> str:
    """Where the control at key path `key` is in the window, in words:
    'Lights panel, light 1: position'."""
    words = PLACE_WORDS[language]
    head = key.split(".")[0].split("[")[0]
    panel = words["panel"].format(name=PANELS.get(head, head))
    light = _LIGHT.match(key)
    field = key.rpartition(".")[2] if "." in key else ""
    what = FIELDS.get(field, field.replace("_", " "))
    where = f"{panel}, {words['light'].format(n=int(light.group(1)) + 1)}" if light else panel
    if head == "lights" and field == "position":
        what += words["drag"]
    return f"{where}: {what}" if what else where


def control_value(scene: Scene, key: str):
    try:
        return get_value(_scene_dict(scene), key)
    except SceneError:
        return None


def with_control(scene: Scene, key: str, value) -> Scene:
    """The scene with the step's control set to `value`, validated as a scene
    (SceneError: one line naming the key)."""
    from app.scene.io import scene_from_dict
    from app.sweep.keys import with_value
    return scene_from_dict(with_value(_scene_dict(scene), key, value, source="tour"), source="tour")


def control_labels(key: str) -> tuple[str, ...]:
    """The widgets of the side panels that edit key path `key`, by their
    labels (app/ui/panels: material.py, lights.py, shading.py draw them so;
    tests/ui/test_lecture_ui.py checks each is drawn), for the tour to frame."""
    from app.ui.state.shading import SHADING_LABELS
    light = _LIGHT.match(key)
    field = key.rpartition(".")[2] if "." in key else key
    if key == "shading":
        return tuple(f"shading:{label}" for label in SHADING_LABELS.values())
    if key == "material":
        return ("Preset",)
    if key.startswith("material."):
        colours = {"ambient": "Ambient ka", "diffuse": "Diffuse kd", "specular": "Specular ks", "emission": "Emission"}
        return (f"{colours[field]}##{key}",) if field in colours else ("Shininess α",) if field == "shininess" else ()
    if light is None:
        return ()
    at = f"light{light.group(1)}"
    colours = {"ambient": "Ambient La", "diffuse": "Diffuse Ld", "specular": "Specular Ls"}
    if field in colours:
        return (f"{colours[field]}##{at}.{field}",)
    single = {"position": "Position", "direction": "Direction", "type": "Type", "cutoff_deg": "Cone δ",
              "exponent": "Spot exponent", "edge_deg": "Soft edge"}
    if field in single:
        return (f"{single[field]}##{at}",)
    if field == "attenuation":
        return tuple(f"{name}##{at}" for name in ("Constant a", "Linear b", "Quadratic c"))
    return ()


# What each equation of the lecture evaluates, as the probe has it at a point
# (app.model.probe.LightProbe.terms): the step's formula with the point's numbers.
EQUATION_TERMS = {1: (("Ia", "ambient"),), 2: (("N·L", "n_dot_l"), ("Id", "diffuse")),
                  3: (("att", "attenuation"), ("Id", "diffuse")), 4: (("R·V", "r_dot_v"), ("Is", "specular")),
                  5: (("R·V", "r_dot_v"),), 6: (("I", "total"),)}
PROBE_WORDS = {"en": ("At the probed point", "Alt + click a point of the view to see this formula's numbers there."),
               "es": ("En el punto sondeado", "Alt + clic en un punto de la vista muestra ahí los números de la fórmula.")}


def probe_numbers(step: Step, probe, language: str = "en") -> str | None:
    """'At the probed point: N·L = 0.83, Id = (0.5, 0.08, 0.08)' for the
    step's equations, light 1's terms; the hint to probe when none is; None
    for a step without equations."""
    names = []
    for equation in step.equations:
        names += [n for n in EQUATION_TERMS.get(equation, ()) if n not in names]
    if not names:
        return None
    at, hint = PROBE_WORDS[language]
    if probe is None or not probe.lights:
        return hint
    terms = probe.lights[0].terms
    shown = [f"{symbol} = {value_text(_plain(terms[key]))}" for symbol, key in names if key in terms]
    return f"{at}: " + ", ".join(shown)


def _plain(value):
    """A probe's number or RGB array as value_text shows it."""
    try:
        return [float(v) for v in value]
    except TypeError:
        return float(value)


def kept_scene(state: UiState) -> Scene:
    """The scene the session keeps: the user's own while the tour shows its
    steps (closing the window mid-tour, the next start is where they were)."""
    tour = tour_state(state)
    return tour.before.scene if tour.open else state.scene
