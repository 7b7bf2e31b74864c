"""The window's layout kept between runs: Dear ImGui's ini text (where each
tool window docks or floats, the dock space's splits: app.ui.docking) in
layout.ini beside settings.json. ImGui writes and reads the text; here it is
only kept. A file that is not such text is set aside, as a corrupt settings
or session file is, so it never stops the window: the default layout is
built instead."""
from __future__ import annotations

import re
from pathlib import Path

from app.scene.jsonfile import write_atomic
from app.ui.files.session import set_aside

MAX_BYTES = 1 << 20   # a layout is a few kilobytes; more is not one
_HEADER = re.compile(r"\[[^\]\n]*\]\[[^\]\n]*\]")


def looks_like_ini(text: str) -> bool:
    """Every line blank, a `[Type][Name]` header or `key=value` fields, after a header."""
    seen_header = False
    for line in text.splitlines():
        line = line.strip()
        if not line:
            continue
        if _HEADER.fullmatch(line):
            seen_header = True
        elif not (seen_header and "=" in line):
            return False
    return "\0" not in text


def read_layout(path: Path) -> tuple[str | None, str | None]:
    """(the saved layout's text or None, a message for the status line or None)."""
    try:
        if path.stat().st_size > MAX_BYTES:
            raise ValueError("too large for a window layout")
        text = path.read_bytes().decode("utf-8")
        if not looks_like_ini(text):
            raise ValueError("not a Dear ImGui layout")
    except FileNotFoundError:
        return None, None
    except (OSError, ValueError) as exc:  # UnicodeDecodeError is a ValueError
        return None, set_aside_message(path, exc)
    return text, None


def set_aside_message(path: Path, problem) -> str:
    """Set the unusable layout file aside; the status line's message."""
    try:
        aside = set_aside(path)
    except OSError as rename_error:
        return f"the window layout {path} is unusable ({problem}) and could not be set aside: {rename_error}"
    return f"the window layout was unusable ({problem}) and was set aside as {aside.name}; the default layout is used"


def write_layout(text: str, path: Path) -> None:
    """Keep ImGui's layout text at `path` (atomically)."""
    write_atomic(path, text)
