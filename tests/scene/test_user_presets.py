"""The user's own presets (saved by the window into the config folder) resolve
by name everywhere: load_preset, scene files, --material, the window's list.
The rule: the user's folder is searched first, so a user preset named like a
shipped one is what that name means on the user's machine."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from app.api import load_scene
from app.cli import main
from app.scene import Material, SceneError, list_presets, load_preset, presets_dir, save_preset

SHINY_GOLD = Material((0.3, 0.2, 0.05), (0.8, 0.6, 0.2), (1.0, 0.9, 0.6), 300.0, "shiny_gold")
SMALL = {"image": {"width": 32, "height": 24}, "mesh": {"source": "builtin:icosphere:1"}}


@pytest.fixture
def config(tmp_path, monkeypatch):
    """A config folder of our own with shiny_gold saved where the window saves presets."""
    folder = tmp_path / "config"
    monkeypatch.setenv("XDG_CONFIG_HOME", str(folder))
    presets = folder / "lighting-explorer" / "presets"
    presets.mkdir(parents=True)
    save_preset(SHINY_GOLD, presets / "shiny_gold.json")
    return presets


def test_a_user_preset_loads_by_name(config):
    assert load_preset("shiny_gold") == SHINY_GOLD


def test_a_user_preset_resolves_in_a_scene_file(config, tmp_path):
    scene_file = tmp_path / "s.json"
    scene_file.write_text(json.dumps({**SMALL, "material": "shiny_gold"}))
    assert load_scene(scene_file).material == SHINY_GOLD


def test_user_preset_wins_over_shipped(config):
    """The users preset wins over a shipped one of the same name."""
    mine = Material((0.5, 0.5, 0.5), (0.1, 0.1, 0.1), (0.0, 0.0, 0.0), 2.0, "gold")
    save_preset(mine, config / "gold.json")
    assert load_preset("gold") == mine
    listed = dict(list_presets())
    assert listed["gold"] == config / "gold.json"
    assert listed["shiny_gold"] == config / "shiny_gold.json"
    assert listed["emerald"] == presets_dir() / "emerald.json"
    assert [name for name, _ in list_presets()].count("gold") == 1


def test_without_the_users_file_the_name_is_unknown(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "empty"))
    with pytest.raises(SceneError) as caught:
        load_preset("shiny_gold")
    assert caught.value.message == (f'no preset named "shiny_gold" in {tmp_path}/empty/lighting-explorer'
                                    "/presets or among the shipped presets")


def test_the_windows_preset_list_offers_the_users_presets(config):
    from app.ui.state.actions import preset_choices
    choices = dict(preset_choices())
    assert choices["shiny_gold"] == str(config / "shiny_gold.json")
    assert choices["gold"] == str(presets_dir() / "gold.json")


def test_material_flag_takes_a_user_preset(config, tmp_path, capsys):
    scene_file = tmp_path / "s.json"
    scene_file.write_text(json.dumps(SMALL))
    out = tmp_path / "o.png"
    code = main(["render", str(scene_file), "--out", str(out), "--material", "shiny_gold"])
    assert (code, capsys.readouterr().err) == (0, "")
    assert load_scene(out).material == SHINY_GOLD


def test_material_flag_names_the_flag_for_an_unknown_preset(config, tmp_path, capsys):
    scene_file = tmp_path / "s.json"
    scene_file.write_text(json.dumps(SMALL))
    out = tmp_path / "o.png"
    code = main(["render", str(scene_file), "--out", str(out), "--material", "shiny_gol"])
    err = capsys.readouterr().err
    assert code == 2 and not out.exists()
    assert err.count("\n") == 1 and "--material" in err and '"shiny_gol"' in err


def test_console_script_finds_a_user_preset_in_its_config_folder(config, tmp_path):
    """The command as a user types it, in a process whose only config is ours."""
    scene_file = tmp_path / "s.json"
    scene_file.write_text(json.dumps(SMALL))
    env = {**os.environ, "XDG_CONFIG_HOME": str(tmp_path / "config")}
    done = subprocess.run([sys.executable, "-m", "app.cli", "render", str(scene_file),
                           "--out", "shiny.png", "--material", "shiny_gold"],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    assert (done.returncode, done.stderr) == (0, "")
    image = np.asarray(Image.open(tmp_path / "shiny.png").convert("RGB"))
    assert image.shape == (24, 32, 3)
    assert load_scene(tmp_path / "shiny.png").material == SHINY_GOLD
