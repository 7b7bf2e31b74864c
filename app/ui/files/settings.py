"""Window preferences kept between runs (settings.json in the config folder):
recent files, the screenshot folder and size, MSAA, the light marker, the
window's size and place and the panel column's width.

Tolerant on read: an unknown or ill-typed entry falls back to its default;
a file that is not UTF-8, not JSON, nested too deep or not an object is set
aside (app.startup_files), so a bad file never stops the window.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path

from app.scene.jsonfile import read_json, write_atomic
from app.ui.files.paths import default_screenshots_dir, ensure_parent
from app.startup_files import read_startup_file
from app.scene.validate import DEFAULT_MAX_SIZE

MAX_RECENT = 10
MAX_DRAG_ERROR = 8.0  # 8-bit levels: the View panel's slider's end
MIN_WINDOW = 200  # a window restored smaller than this would be unusable
MSAA_CHOICES = (0, 2, 4, 8)  # 0 = off: under software GL MSAA costs 3-6x per frame


@dataclass(frozen=True)
class Settings:
    """Preferences; `screenshot_size` None means the 3D view's own size."""
    recent: tuple[str, ...] = ()
    screenshot_dir: str = field(default_factory=lambda: str(default_screenshots_dir()))
    screenshot_size: tuple[int, int] | None = None
    msaa_samples: int = 0
    show_light: bool = True
    window_size: tuple[int, int] | None = None       # None: the default 1280x720
    window_position: tuple[int, int] | None = None   # None: where the desktop puts it
    side_width: float = 380.0                        # the panel column, as the user dragged it
    # While the camera or a light is dragged, a level of detail whose picture
    # stays within this many 8-bit levels of the full mesh's may be drawn
    # (app.render.lod); the frame after the drag is exact.
    drag_max_error: float = 2.0
    exact_while_dragging: bool = False


def _int_pair(value, lo: int, hi: int) -> bool:
    return (isinstance(value, list) and len(value) == 2
            and all(isinstance(n, int) and not isinstance(n, bool) and lo <= n <= hi for n in value))


def add_recent(settings: Settings, path: str) -> Settings:
    """`path` first in the recent list, without duplicates, at most MAX_RECENT."""
    recent = (path, *(p for p in settings.recent if p != path))[:MAX_RECENT]
    return replace(settings, recent=recent)


def _valid(name: str, value) -> bool:
    if name == "recent":
        return isinstance(value, list) and all(isinstance(p, str) for p in value)
    if name == "screenshot_dir":
        return isinstance(value, str) and bool(value)
    if name == "screenshot_size":
        return value is None or (isinstance(value, list) and len(value) == 2
                                 and all(isinstance(n, int) and 1 <= n <= DEFAULT_MAX_SIZE for n in value))
    if name == "msaa_samples":
        return value in MSAA_CHOICES
    if name == "window_size":
        return value is None or _int_pair(value, MIN_WINDOW, DEFAULT_MAX_SIZE)
    if name == "window_position":
        return value is None or _int_pair(value, -DEFAULT_MAX_SIZE, DEFAULT_MAX_SIZE)
    if name == "side_width":
        return isinstance(value, (int, float)) and not isinstance(value, bool) and 100 <= value <= DEFAULT_MAX_SIZE
    if name == "drag_max_error":
        return isinstance(value, (int, float)) and not isinstance(value, bool) and 0 <= value <= MAX_DRAG_ERROR
    return isinstance(value, bool)


def settings_from_dict(data) -> Settings:
    """Settings from parsed JSON, keeping defaults for anything unusable."""
    default = Settings()
    if not isinstance(data, dict):
        return default
    values = {}
    for f in fields(Settings):
        value = data.get(f.name, getattr(default, f.name))
        if f.name in data and _valid(f.name, value):
            if f.name == "recent":
                value = [p for p in value if p and "\0" not in p][:MAX_RECENT]
            values[f.name] = (tuple(value) if isinstance(value, list)
                              else float(value) if f.name in ("side_width", "drag_max_error") else value)
    return replace(default, **values)


def load_settings(path: Path) -> Settings:
    """The saved settings, or the defaults (a corrupt file is set aside)."""
    return load_settings_reporting(path)[0]


def load_settings_reporting(path: Path) -> tuple[Settings, str | None]:
    """(the saved settings or the defaults, a message for the status line or
    None). Read through app.startup_files: invalid UTF-8, JSON nested too deep
    or not an object sets the file aside; an ill-typed entry alone falls back
    to its default."""
    settings, message = read_startup_file(path, "settings file", _read_settings)
    return settings or Settings(), message


def _read_settings(path: Path) -> Settings:
    data = read_json(path, regular_only=True)
    if not isinstance(data, dict):
        raise ValueError(f"expected a JSON object, got {type(data).__name__}")
    return settings_from_dict(data)


def save_settings(settings: Settings, path: Path) -> None:
    """Write atomically (OSError propagates: the caller reports it)."""
    ensure_parent(path)
    write_atomic(path, json.dumps(asdict(settings), indent=2) + "\n")
