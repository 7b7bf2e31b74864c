"""The shader lab's text kept across sessions: written to the config folder
(app.userdirs.lab_text_path) as the session is, when it differs from the
exact lighting function, and put back in the editor at the next start. It is
compiled, and draws, only once the lab is opened (app.ui.lab.host)."""
from __future__ import annotations

from pathlib import Path

from app.scene.jsonfile import write_atomic
from app.ui.lab.files import read_lighting
from app.ui.state.lab import LabState, exact_lighting
from app.startup_files import read_startup_file


def kept_text(lab: LabState) -> str | None:
    """What to keep of the lab: its text, or None when it is the exact function."""
    if lab.text is None or lab.text == exact_lighting():
        return None
    return lab.text


def write_kept(text: str | None, path: Path) -> None:
    """Keep `text` at `path`; None (back to the exact function) removes the file."""
    if text is None:
        path.unlink(missing_ok=True)
    else:
        write_atomic(path, text)


def read_kept(path: Path) -> tuple[str | None, str | None]:
    """(the kept text or None, a message for the status line or None). A file
    that cannot be read is set aside (never lost, never overwritten by the
    next edit: app.startup_files) and reported; the lab then starts from the
    exact function."""
    return read_startup_file(path, "shader lab's kept text", lambda p: read_lighting(str(p)))


def restored(lab: LabState, text: str | None) -> LabState:
    """The lab at start with the kept text in its editor, to be compiled when opened."""
    return lab if text is None else lab.with_(text=text, edited_at=0.0)
