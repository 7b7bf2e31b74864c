"""How error messages show what the user gave: cut to a readable length, on one line.

A refusal names the bad value, but a value can be a megabyte long (a pasted
coordinate, a key, a mesh path). Every message that quotes user data goes
through `quoted` (values) or `shown` (file names, key paths), and every error
class passes its whole text through `one_line`, so stderr gets one short line
whatever the input was. The limits are in docs/limits.md.
"""
from __future__ import annotations

import json

# Characters of a value a message shows: the head and the tail around a "…".
QUOTED_CHARS = 60
# A whole message is never longer than this, even built from several values.
MESSAGE_CHARS = 1000
_ELLIPSIS = "…"


def _cut(text: str, limit: int) -> str:
    if len(text) <= limit:
        return text
    head = limit * 2 // 3  # the start says most about a value, the end about a path
    return text[:head] + _ELLIPSIS + text[len(text) - (limit - head):]


def _length_note(text: str, limit: int) -> str:
    return f" ({len(text)} characters)" if len(text) > limit else ""


def quoted(text: str, limit: int = QUOTED_CHARS, *, json_spelling: bool = False) -> str:
    """``repr(text)`` (or its JSON spelling) for a short value; a long one cut
    in the middle, with its length."""
    cut = _cut(text, limit)
    if not json_spelling:
        return repr(cut) + _length_note(text, limit)
    # json.dumps leaves C1 controls, U+2028 and lone surrogates as they are.
    spelled = json.dumps(cut, ensure_ascii=False)
    if not spelled.isprintable():
        spelled = "".join(c if c.isprintable() else json.dumps(c)[1:-1] for c in spelled)
    return spelled + _length_note(text, limit)


def shown(text: str, limit: int = QUOTED_CHARS * 2) -> str:
    """Text shown unquoted (a file name, a key path): cut like `quoted`, with
    unprintable characters escaped so they cannot break the line or the terminal."""
    cut = _cut(text, limit)
    if not cut.isprintable():
        cut = "".join(c if c.isprintable() else repr(c)[1:-1] for c in cut)
    return cut + _length_note(text, limit)


def one_line(message: str) -> str:
    """The message with every run of whitespace (newlines included) one space,
    no longer than MESSAGE_CHARS."""
    flat = " ".join(message.split())
    return flat if len(flat) <= MESSAGE_CHARS else flat[:MESSAGE_CHARS - 1] + _ELLIPSIS
