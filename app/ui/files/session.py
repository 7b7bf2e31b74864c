"""The session that survives: the current scene saved to the config folder on
exit and every few seconds while it changes, restored at the next start.

The session file is an ordinary scene file, so `lighting-explorer render
~/.config/lighting-explorer/session.json --out x.png` reproduces the view.
"""
from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from app.scene.errors import SceneError
from app.scene.io import load_scene, save_scene
from app.scene.jsonfile import write_atomic
from app.scene.model import Scene
from app.startup_files import read_startup_file, set_aside
from app.ui.files.paths import ensure_parent

AUTOSAVE_INTERVAL_S = 3.0
__all__ = ["AUTOSAVE_INTERVAL_S", "Autosaver", "load_session", "set_aside"]


def load_session(path: Path) -> tuple[Scene | None, str | None]:
    """(the saved scene or None, a message for the status line or None).

    A missing file is a first start; an unreadable or invalid one is set aside
    and the default scene is used, never a crash.
    """
    return read_startup_file(path, "saved session", load_scene)


@dataclass
class Autosaver:
    """Writes a value (the scene, the settings) to `path` with `write(value,
    path)` when it differs from the last one written, at most every
    `interval_s` seconds, and on `flush` (exit). Start with `saved` = what the
    file already holds so an unchanged session is not rewritten."""
    path: Path
    write: Callable[[Any, Path], None] = save_scene
    interval_s: float = AUTOSAVE_INTERVAL_S
    saved: Any = None
    last_write: float = float("-inf")
    # Keep the file as it was before this run's first write as <name>.bak
    # (the session: a run that goes wrong leaves the last good one).
    backup: bool = False

    def maybe_save(self, value, now: float) -> str | None:
        """Save if changed and due; returns an error message or None."""
        if value == self.saved or now - self.last_write < self.interval_s:
            return None
        return self.flush(value, now)

    def flush(self, value, now: float | None = None) -> str | None:
        """Save now if changed; returns an error message or None."""
        if value == self.saved:
            return None
        self.last_write = time.monotonic() if now is None else now
        try:
            ensure_parent(self.path)
            if self.backup:
                self._back_up()
            self.write(value, self.path)
        except (OSError, SceneError) as exc:
            return f"could not save {self.path}: {exc}"
        self.saved = value
        return None

    def _back_up(self) -> None:
        """Once a run: the file as it stands, copied to <name>.bak (atomically)."""
        self.backup = False
        if self.path.is_file():
            write_atomic(self.path.with_name(self.path.name + ".bak"), self.path.read_bytes())
