"""The guided tour of the lecture: its steps in the lecture's order, one data
file per language (app/lecture/tour/<language>.json), loaded at start and
validated as a scene is (SceneError: one line naming the file and key path).

A step names a figure's scene (app/lecture/figures/<name>.json) and the
changes it makes to it (key paths as in error messages and `sweep --vary`),
the view that shows it (the picture, the terms view with one pane picked, or
2–4 panes varying one key), and the control it points at (a key path of the
scene). Every scene a step shows is built and validated here, so the window
only ever gets good ones.

    tour = load_tour("es")
    step = tour.steps[2]
    step.scene, step.view.kind, step.view.pane, step.pane_scenes, step.control
"""
from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from app.lecture.data import data_source, read_data
from app.lecture.gallery import FIGURE_NAMES, figure_scene
from app.model.lighting import TERMS
from app.scene.checks import Where, describe, read_choice, read_list, read_object, read_string, read_whole
from app.scene.errors import SceneError
from app.scene.io import scene_from_dict, scene_to_dict
from app.scene.model import Scene
from app.sweep.keys import get_value, with_value

LANGUAGES = ("en", "es")
VIEW_KINDS = ("picture", "terms", "compare")
COMPARE_PANES = (2, 3, 4)
EQUATIONS = range(1, 7)   # the lecture's equations (1)–(6)
_ID = re.compile(r"[a-z][a-z0-9_]*\Z")
_TOUR_KEYS = ("format", "language", "title", "steps")
_STEP_KEYS = ("id", "title", "text", "formula", "equations", "numbers", "code", "scene", "view", "control")


@dataclass(frozen=True)
class View:
    """How a step is shown: `picture`; `terms` with `pane` picked (one of
    TERMS); or `compare`: one pane per value of `key` (2–4 of them)."""
    kind: str
    pane: str | None = None
    key: str | None = None
    values: tuple = ()


@dataclass(frozen=True)
class Number:
    """A live number beside the formula: `symbol` (as the formula writes it,
    e.g. "ka") is the scene's value at the key path `key`."""
    symbol: str
    key: str

    def value(self, scene: Scene) -> Any:
        """The number (or vector) now, in `scene` (the user may have moved it)."""
        return get_value(scene_to_dict(scene), self.key)


@dataclass(frozen=True)
class Step:
    id: str              # the same in every language
    title: str
    text: str            # the project's own words
    formula: str         # the lecture's equation(s), as text
    equations: tuple[int, ...]
    numbers: tuple[Number, ...]             # the formula's symbols and where their values are
    code: str | None     # Listing 1, where the step shows it
    figure: str          # the figure whose scene the step starts from
    changes: tuple[tuple[str, Any], ...]   # (key path, value) applied to it, in order
    scene: Scene         # the scene the step sets up
    view: View
    pane_scenes: tuple[Scene, ...]          # compare: one scene per value; else (scene,)
    control: str         # key path of the control the step points at


@dataclass(frozen=True)
class Tour:
    language: str
    title: str
    steps: tuple[Step, ...]

    def step(self, step_id: str) -> Step:
        for s in self.steps:
            if s.id == step_id:
                return s
        raise KeyError(step_id)


def tour_source(language: str) -> str:
    return data_source(f"tour/{language}.json")


def load_tour(language: str) -> Tour:
    """The tour in `language` (one of LANGUAGES), validated."""
    if language not in LANGUAGES:
        raise SceneError("<tour>", "language", f"expected one of {', '.join(LANGUAGES)}, got {describe(language)}")
    return tour_from_dict(read_data(f"tour/{language}.json"), tour_source(language), language)


def load_tours() -> dict[str, Tour]:
    """Every language's tour, checked to walk the same steps with the same scenes and views."""
    tours = {language: load_tour(language) for language in LANGUAGES}
    first = tours[LANGUAGES[0]]
    for language, tour in tours.items():
        check_same_steps(first, tour, tour_source(language))
    return tours


def check_same_steps(reference: Tour, tour: Tour, source: str) -> None:
    """A translation differs in its words only: same step ids in the same order,
    the same scene, view and control each."""
    ids = [s.id for s in reference.steps]
    if [s.id for s in tour.steps] != ids:
        raise SceneError(source, "steps", f"expected the steps {', '.join(ids)} in that order (as in "
                                          f"{tour_source(reference.language)}), got "
                                          f"{', '.join(s.id for s in tour.steps)}")
    for i, (a, b) in enumerate(zip(reference.steps, tour.steps)):
        for field in ("figure", "changes", "view", "control", "equations", "numbers"):
            if getattr(a, field) != getattr(b, field):
                raise SceneError(source, f"steps[{i}].{'scene' if field in ('figure', 'changes') else field}",
                                 f"differs from {tour_source(reference.language)}'s step {a.id!r}")


def tour_from_dict(data: Any, source: str, language: str | None = None) -> Tour:
    where = Where(source)
    obj = read_object(data, where, _TOUR_KEYS)
    for key in ("format", "language", "title", "steps"):
        if key not in obj:
            where.key(key).fail("missing (required)")
    read_whole(obj["format"], where.key("format"), lambda n: n == 1, "1")
    tour_language = read_choice(obj["language"], where.key("language"), LANGUAGES)
    if language is not None and tour_language != language:
        where.key("language").fail(f"expected {describe(language)} (the file's name), got {describe(tour_language)}")
    title = _text(obj["title"], where.key("title"))
    items = obj["steps"]
    if not isinstance(items, list) or not items:
        where.key("steps").fail(f"expected a non-empty list of steps, got {describe(items)}")
    steps = tuple(read_step(item, where.key("steps").index(i)) for i, item in enumerate(items))
    seen: dict[str, int] = {}
    for i, step in enumerate(steps):
        if step.id in seen:
            where.key("steps").index(i).key("id").fail(f"{describe(step.id)} is already steps[{seen[step.id]}]'s id")
        seen[step.id] = i
    return Tour(tour_language, title, steps)


def _text(value: Any, where: Where) -> str:
    text = read_string(value, where)
    if not text.strip():
        where.fail("expected some text, got an empty string")
    return text


def read_step(value: Any, where: Where) -> Step:
    obj = read_object(value, where, _STEP_KEYS)
    for key in ("id", "title", "text", "formula", "scene", "view", "control"):
        if key not in obj:
            where.key(key).fail("missing (required)")
    step_id = read_string(obj["id"], where.key("id"))
    if not _ID.match(step_id):
        where.key("id").fail(f"expected lower-case letters, digits and _ (a name), got {describe(step_id)}")
    equations = tuple(read_whole(v, where.key("equations").index(i), lambda n: n in EQUATIONS, "1 to 6")
                      for i, v in enumerate(read_list(obj.get("equations", []), where.key("equations"),
                                                      range(0, 7), "a list of equation numbers")))
    code = _text(obj["code"], where.key("code")) if "code" in obj else None
    figure, changes, scene_dict, scene = read_scene(obj["scene"], where.key("scene"))
    view, pane_scenes = read_view(obj["view"], where.key("view"), scene_dict, scene)
    control = read_control(obj["control"], where.key("control"), scene_dict)
    numbers = read_numbers(obj.get("numbers", []), where.key("numbers"), scene_dict)
    return Step(step_id, _text(obj["title"], where.key("title")), _text(obj["text"], where.key("text")),
                _text(obj["formula"], where.key("formula")), equations, numbers, code, figure, changes, scene,
                view, pane_scenes, control)


def read_numbers(value: Any, where: Where, scene_dict: dict) -> tuple[Number, ...]:
    """[{"symbol": "ka", "key": "material.ambient"}, …]: each key names something in the scene."""
    items = read_list(value, where, range(0, 17), "a list of up to 16 numbers")
    numbers = []
    for i, item in enumerate(items):
        at = where.index(i)
        obj = read_object(item, at, ("symbol", "key"))
        for key in ("symbol", "key"):
            if key not in obj:
                at.key(key).fail("missing (required)")
        numbers.append(Number(_text(obj["symbol"], at.key("symbol")), read_control(obj["key"], at.key("key"), scene_dict)))
    return tuple(numbers)


def _scene(data: dict, where: Where) -> Scene:
    """The scene of `data`, its errors told at `where` (…scene.lights[0].cutoff_deg)."""
    try:
        return scene_from_dict(data, source=where.source)
    except SceneError as exc:
        raise SceneError(where.source, f"{where.path}.{exc.path}" if exc.path else where.path,
                         exc.message) from None


def read_scene(value: Any, where: Where) -> tuple[str, tuple, dict, Scene]:
    """{"figure": NAME, "set": {KEY: VALUE, …}}: the figure's scene with those changes."""
    obj = read_object(value, where, ("figure", "set"))
    if "figure" not in obj:
        where.key("figure").fail("missing (required)")
    figure = read_choice(obj["figure"], where.key("figure"), FIGURE_NAMES)
    changes = obj.get("set", {})
    if not isinstance(changes, Mapping):
        where.key("set").fail(f"expected an object of key paths and values, got {describe(changes)}")
    data = scene_to_dict(figure_scene(figure))
    for key, change in changes.items():
        try:
            data = with_value(data, key, change, source=where.source)
        except SceneError as exc:
            raise SceneError(where.source, f"{where.path}.set.{key}", exc.message) from None
    return figure, tuple(changes.items()), data, _scene(data, where.key("set"))


def read_view(value: Any, where: Where, scene_dict: dict, scene: Scene) -> tuple[View, tuple[Scene, ...]]:
    obj = read_object(value, where, ("kind", "pane", "key", "values"))
    if "kind" not in obj:
        where.key("kind").fail("missing (required)")
    kind = read_choice(obj["kind"], where.key("kind"), VIEW_KINDS)
    allowed = {"picture": (), "terms": ("pane",), "compare": ("key", "values")}[kind]
    for key in ("pane", "key", "values"):
        if key in obj and key not in allowed:
            where.key(key).fail(f"not used by a {kind} view")
        if key not in obj and key in allowed:
            where.key(key).fail(f"missing (a {kind} view needs it)")
    if kind == "picture":
        return View(kind), (scene,)
    if kind == "terms":
        return View(kind, pane=read_choice(obj["pane"], where.key("pane"), TERMS)), (scene,)
    key = read_control(obj["key"], where.key("key"), scene_dict)
    values = read_list(obj["values"], where.key("values"), COMPARE_PANES, "a list of 2 to 4 values")
    panes = []
    for i, v in enumerate(values):
        pane_where = where.key("values").index(i)
        try:
            panes.append(scene_from_dict(with_value(scene_dict, key, v, source=where.source), source=where.source))
        except SceneError as exc:
            pane_where.fail(f"as {key}: {exc.message}")
    return View(kind, key=key, values=tuple(values)), tuple(panes)


def read_control(value: Any, where: Where, scene_dict: dict) -> str:
    """A key path that names something in the step's scene."""
    key = read_string(value, where)
    try:
        get_value(scene_dict, key, source=where.source)
    except SceneError as exc:
        where.fail(f"{describe(key)} names nothing in the step's scene: {exc.message}")
    return key
