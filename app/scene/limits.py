"""The limits of the scene and preset readers, checked before the work is done.

A scene file is a few kilobytes and four levels deep; anything far beyond
that is a mistake or an attack, and is refused with one line saying which
limit it passed, before parsing it could cost time or memory. docs/limits.md
lists these for users.
"""
from __future__ import annotations

import numpy as np

from .errors import SceneError

# A scene is ~2 KB and a preset ~200 B; a megabyte leaves room for any hand-edit.
MAX_JSON_BYTES = 1 << 20
# A scene nests 4 deep (scene > lights > [0] > position); 32 is plenty.
MAX_JSON_DEPTH = 32
# Characters of one number. A double never needs more than ~25; 400 stays
# under 640, the lowest digit limit Python's int() can be set to, so reading
# an integer never fails inside the parser.
MAX_NUMBER_CHARS = 400
# The scene text chunk of a PNG, compressed and after decompression.
MAX_PNG_TEXT_BYTES = MAX_JSON_BYTES
# Chunks walked looking for it: a 16384 x 16384 screenshot has ~12,000 (64 KB
# of pixels each); a file of millions of empty chunks would take minutes.
MAX_PNG_CHUNKS = 100_000

_QUOTE, _BACKSLASH = ord('"'), ord("\\")
_OPENERS, _CLOSERS = (ord("["), ord("{")), (ord("]"), ord("}"))


def check_json_size(size: int, source: str, what: str = "the file") -> None:
    """Refuse a JSON text of `size` bytes (or characters) over MAX_JSON_BYTES."""
    if size > MAX_JSON_BYTES:
        raise SceneError(source, "", f"{what} is {size} bytes, more than the {MAX_JSON_BYTES} "
                                     "a scene or preset may have")


def check_json_depth(text: str, source: str) -> None:
    """Refuse arrays and objects nested deeper than MAX_JSON_DEPTH, naming the line."""
    data = np.frombuffer(text.encode("utf-8", "surrogatepass"), np.uint8)
    depth = np.cumsum(_bracket_steps(data))
    deepest = int(np.argmax(depth)) if depth.shape[0] else 0
    if depth.shape[0] and depth[deepest] > MAX_JSON_DEPTH:
        line = int(np.count_nonzero(data[:deepest] == ord("\n"))) + 1
        raise SceneError(source, "", f"line {line}: nested more than {MAX_JSON_DEPTH} deep "
                                     "(a scene nests 4 deep)")


def _bracket_steps(data: np.ndarray) -> np.ndarray:
    """+1 at each [ or { outside strings, -1 at each ] or }, 0 elsewhere."""
    index = np.arange(data.shape[0])
    backslash = data == _BACKSLASH
    # A quote is escaped when an odd run of backslashes comes right before it.
    last_other = np.maximum.accumulate(np.where(backslash, -1, index))
    quotes = np.flatnonzero(data == _QUOTE)
    run = quotes - 1 - last_other[np.maximum(quotes - 1, 0)]
    run[quotes == 0] = 0
    real = quotes[run % 2 == 0]
    # Real quotes alternate opening and closing a string.
    opened = np.zeros(data.shape[0] + 1, np.int64)
    opened[real + 1] = 1
    in_string = np.cumsum(opened)[:-1] % 2 == 1
    steps = np.isin(data, _OPENERS).astype(np.int8) - np.isin(data, _CLOSERS).astype(np.int8)
    steps[in_string] = 0
    return steps
