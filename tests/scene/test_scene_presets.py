"""Presets: every row of the classic materials table, exactly; lookup and saving."""
from __future__ import annotations

import csv
import json
from importlib import resources

import pytest

from app.scene import (Material, SceneError, list_presets, load_preset, preset_to_dict,
                       presets_dir, save_preset)

# The table ships inside the package (app/data/), like the presets made from it.
TABLE = resources.files("app") / "data" / "classic-materials.tsv"
PRESET_KEYS = {"format", "name", "ambient", "diffuse", "specular", "shininess"}


def table_rows() -> list[dict]:
    assert TABLE.is_file(), f"the materials table is expected at {TABLE}"
    lines = [line for line in TABLE.read_text(encoding="utf-8").splitlines()
             if line and not line.startswith("#")]
    return list(csv.DictReader(lines, delimiter="\t"))


def expected_material(row: dict) -> Material:
    def rgb(term: str) -> tuple[float, float, float]:
        return tuple(float(row[f"{term}_{c}"]) for c in "rgb")
    return Material(rgb("ambient"), rgb("diffuse"), rgb("specular"),
                    float(row["shininess_0_1"]) * 128, row["name"])


ROWS = table_rows()


def test_table_has_the_expected_rows():
    assert len(ROWS) == 29
    assert ROWS[0]["name"] == "emerald" and ROWS[-1]["name"] == "polished_silver"


@pytest.mark.parametrize("row", ROWS, ids=[r["name"] for r in ROWS])
def test_preset_matches_its_table_row_exactly(row):
    path = presets_dir() / f"{row['name']}.json"
    data = json.loads(path.read_text(encoding="utf-8"))
    assert set(data) == PRESET_KEYS
    assert data["format"] == 1
    assert load_preset(row["name"]) == expected_material(row)


def test_exponent_is_written_without_float_noise():
    assert json.loads((presets_dir() / "emerald.json").read_text())["shininess"] == 76.8
    assert '"shininess": 76.8\n' in (presets_dir() / "emerald.json").read_text()
    assert load_preset("pearl").shininess == 11.264


def test_no_presets_beyond_the_table():
    assert [name for name, _ in list_presets()] == sorted(r["name"] for r in ROWS)


def test_emerald_is_the_default_material():
    assert load_preset("emerald") == Material()


def test_list_presets_puts_extra_folders_before_the_shipped_ones(tmp_path):
    save_preset(Material(name="mine"), tmp_path / "mine.json")
    save_preset(Material(name="fake"), tmp_path / "emerald.json")
    listed = dict(list_presets([tmp_path, tmp_path / "missing"]))
    assert listed["mine"] == tmp_path / "mine.json"
    assert listed["emerald"] == tmp_path / "emerald.json"  # the same rule as the user's folder
    assert listed["gold"] == presets_dir() / "gold.json"
    assert len(listed) == len(ROWS) + 1


def test_shipped_presets_are_the_top_level_folder_in_a_checkout():
    """presets/ beside app/ is the one copy (the wheel maps it to app/presets,
    which .ci/check_wheel_renders.py checks from an installed wheel)."""
    from pathlib import Path
    from repo_paths import ROOT as root
    assert Path(str(presets_dir())) == root / "presets"
    assert (root / "presets" / "gold.json").is_file() and not (root / "app" / "presets").exists()


def test_load_preset_by_path(tmp_path):
    mine = Material((0.1, 0.2, 0.3), (0.4, 0.5, 0.6), (0.7, 0.8, 0.9), 3.5, "Mine")
    save_preset(mine, tmp_path / "mine.json")
    assert load_preset(tmp_path / "mine.json") == mine
    assert load_preset(str(tmp_path / "mine.json")) == mine


def test_preset_without_name_is_named_by_its_file(tmp_path):
    save_preset(Material(name=None), tmp_path / "plain.json")
    assert "name" not in json.loads((tmp_path / "plain.json").read_text())
    assert load_preset(tmp_path / "plain.json").name == "plain"


def test_unknown_preset_name():
    with pytest.raises(SceneError) as caught:
        load_preset("unobtainium")
    assert "unobtainium" in caught.value.message


@pytest.mark.parametrize("text, path", [
    ('{"ambient": [0,0,0], "diffuse": [0,0,0], "specular": [0,0,0], "shininess": 1, "source": "x"}',
     "source"),
    ('{"format": 2, "ambient": [0,0,0], "diffuse": [0,0,0], "specular": [0,0,0], "shininess": 1}',
     "format"),
    ('{"ambient": [0,0,0], "diffuse": [0,0,0], "shininess": 1}', "specular"),
    ('{"ambient": [0,0,0], "diffuse": [0,0,0], "specular": [0,0,1.01], "shininess": 1}',
     "specular[2]"),
])
def test_bad_preset_file(tmp_path, text, path):
    file = tmp_path / "bad.json"
    file.write_text(text)
    with pytest.raises(SceneError) as caught:
        load_preset(file)
    assert (caught.value.source, caught.value.path) == (str(file), path)


def test_preset_dict_form():
    assert preset_to_dict(Material()) == {
        "format": 1, "name": "emerald", "ambient": [0.0215, 0.1745, 0.0215],
        "diffuse": [0.07568, 0.61424, 0.07568], "specular": [0.633, 0.727811, 0.633],
        "shininess": 76.8}


def test_invalid_material_is_not_saved(tmp_path):
    with pytest.raises(SceneError) as caught:
        save_preset(Material(shininess=-1.0), tmp_path / "m.json")
    assert caught.value.path == "shininess"
    assert list(tmp_path.iterdir()) == []
