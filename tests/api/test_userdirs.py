"""The user's folders on Linux, decided by platformdirs from the XDG variables,
and the earlier XDG config folder still found where the standard one differs."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

from app import userdirs

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="these are the Linux (XDG) places")


@pytest.fixture
def home(tmp_path, monkeypatch):
    monkeypatch.setenv("HOME", str(tmp_path))
    for name in ("XDG_CONFIG_HOME", "XDG_PICTURES_DIR"):
        monkeypatch.delenv(name, raising=False)
    return tmp_path


def test_config_folder_defaults_to_dot_config(home):
    assert userdirs.config_dir() == home / ".config" / "lighting-explorer"
    assert userdirs.session_path() == home / ".config" / "lighting-explorer" / "session.json"
    assert userdirs.settings_path() == home / ".config" / "lighting-explorer" / "settings.json"
    assert userdirs.user_presets_dir() == home / ".config" / "lighting-explorer" / "presets"


def test_xdg_config_home_moves_the_config_folder(home, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(home / "elsewhere"))
    assert userdirs.config_dir() == home / "elsewhere" / "lighting-explorer"


def test_a_relative_xdg_config_home_is_ignored(home, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", "relative/folder")
    assert userdirs.config_dir() == home / ".config" / "lighting-explorer"


def test_pictures_folder_from_xdg_pictures_dir(home, monkeypatch):
    monkeypatch.setenv("XDG_PICTURES_DIR", str(home / "Bilder"))
    assert userdirs.default_screenshots_dir() == home / "Bilder" / "lighting-explorer"


def test_pictures_folder_from_user_dirs_file(home):
    # What xdg-user-dirs-update writes on a desktop whose language is German.
    (home / ".config").mkdir()
    (home / ".config" / "user-dirs.dirs").write_text('XDG_PICTURES_DIR="$HOME/Bilder"\n')
    assert userdirs.default_screenshots_dir() == home / "Bilder" / "lighting-explorer"


def test_pictures_folder_defaults_to_home_pictures(home):
    assert userdirs.default_screenshots_dir() == home / "Pictures" / "lighting-explorer"


def test_nothing_is_created_by_asking(home):
    userdirs.config_dir(), userdirs.default_screenshots_dir(), userdirs.user_presets_dir()
    assert list(home.iterdir()) == []


def standard_elsewhere(monkeypatch, folder: Path) -> None:
    """platformdirs answering as on macOS, where the standard folder is not the XDG one."""
    monkeypatch.setattr(userdirs.platformdirs, "user_config_dir", lambda *a, **k: str(folder))


def test_a_session_in_the_earlier_xdg_folder_is_still_found(home, monkeypatch):
    earlier = home / ".config" / "lighting-explorer"
    earlier.mkdir(parents=True)
    (earlier / "session.json").write_text("{}")
    standard_elsewhere(monkeypatch, home / "Library" / "Application Support" / "lighting-explorer")
    assert userdirs.session_path() == earlier / "session.json"


def test_the_standard_folder_is_used_once_it_exists(home, monkeypatch):
    (home / ".config" / "lighting-explorer").mkdir(parents=True)
    standard = home / "Library" / "Application Support" / "lighting-explorer"
    standard.mkdir(parents=True)
    standard_elsewhere(monkeypatch, standard)
    assert userdirs.config_dir() == standard


def test_a_first_start_uses_the_standard_folder(home, monkeypatch):
    standard = home / "Library" / "Application Support" / "lighting-explorer"
    standard_elsewhere(monkeypatch, standard)
    assert userdirs.config_dir() == standard
