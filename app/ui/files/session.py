"""The session that survives: the current scene saved to the config folder on
exit and every few seconds while it changes, restored at the next start.

The session file is an ordinary scene file, so `lighting-explorer render
~/.config/lighting-explorer/session.json --out x.png` reproduces the view.
"""
from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from app.scene.errors import SceneError
from app.scene.io import load_scene, save_scene
from app.scene.model import Scene
from app.ui.files.paths import ensure_parent

log = logging.getLogger(__name__)

AUTOSAVE_INTERVAL_S = 3.0


def set_aside(path: Path, now: float | None = None) -> Path:
    """Rename a corrupt file to <name>.corrupt-YYYYmmdd-HHMMSS (never deleted:
    the user may want it back) and return the new path."""
    stamp = time.strftime("%Y%m%d-%H%M%S", time.localtime(now))
    target = path.with_name(f"{path.name}.corrupt-{stamp}")
    counter = 1
    while target.exists():  # two corruptions within one second keep both
        counter += 1
        target = path.with_name(f"{path.name}.corrupt-{stamp}-{counter}")
    path.rename(target)
    return target


def load_session(path: Path) -> tuple[Scene | None, str | None]:
    """(the saved scene or None, a message for the status line or None).

    A missing file is a first start; an unreadable or invalid one is set aside
    and the default scene is used, never a crash.
    """
    if not path.exists():
        return None, None
    try:
        return load_scene(path), None
    except SceneError as exc:
        try:
            aside = set_aside(path)
        except OSError as rename_error:
            return None, f"the saved session is unusable ({exc}) and could not be set aside: {rename_error}"
        log.warning("session %s set aside as %s: %s", path, aside, exc)
        return None, f"the saved session was unusable and was set aside as {aside.name}: {exc.message}"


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
            self.write(value, self.path)
        except (OSError, SceneError) as exc:
            return f"could not save {self.path}: {exc}"
        self.saved = value
        return None
