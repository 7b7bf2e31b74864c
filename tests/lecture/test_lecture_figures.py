"""`lighting-explorer figures` and `render --terms` as a user runs them: the
lecture's figures, each equal to `render` of the scene it embeds, showing what
the lecture says it shows; bad input refused with one line, nothing written."""
from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from app.api import load_scene
from app.cli import main
from app.lecture.gallery import FIGURE_NAMES, figure_scene
from app.model.lighting import TERMS
from app.render.headless import HeadlessRenderer
from app.render.terms import pane_of

EXPECTED = ["alpha-10.png", "alpha-100.png", "alpha-3.png", "emerald.png", "figures.md", "gouraud.png",
            "phong.png", "terms.png"]


@pytest.fixture(scope="module")
def figures_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("figs") / "figures"
    assert main(["figures", "--out", str(out)]) == 0
    return out


def pixels(path):
    return np.asarray(Image.open(path).convert("RGB"))


def specular_pane(scene):
    """The scene's specular term alone, float, the background black."""
    scene = scene.with_(background=(0.0, 0.0, 0.0))
    with HeadlessRenderer(scene.image.width, scene.image.height, float_target=True) as r:
        return r.render(scene, "specular")[..., 0]


def test_figures_writes_every_file(figures_dir):
    assert sorted(p.name for p in figures_dir.iterdir()) == EXPECTED
    text = (figures_dir / "figures.md").read_text(encoding="utf-8")
    for name in FIGURE_NAMES:
        assert f"![{name}]({name}.png)" in text


@pytest.mark.parametrize("name", FIGURE_NAMES)
def test_each_figure_is_render_of_its_embedded_scene(figures_dir, name):
    png = figures_dir / f"{name}.png"
    scene = load_scene(png)
    assert scene == figure_scene(name)
    with HeadlessRenderer(scene.image.width, scene.image.height) as r:
        if name == "terms":
            again = np.concatenate([r.render(scene, t) for t in TERMS], axis=1)
        else:
            again = r.render(scene)
    assert np.array_equal(pixels(png), again)


def test_render_of_a_figure_png_draws_it_again(figures_dir, tmp_path, capsys):
    out = tmp_path / "again.png"
    assert main(["render", str(figures_dir / "alpha-10.png"), "--out", str(out)]) == 0
    assert np.array_equal(pixels(out), pixels(figures_dir / "alpha-10.png"))
    terms = tmp_path / "terms.png"
    assert main(["render", str(figures_dir / "terms.png"), "--terms", "--out", str(terms)]) == 0
    assert np.array_equal(pixels(terms), pixels(figures_dir / "terms.png"))


def test_alpha_figures_share_sphere_and_light_and_narrow(figures_dir):
    scenes = [load_scene(figures_dir / f"alpha-{a}.png") for a in (3, 10, 100)]
    assert [s.material.shininess for s in scenes] == [3.0, 10.0, 100.0]
    assert all(s.with_(material=scenes[0].material) == scenes[0] for s in scenes)
    # pixels where the highlight is above half its peak: fewer as α grows
    areas = [int((spec > 0.5 * spec.max()).sum()) for spec in map(specular_pane, scenes)]
    assert areas[0] > 2 * areas[1] > 4 * areas[2] > 0, areas


def test_gouraud_figure_misses_the_highlight_phong_has(figures_dir):
    gouraud, phong = (load_scene(figures_dir / f"{m}.png") for m in ("gouraud", "phong"))
    assert gouraud.with_(shading="phong") == phong
    g, p = specular_pane(gouraud).max(), specular_pane(phong).max()
    ks_ls = phong.material.specular[0] * phong.lights[0].specular[0]
    assert p > 0.9 * ks_ls and g < 0.2 * p, (g, p)


def test_terms_figure_adds_up(figures_dir):
    strip = pixels(figures_dir / "terms.png").astype(int)
    scene = load_scene(figures_dir / "terms.png")
    assert strip.shape == (scene.image.height, 4 * scene.image.width, 3)
    added = sum(pane_of(strip, t) for t in TERMS[:3])
    assert np.abs(added - pane_of(strip, "sum")).max() <= 2   # black background, no clamping: 3 roundings
    assert pane_of(strip, "sum").max() < 255


def test_emerald_figure_is_the_lectures_emerald(figures_dir):
    m = load_scene(figures_dir / "emerald.png").material
    assert (m.ambient, m.diffuse, m.specular, m.shininess) == (
        (0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 0.6 * 128)


def test_figures_refuses_a_file_in_the_folders_place(tmp_path, capsys):
    out = tmp_path / "taken"
    out.write_text("mine")
    assert main(["figures", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(out) in err and "not a folder" in err
    assert out.read_text() == "mine" and sorted(p.name for p in tmp_path.iterdir()) == ["taken"]


@pytest.mark.parametrize("argv", [[], ["--out", ""], ["--out", "x", "--size", "3x3"]])
def test_figures_refuses_a_bad_command_line(tmp_path, capsys, monkeypatch, argv):
    monkeypatch.chdir(tmp_path)
    assert main(["figures", *argv]) == 2
    assert capsys.readouterr().err.count("\n") == 1
    assert list(tmp_path.iterdir()) == []


def test_render_terms_writes_four_panes(tmp_path, capsys):
    scene_file = tmp_path / "s.json"
    scene_file.write_text(json.dumps({"image": {"width": 40, "height": 30}, "mesh": {"source": "builtin:icosphere:2"},
                                      "lighting": {"ambient_attenuated": True}}))
    out = tmp_path / "t.png"
    assert main(["render", str(scene_file), "--terms", "--shading", "gouraud", "--out", str(out)]) == 0
    strip = pixels(out)
    assert strip.shape == (30, 160, 3)
    scene = load_scene(out)
    assert scene.shading == "gouraud" and scene.lighting.ambient_attenuated
    with HeadlessRenderer(40, 30) as r:
        for term in TERMS:
            assert np.array_equal(pane_of(strip, term), r.render(scene, term)), term


def test_render_terms_refuses_a_bad_scene(tmp_path, capsys):
    bad, out = tmp_path / "bad.json", tmp_path / "t.png"
    bad.write_text('{"lights": [{"cutoff_deg": 95}]}')
    assert main(["render", str(bad), "--terms", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "lights[0].cutoff_deg" in err
    assert not out.exists()
