"""Key paths into a scene's JSON form (`material.shininess`, `lights[0].cutoff_deg`,
`lights[0].attenuation[2]`), spelled as the scene validation's error messages
spell them, and values typed from the command line parsed by the type the key
already holds.

Only the parsing lives here; whether a value is allowed is decided by the one
scene validation (`scene_from_dict`), never by a second copy of its rules.
"""
from __future__ import annotations

import copy
import json
import math
import re
from typing import Any

from app.scene.errors import SceneError

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_INDEX = re.compile(r"\[(\d+)\]")
_KEY_HELP = "expected a key path like material.shininess or lights[0].cutoff_deg"


def parse_key(key: str, source: str = "--vary") -> tuple[str | int, ...]:
    """`lights[0].cutoff_deg` -> ("lights", 0, "cutoff_deg")."""
    steps: list[str | int] = []
    pos = 0
    while pos < len(key):
        if key[pos] == "[":
            match = _INDEX.match(key, pos)
            step = int(match.group(1)) if match else None
        else:
            start = pos + 1 if steps and key[pos] == "." else pos
            match = _NAME.match(key, start) if start == 0 or start > pos else None
            step = match.group(0) if match else None
        if match is None or not steps and not isinstance(step, str):
            raise SceneError(source, key, _KEY_HELP)
        steps.append(step)
        pos = match.end()
    if not steps:
        raise SceneError(source, key, _KEY_HELP)
    return tuple(steps)


def _child(node: Any, step: str | int, key: str, source: str) -> Any:
    if isinstance(step, str):
        if not isinstance(node, dict) or step not in node:
            known = ", ".join(sorted(node)) if isinstance(node, dict) else "none (not an object)"
            raise SceneError(source, key, f"no such key {step!r} (keys here: {known})")
        return node[step]
    if not isinstance(node, list) or not 0 <= step < len(node):
        size = f"{len(node)} items" if isinstance(node, list) else "not a list"
        raise SceneError(source, key, f"index [{step}] out of range ({size})")
    return node[step]


def get_value(data: dict, key: str, source: str = "--vary") -> Any:
    """The value at `key` in a scene dict (SceneError naming the key if absent)."""
    node: Any = data
    for step in parse_key(key, source):
        node = _child(node, step, key, source)
    return node


def with_value(data: dict, key: str, value: Any, source: str = "--vary") -> dict:
    """A deep copy of the scene dict with `key` set to `value`."""
    steps = parse_key(key, source)
    out = copy.deepcopy(data)
    node: Any = out
    for step in steps[:-1]:
        node = _child(node, step, key, source)
    _child(node, steps[-1], key, source)  # the key must exist: no new keys by typo
    node[steps[-1]] = value
    return out


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _number(text: str, key: str, source: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise SceneError(source, key, f"expected a number, got {text!r}") from None
    if not math.isfinite(x):
        raise SceneError(source, key, f"expected a finite number, got {text!r}")
    return x


def _json(text: str, key: str, source: str) -> Any:
    try:
        return json.loads(text, parse_constant=lambda c: _number(c, key, source))
    except json.JSONDecodeError as exc:
        raise SceneError(source, key, f"expected JSON like [1, 0, 0], got {text!r} ({exc.msg})") from None


def parse_value(text: str, current: Any, key: str, source: str = "--vary") -> Any:
    """The command-line text of a value, as the JSON value of the type `current` has.

    A number for a key holding a list of numbers (a colour, a position) is a
    strength: the scene's own vector times that number (`material.specular=0.5`
    halves ks). A list is written as JSON (`[1, 0, 0]`); a key holding an object
    (`material`) takes a name (`gold`) or a JSON object.
    """
    text = text.strip()
    if isinstance(current, bool):
        if text.lower() not in ("true", "false"):
            raise SceneError(source, key, f"expected true or false, got {text!r}")
        return text.lower() == "true"
    if _is_number(current):
        x = _number(text, key, source)
        return int(x) if isinstance(current, int) and x.is_integer() else x
    if isinstance(current, list) and text[:1] != "[":
        if current and all(_is_number(c) for c in current):
            return [c * _number(text, key, source) for c in current]
        return [text] if text else []  # a list of names (lighting.mistakes): one name
    if isinstance(current, (list, dict)) and text[:1] in "[{":
        return _json(text, key, source)
    return text
