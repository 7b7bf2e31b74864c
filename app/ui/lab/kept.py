"""The shader lab's text kept across sessions: written to the config folder
(app.userdirs.lab_text_path) as the session is, when it differs from the
exact lighting function, and put back in the editor at the next start. It is
compiled, and draws, only once the lab is opened (app.ui.lab.host)."""
from __future__ import annotations

from pathlib import Path

from app.scene.jsonfile import write_atomic
from app.ui.lab.files import read_lighting
from app.ui.state.lab import LabState, exact_lighting
from app.ui.files.session import set_aside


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
    that cannot be read is left where it is (never lost) and reported; the lab
    then starts from the exact function."""
    if not path.exists():
        return None, None
    try:
        return read_lighting(str(path)), None
    except OSError as exc:
        try:
            aside = set_aside(path)  # never lost, never overwritten by the next edit
        except OSError as rename_error:
            return None, f"the shader lab's kept text is unusable ({exc}) and could not be set aside: {rename_error}"
        return None, f"the shader lab's kept text was unusable and was set aside as {aside.name}: {exc}"


def restored(lab: LabState, text: str | None) -> LabState:
    """The lab at start with the kept text in its editor, to be compiled when opened."""
    return lab if text is None else lab.with_(text=text, edited_at=0.0)
