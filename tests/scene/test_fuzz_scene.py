"""The scene and preset JSON loaders, fuzzed through the public load path.

Any bytes give a Scene (or Material) that saves and loads back unchanged, or a
SceneError of one bounded line. The strategies write JSON trees of the scene's
own shape with wrong types, huge numbers, long strings and deep nesting, texts
mutated at the character level, and raw bytes.
"""
from __future__ import annotations

import json
import math

from hypothesis import example, given
from hypothesis import strategies as st

from app.api import load_scene
from app.scene.errors import SceneError
from app.scene.io import load_preset, preset_to_dict, scene_from_dict, scene_to_dict
from app.scene.model import Material, Scene
from fuzz_support import outcome

NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-10**30, 10**30),
    st.sampled_from([0, 1, -1, 0.5, 1e308, -1e308, 5e-324, 10**400, 2**63, 180, 90, 16384, 16385]),
)
LEAVES = st.one_of(st.none(), st.booleans(), NUMBERS, st.text(max_size=20),
                   st.sampled_from(["builtin:teapot", "builtin:", "builtin:icosphere:99", "gold",
                                    "phong", "spot", "camera", "", "x.json", "../x.obj"]))
JSON_VALUES = st.recursive(LEAVES, lambda inner: st.one_of(
    st.lists(inner, max_size=5), st.dictionaries(st.text(max_size=10), inner, max_size=5)),
    max_leaves=20)


def _paths(tree, prefix=()):
    """Every (key path) in a JSON tree, the root included."""
    yield prefix
    if isinstance(tree, dict):
        for key, value in tree.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(tree, list):
        for i, value in enumerate(tree):
            yield from _paths(value, (*prefix, i))


def _set(tree, path, value):
    if not path:
        return value
    node = tree
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return tree


@st.composite
def nested(draw):
    """A value nested deeper than any scene: lists or objects in one another."""
    depth = draw(st.integers(1, 60))
    value = draw(LEAVES)
    for _ in range(depth):
        value = [value] if draw(st.booleans()) else {"k": value}
    return value


@st.composite
def scene_tree(draw, base=None):
    """The default scene's dict (or `base`) with a few values replaced, keys
    added or removed."""
    tree = json.loads(json.dumps(base if base is not None else scene_to_dict(Scene())))
    for _ in range(draw(st.integers(1, 4))):
        paths = list(_paths(tree))
        path = draw(st.sampled_from(paths))
        action = draw(st.sampled_from(["replace", "replace", "nest", "add", "drop"]))
        if action == "replace":
            tree = _set(tree, path, draw(JSON_VALUES))
        elif action == "nest":
            tree = _set(tree, path, draw(nested()))
        elif action == "add" and isinstance(tree, dict):
            tree[draw(st.text(max_size=12))] = draw(JSON_VALUES)
        elif action == "drop" and path:
            parent = tree
            for key in path[:-1]:
                parent = parent[key]
            del parent[path[-1]]
    return tree


def _text(tree) -> str:
    return json.dumps(tree, allow_nan=True)


HUGE_TOKENS = st.one_of(
    st.integers(300, 6000).map(lambda n: "9" * n),
    st.integers(300, 6000).map(lambda n: "1." + "0" * n + "1"),
    st.integers(300, 6000).map(lambda n: "1e" + "9" * n),
    st.sampled_from(["NaN", "Infinity", "-Infinity", "1e400", "-0", "00", "1.", ".5", "+1", "0x10"]),
    st.integers(1, 3000).map(lambda n: '"' + "k" * n * 100 + '"'),
    st.integers(1, 2000).map(lambda n: "[" * n + "]" * n),
)


@st.composite
def scene_text_with_tokens(draw) -> str:
    """Scene JSON with a raw token (a huge number, a long string, deep
    brackets) put in place of one value, bypassing json.dumps."""
    marker = "__FUZZ_TOKEN__"
    tree = draw(scene_tree())
    path = draw(st.sampled_from(list(_paths(tree))))
    text = _text(_set(tree, path, marker))
    return text.replace(json.dumps(marker), draw(HUGE_TOKENS), 1)


@st.composite
def mutated_text(draw, base) -> str:
    text = draw(base)
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, len(text)))
        piece = draw(st.one_of(st.text(max_size=4), st.sampled_from(list('{}[]",:\\') + ["\\u", "\ufeff"])))
        cut = draw(st.integers(0, 3))
        text = text[:at] + piece + text[at + cut:]
    return text


def load_file(tmp_path, data, name="fuzz.json", read=load_scene):
    path = tmp_path / name
    path.write_bytes(data if isinstance(data, bytes) else data.encode("utf-8", "surrogatepass"))
    return outcome(lambda: read(path), SceneError)


def check_scene(result) -> None:
    """A loaded scene is finite everywhere and survives saving and loading back."""
    if isinstance(result, str):
        return
    assert isinstance(result, Scene)
    def numbers(value):
        if isinstance(value, dict):
            return [n for v in value.values() for n in numbers(v)]
        if isinstance(value, list):
            return [n for v in value for n in numbers(v)]
        return [value] if isinstance(value, (int, float)) and not isinstance(value, bool) else []
    as_dict = scene_to_dict(result)
    assert all(math.isfinite(n) for n in numbers(as_dict))
    assert scene_from_dict(json.loads(json.dumps(as_dict))) == result


@given(scene_tree().map(_text))
@example('{"camera": {"far": 1' + "0" * 5000 + "}}")
@example('{"mesh": {"source": "' + "a" * 100_000 + '.obj"}}')
@example('{"' + "k" * 100_000 + '": 1}')
def test_scene_shaped_trees(tmp_path_factory, text):
    check_scene(load_file(tmp_path_factory.mktemp("scene"), text))


@given(scene_text_with_tokens())
def test_raw_tokens_in_scenes(tmp_path_factory, text):
    check_scene(load_file(tmp_path_factory.mktemp("scene"), text))


@given(mutated_text(scene_tree().map(_text)))
def test_mutated_scene_text(tmp_path_factory, text):
    check_scene(load_file(tmp_path_factory.mktemp("scene"), text))


@given(st.one_of(st.binary(max_size=500), JSON_VALUES.map(_text)))
def test_random_bytes_and_values(tmp_path_factory, data):
    check_scene(load_file(tmp_path_factory.mktemp("scene"), data))


def _with_material(tree) -> dict:
    material = tree.get("material", tree) if isinstance(tree, dict) else tree
    return scene_to_dict(Scene()) | {"material": material}


@given(scene_tree().map(_with_material))
def test_inline_materials(tmp_path_factory, tree):
    check_scene(load_file(tmp_path_factory.mktemp("scene"), _text(tree)))


PRESET = preset_to_dict(Material())


@given(st.one_of(scene_tree(base=PRESET).map(_text), mutated_text(st.just(_text(PRESET))),
                 scene_text_with_tokens(), st.binary(max_size=300)))
def test_preset_files(tmp_path_factory, data):
    result = load_file(tmp_path_factory.mktemp("preset"), data, "fuzz_preset.json", load_preset)
    if not isinstance(result, str):
        assert isinstance(result, Material)
        assert all(0.0 <= c <= 1.0 for c in (*result.ambient, *result.diffuse, *result.specular))
        assert math.isfinite(result.shininess) and result.shininess >= 0.0


@st.composite
def scene_dict_with_python_values(draw) -> dict:
    """What a script may pass to load_scene(dict): values JSON cannot spell."""
    tree = draw(scene_tree().filter(lambda t: isinstance(t, dict)))  # a non-dict is a TypeError
    path = draw(st.sampled_from(list(_paths(tree))[1:] or [("format",)]))
    value = draw(st.one_of(st.integers(4000, 6000).map(lambda n: -(10 ** n)), st.just(10 ** 5000),
                           st.tuples(NUMBERS, NUMBERS, NUMBERS), st.just(float("nan")),
                           st.just(b"bytes"), st.just({1: 2}), st.just(object())))
    return _set(tree, path, value)


@given(scene_dict_with_python_values())
def test_scene_dicts_from_scripts(tree):
    check_scene(outcome(lambda: load_scene(tree), SceneError))
