"""Names that can name no file, found before the system is asked.

A scene's JSON can spell any string, but the system takes a file name as
bytes without NUL. Python refuses the rest with a ValueError (NUL) or a
UnicodeEncodeError (a lone surrogate such as \\ud800, which is no character
and has no UTF-8 bytes) from deep inside os.stat or open, with no word on
which file. Every reader asks `name_problem` first, so that such a name is
refused once, at the edge, with the real reason.
"""
from __future__ import annotations

import os


def name_problem(name: str) -> str | None:
    """Why `name` can name no file, as "holds a NUL character (U+0000)"
    (callers say whose name), or None.

    The surrogates U+DC80 to U+DCFF pass: they are how Python spells the bytes
    of a file name that is not UTF-8 (os.fsencode turns them back into those
    bytes), so a name read from the command line round-trips through a scene.
    """
    if "\0" in name:
        return "holds a NUL character (U+0000)"
    try:
        os.fsencode(name)
    except UnicodeEncodeError as exc:
        return f"holds a lone surrogate (U+{ord(name[exc.start]):04X}), which is not a character"
    return None


def unusable_name(path: str | os.PathLike) -> str:
    """What is wrong with a name the system was never asked about (os.stat or
    open raised ValueError), for "the name ...": `name_problem`'s reason."""
    return name_problem(os.fspath(path)) or "is not one the system takes"
