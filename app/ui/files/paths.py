"""Where the window keeps its files: the config folder and the default
screenshots folder, as app.userdirs decides them (platformdirs). Only paths
here; nothing is created until written."""
from __future__ import annotations

import time
from pathlib import Path

from app.userdirs import (APP_FOLDER, config_dir, default_screenshots_dir, lab_text_path,  # noqa: F401
                          layout_path, session_path, settings_path, user_presets_dir)


def ensure_parent(path: Path) -> None:
    """Create the folder a file is about to be written into."""
    path.parent.mkdir(parents=True, exist_ok=True)


NAME_PREFIX = "lighting-explorer"


def next_screenshot_path(folder: Path, now: float | None = None) -> Path:
    """A new name in `folder` (never an existing file): lighting-explorer-YYYYmmdd-HHMMSS[-N].png"""
    stamp = time.strftime("%Y%m%d-%H%M%S", time.localtime(now))
    path, counter = folder / f"{NAME_PREFIX}-{stamp}.png", 1
    while path.exists():
        counter += 1
        path = folder / f"{NAME_PREFIX}-{stamp}-{counter}.png"
    return path
