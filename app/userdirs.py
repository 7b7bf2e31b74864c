"""Where the program keeps the user's files: the config folder (session,
settings, the user's own presets) and the default screenshots folder.

The platform's standard places, from platformdirs: on Linux
$XDG_CONFIG_HOME/lighting-explorer (else ~/.config/lighting-explorer) and the
XDG pictures folder; on macOS ~/Library/Application Support/lighting-explorer
and ~/Pictures; on Windows %APPDATA%\\lighting-explorer and the Pictures
folder. No GUI here: the scene package finds user presets through this module.
Only paths; nothing is created until something is written.
"""
from __future__ import annotations

import os
from pathlib import Path

import platformdirs

APP_FOLDER = "lighting-explorer"


def config_dir() -> Path:
    """The user's config folder for this program.

    Versions before platformdirs wrote to the XDG location on every platform.
    Where the platform's folder does not exist yet and that one does (only
    possible off Linux, where the two differ), that one stays in use, so a
    saved session, settings and presets are still found.
    """
    standard = Path(platformdirs.user_config_dir(APP_FOLDER, appauthor=False, roaming=True))
    earlier = xdg_config_dir()
    if not standard.is_dir() and earlier.is_dir():
        return earlier
    return standard


def xdg_config_dir() -> Path:
    """The folder earlier versions used everywhere: $XDG_CONFIG_HOME/lighting-explorer,
    else ~/.config/lighting-explorer (an empty or relative XDG_CONFIG_HOME is
    ignored, as the XDG spec says)."""
    base = os.environ.get("XDG_CONFIG_HOME", "")
    root = Path(base) if base and os.path.isabs(base) else Path.home() / ".config"
    return root / APP_FOLDER


def session_path() -> Path:
    """The scene saved on exit (and while edited) and restored at start."""
    return config_dir() / "session.json"


def settings_path() -> Path:
    """Window preferences: recent files, screenshot folder and size, MSAA."""
    return config_dir() / "settings.json"


def layout_path() -> Path:
    """Where the tool windows dock and float: Dear ImGui's ini, kept for the next start."""
    return config_dir() / "layout.ini"


def lab_text_path() -> Path:
    """The shader lab's text when it differs from the exact function, kept for the next start."""
    return config_dir() / "shader-lab.glsl"


def user_presets_dir() -> Path:
    """Material presets the user saved (the window's Save preset puts them here)."""
    return config_dir() / "presets"


def default_screenshots_dir() -> Path:
    """lighting-explorer inside the user's pictures folder."""
    return Path(platformdirs.user_pictures_dir()) / APP_FOLDER
