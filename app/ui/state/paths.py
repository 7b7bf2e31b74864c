"""Where the window keeps its files: the user's config folder (XDG) and the
default screenshots folder. Only paths here; nothing is created until written."""
from __future__ import annotations

import os
from pathlib import Path

APP_FOLDER = "lighting-explorer"


def config_dir() -> Path:
    """$XDG_CONFIG_HOME/lighting-explorer, or ~/.config/lighting-explorer.

    An empty or relative XDG_CONFIG_HOME is ignored, as the XDG spec says.
    """
    base = os.environ.get("XDG_CONFIG_HOME", "")
    root = Path(base) if base and os.path.isabs(base) else Path.home() / ".config"
    return root / APP_FOLDER


def session_path() -> Path:
    """The scene saved on exit (and while edited) and restored at start."""
    return config_dir() / "session.json"


def settings_path() -> Path:
    """Window preferences: recent files, screenshot folder and size, MSAA."""
    return config_dir() / "settings.json"


def user_presets_dir() -> Path:
    """Material presets the user saved; listed after the shipped presets/."""
    return config_dir() / "presets"


def default_screenshots_dir() -> Path:
    """$XDG_PICTURES_DIR/lighting-explorer, else ~/Pictures/lighting-explorer."""
    pictures = os.environ.get("XDG_PICTURES_DIR", "")
    root = Path(pictures) if pictures and os.path.isabs(pictures) else Path.home() / "Pictures"
    return root / APP_FOLDER


def ensure_parent(path: Path) -> None:
    """Create the folder a file is about to be written into."""
    path.parent.mkdir(parents=True, exist_ok=True)
