"""Typed readers for parsed JSON values.

Each reader returns a clean Python value (float, int, tuple ...) or raises
SceneError at the key path it was given. They are strict on purpose: other
tools read the same files, so what we accept is the contract.
"""
from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NoReturn

from app.file_names import name_problem
from app.messages import quoted

from .errors import SceneError
from .model import checked_elsewhere


@dataclass(frozen=True)
class Where:
    """A position in the input: the file and the key path inside it."""
    source: str
    path: str = ""

    def key(self, name: str) -> "Where":
        return Where(self.source, f"{self.path}.{name}" if self.path else name)

    def index(self, i: int) -> "Where":
        return Where(self.source, f"{self.path}[{i}]")

    def fail(self, message: str) -> NoReturn:
        raise SceneError(self.source, self.path, message)


def describe(value: Any) -> str:
    """How a found value is shown in a message, in JSON spelling."""
    if value is None or isinstance(value, bool):
        return {None: "null", True: "true", False: "false"}[value]
    if isinstance(value, str):
        return quoted(value, json_spelling=True)
    if isinstance(value, Mapping):
        return "an object"
    if isinstance(value, (list, tuple)):
        return f"a list of {len(value)}"
    if isinstance(value, numbers.Real):
        return _describe_number(value)
    return type(value).__name__


def _describe_number(value: numbers.Real) -> str:
    if isinstance(value, numbers.Integral):
        # Keeps the message one readable line for absurd integers like 10**400;
        # counted without str(), which refuses past 4300 digits.
        digits = _decimal_digits(int(value))
        return str(int(value)) if digits <= 20 else f"an integer of {digits} digits"
    x = float(value)
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "Infinity" if x > 0 else "-Infinity"
    return repr(x)


def _decimal_digits(n: int) -> int:
    n = abs(n)
    # 10**k <= n < 10**(k + 2), from n's bit length; one comparison settles it.
    k = max(int((n.bit_length() - 1) * 0.30102999566398120), 0)
    return k + 1 + (n >= 10 ** (k + 1))


def read_object(value: Any, where: Where, allowed: Collection[str]) -> Mapping:
    """A JSON object whose keys are all in `allowed` (none required)."""
    if not isinstance(value, Mapping):
        where.fail(f"expected an object, got {describe(value)}")
    for key in value:
        if key not in allowed:
            where.key(str(key)).fail("unknown key (expected one of: " + ", ".join(allowed) + ")")
    for key in getattr(value, "duplicate_keys", ()):
        # Parsers disagree on which copy wins, so neither is taken.
        where.key(key).fail("key given more than once")
    return value


def _is_number(value: Any) -> bool:
    # bool is an int in Python but `true` is not a number in JSON.
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def _as_finite(value: Any, where: Where) -> float:
    try:
        x = float(value)
    except OverflowError:  # an int too large for a float
        x = math.inf
    if not math.isfinite(x):
        where.fail(f"expected a finite number, got {describe(value)}")
    return x


def read_number(value: Any, where: Where, ok: Callable[[float], bool] | None = None,
                expected: str = "a number") -> float:
    """A finite number (int or float, never bool) passing `ok`, as a float."""
    if not _is_number(value):
        where.fail(f"expected {expected}, got {describe(value)}")
    x = _as_finite(value, where)
    if ok is not None and not ok(x):
        where.fail(f"expected {expected}, got {describe(value)}")
    return x


def read_whole(value: Any, where: Where, ok: Callable[[int], bool] | None = None,
               expected: str = "a whole number") -> int:
    """A whole number as an int; an integral float (800.0) counts as whole."""
    x = read_number(value, where, expected=expected)
    if not x.is_integer():
        where.fail(f"expected {expected}, got {describe(value)}")
    n = int(value) if isinstance(value, numbers.Integral) else int(x)
    if ok is not None and not ok(n):
        where.fail(f"expected {expected}, got {describe(value)}")
    return n


def read_bool(value: Any, where: Where) -> bool:
    if not isinstance(value, bool):
        where.fail(f"expected true or false, got {describe(value)}")
    return value


def read_string(value: Any, where: Where) -> str:
    if not isinstance(value, str):
        where.fail(f"expected a string, got {describe(value)}")
    return value


def check_file_name(name: str, where: Where) -> None:
    """Refuse here, at the edge, a name no file can have: each reader further
    on would fail on it in its own way (os.stat raises ValueError)."""
    problem = name_problem(name)
    if problem:
        where.fail(f"{describe(name)} can name no file: it {problem}")


def read_choice(value: Any, where: Where, choices: Sequence[str]) -> str:
    expected = "one of " + ", ".join(f'"{c}"' for c in choices)
    if not isinstance(value, str) or value not in choices:
        where.fail(f"expected {expected}, got {describe(value)}")
    return value


def read_list(value: Any, where: Where, lengths: Collection[int], expected: str) -> Sequence:
    """A JSON array (list or tuple) whose length is in `lengths`."""
    if not isinstance(value, (list, tuple)) or len(value) not in lengths:
        where.fail(f"expected {expected}, got {describe(value)}")
    return value


def read_vector(value: Any, where: Where, ok: Callable[[float], bool] | None = None,
                expected: str = "a number", lengths: Collection[int] = (3,)) -> tuple[float, ...]:
    """A list of numbers, each checked at its own path (`x[1]`)."""
    count = " or ".join(str(n) for n in sorted(lengths))
    items = read_list(value, where, lengths, f"a list of {count} numbers")
    return tuple(read_number(v, where.index(i), ok, expected) for i, v in enumerate(items))


Reader = Callable[[Any, Where], Any]


def read_record(value: Any, where: Where, make: Callable[..., Any],
                readers: Mapping[str, Reader]) -> Any:
    """An object read field by field; absent fields keep `make`'s defaults."""
    obj = read_object(value, where, tuple(readers))
    given = {name: readers[name](obj[name], where.key(name)) for name in readers if name in obj}
    with checked_elsewhere():  # the caller checks what involves several fields, at its own place
        return make(**given)


def number(ok: Callable[[float], bool] | None = None, expected: str = "a number") -> Reader:
    return lambda value, where: read_number(value, where, ok, expected)


def vec3(ok: Callable[[float], bool] | None = None, expected: str = "a number") -> Reader:
    return lambda value, where: read_vector(value, where, ok, expected)


def choice(choices: Sequence[str]) -> Reader:
    return lambda value, where: read_choice(value, where, choices)
