""""Correct | this mistake" and "lecture | this option" in the compare and error
views: the pairs of scenes (each differs in that one thing), the View panel's
rows that pick them, the labels over the view, the panes and the wipe drawn
by AnalysisView (each side is the renderer's picture of its scene), the error
view's numbers (those of the two pictures); and the probe panel's new terms
(H, N·H, edge factor, emission, global ambient, after sRGB, dithered)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.accuracy.error_stats import error_stats
from app.mesh.load import load_mesh
from app.model.output import bayer_matrix, srgb_encode
from app.model.probe import probe_pixel
from app.scene.lighting import switch_to_lecture, switch_to_opengl1
from app.scene.mistakes import MISTAKE_TITLES
from app.scene.model import LECTURE, OPENGL1, Camera, Light, Lighting, Material, MeshSpec, Scene, Transform
from app.ui.analysis.contrast import (MISTAKE, OPTION, OPTIONS, SHADING, contrast_note, mistake_pair,
                                      option_pair)
from app.ui.analysis.contrast_rows import side_labels
from app.ui.analysis.draw import AnalysisView, pane_scene
from app.ui.analysis.labels import view_overlay
from app.ui.analysis.probe_panel import probe_panel
from app.ui.state.analysis import COMPARE, ERROR, WIPE, ProbeTarget
from app.ui.analysis.view_rows import view_mode_rows
from app.ui.files.settings import Settings
from app.ui.view.panes import view_panes
from app.ui.layout import Layout
from analysis_support import ScriptedAnalysisWidgets, analysis_state, analysis_views
from test_analysis_probe import numbers, rows_per_light

LAYOUT = Layout(640.0, 360.0, 20.0, 22.0, side_width=190.0)
# A coarse sphere stretched along x (model_view_normals shows there) and a shiny material.
SCENE = Scene(mesh=MeshSpec("builtin:icosphere:1"), lights=(Light(position=(1.5, 1.0, 2.5)),),
              material=Material((0.05, 0.05, 0.1), (0.3, 0.5, 0.8), (1.0, 1.0, 1.0), 40.0, None),
              transform=Transform(scale=(1.6, 0.7, 0.9)))
CLEAR = (0.16, 0.16, 0.17)


# -- the pairs ---------------------------------------------------------------

def test_mistake_pair_is_no_mistakes_against_only_this_one():
    scene = SCENE.with_(lighting=Lighting(specular="blinn", mistakes=("no_renormalize", "specular_everywhere")))
    correct, mistaken = mistake_pair(scene, "model_view_normals")
    assert correct.lighting == Lighting(specular="blinn")
    assert mistaken.lighting == Lighting(specular="blinn", mistakes=("model_view_normals",))
    assert correct.with_(lighting=scene.lighting) == scene == mistaken.with_(lighting=scene.lighting)


@pytest.mark.parametrize("name, key, on", [("specular", "specular", "blinn"), ("viewer", "viewer", "infinite"),
                                           ("ambient_attenuated", "ambient_attenuated", True),
                                           ("global_ambient", "global_ambient", (0.2, 0.2, 0.2)),
                                           ("output", "output", "srgb"), ("dither", "dither", True)])
def test_option_pair_is_the_lectures_value_against_the_option_on(name, key, on):
    lecture, with_option = option_pair(SCENE, name)
    assert lecture == SCENE
    assert with_option == SCENE.with_(lighting=replace(LECTURE, **{key: on}))


def test_option_pair_keeps_scene_values():
    """Option pair keeps the scenes own value and the other options."""
    scene = SCENE.with_(lighting=Lighting(global_ambient=(0.5, 0.1, 0.0), output="srgb"))
    lecture, on = option_pair(scene, "global_ambient")
    assert lecture.lighting == Lighting(output="srgb") and on == scene
    lecture, on = option_pair(scene, "specular")
    assert lecture == scene and on.lighting == replace(scene.lighting, specular="blinn")
    assert option_pair(scene, "opengl1") == (switch_to_lecture(scene)[0], switch_to_opengl1(scene)[0])
    assert option_pair(scene, "opengl1")[1].lighting == replace(OPENGL1, output="srgb")


def test_emission_and_edge_pairs():
    """Emission and soft edge pairs use the scenes values or say there are none."""
    glowing = SCENE.with_(material=replace(SCENE.material, emission=(0.3, 0.1, 0.0)))
    dark, lit = option_pair(glowing, "emission")
    assert dark.material.emission == (0.0, 0.0, 0.0) and lit == glowing
    assert contrast_note(glowing, OPTION, "", "emission") is None
    assert "no emission" in contrast_note(SCENE, OPTION, "", "emission")
    soft = SCENE.with_(lights=(Light(type="spot", cutoff_deg=20.0, edge_deg=8.0), Light()))
    hard, edged = option_pair(soft, "soft_edge")
    assert [l.edge_deg for l in hard.lights] == [0.0, 0.0] and edged == soft
    assert contrast_note(soft, OPTION, "", "soft_edge") is None
    assert "soft edge" in contrast_note(SCENE, OPTION, "", "soft_edge")


@pytest.mark.parametrize("name", OPTIONS)
def test_every_option_pair_differs(name):
    """Every option pair differs where the scene has a value for it."""
    scene = SCENE.with_(material=replace(SCENE.material, emission=(0.1, 0.0, 0.0)),
                        lights=(Light(type="spot", cutoff_deg=30.0, edge_deg=5.0),))
    lecture, on = option_pair(scene, name)
    assert lecture != on and contrast_note(scene, OPTION, "", name) is None
    assert lecture.mesh == on.mesh and lecture.camera == on.camera and lecture.shading == on.shading


def test_a_mistake_outside_its_modes_says_both_sides_are_equal():
    assert contrast_note(SCENE.with_(shading="gouraud"), MISTAKE, "no_renormalize", "").startswith(
        "Ignored in Gouraud shading")
    assert contrast_note(SCENE.with_(shading="phong"), MISTAKE, "no_renormalize", "") is None
    assert contrast_note(SCENE, SHADING, "no_renormalize", "specular") is None


# -- the View panel's rows and the labels --------------------------------------

def test_compare_rows_pick_a_mistake_and_an_option():
    state = analysis_state(SCENE, view_mode=COMPARE)
    ui = ScriptedAnalysisWidgets({"Compare": "Correct | this mistake", "Mistake": MISTAKE_TITLES["no_renormalize"]})
    picked = view_mode_rows(state, ui)
    assert (picked.analysis.contrast, picked.analysis.contrast_mistake) == (MISTAKE, "no_renormalize")
    ui = ScriptedAnalysisWidgets({"Compare": "Lecture | this option", "Option": "sRGB output"})
    option = view_mode_rows(picked, ui)
    assert (option.analysis.contrast, option.analysis.contrast_option) == (OPTION, "output")
    untouched = view_mode_rows(option, ScriptedAnalysisWidgets())
    assert untouched == option
    ui = ScriptedAnalysisWidgets({"Compare as": "Wipe"})
    wipe = view_mode_rows(option, ui)
    assert wipe.analysis.compare_layout == WIPE
    assert "Left of divider" not in ui.seen and "Compare as" in ui.seen   # a pair's sides are fixed


def test_error_rows_measure_the_pair_and_say_which():
    state = analysis_state(SCENE.with_(shading="gouraud"), view_mode=ERROR)
    ui = ScriptedAnalysisWidgets({"Measure": "Correct | this mistake", "Mistake": MISTAKE_TITLES["no_renormalize"]})
    picked = view_mode_rows(state, ui)
    assert picked.analysis.contrast == MISTAKE
    shown = [e[1] for e in ui.seen if isinstance(e, tuple) and e[0] == "text"]
    assert "|Normal not renormalised - Correct|, largest channel" in shown
    assert any(t.startswith("Ignored in Gouraud shading") for t in shown)     # no_renormalize is Phong's
    labels = ScriptedAnalysisWidgets()
    view_overlay(picked, labels, LAYOUT)
    assert labels.labels[0][2] == "Error: |Normal not renormalised - Correct|"


def test_compare_labels_name_each_side():
    state = analysis_state(SCENE, view_mode=COMPARE, contrast=OPTION, contrast_option="viewer")
    ui = ScriptedAnalysisWidgets()
    view_overlay(state, ui, LAYOUT)
    texts = [text for _, _, text in ui.labels]
    assert texts[:2] == ["Lecture", "Infinite viewer"]
    assert texts[2].startswith("all 2 panes, one frame: ")   # timed together, as the frame
    assert len(view_panes(LAYOUT, state.analysis)) == 2


# -- drawn by AnalysisView ----------------------------------------------------

@pytest.fixture(scope="module")
def views(gl_context):
    with analysis_views(gl_context, CLEAR, 640, 360) as made:
        yield made


def draw(views, state):
    analysis, screen = views
    state = state.with_(settings=Settings(show_light=False, screenshot_dir="/tmp"))
    screen.framebuffer.clear(1.0, 0.0, 1.0, 1.0)
    state = analysis.draw(state, screen.framebuffer, LAYOUT)
    return state, screen.read()


def region(image: np.ndarray, viewport) -> np.ndarray:
    x, y, w, h = viewport
    top = image.shape[0] - y - h
    return image[top:top + h, x:x + w].astype(int)


@pytest.mark.parametrize("mistake", ["model_view_normals", "no_renormalize"])
def test_compare_panes_are_correct_and_the_mistake(views, pool, mistake):
    scene = SCENE.with_(shading="phong")
    state, image = draw(views, analysis_state(scene, view_mode=COMPARE, contrast=MISTAKE, contrast_mistake=mistake))
    panes = view_panes(LAYOUT, state.analysis)
    pictures = [region(image, p.viewport) for p in panes]
    for picture, pane, expected_scene in zip(pictures, panes, mistake_pair(scene, mistake)):
        # each pane framed for its own aspect (half the view is narrow: the camera steps back)
        expected = pool.render(pane_scene(expected_scene, pane, LAYOUT.viewport()[2:]), *pane.size, float_target=False)
        assert np.abs(picture - expected).max() <= 2, f"side {pane.side}"
    assert np.abs(pictures[0] - pictures[1]).max() > 20, "the mistake should change the picture"
    assert side_labels(scene, state.analysis) == ("Correct", MISTAKE_TITLES[mistake])


def test_wipe_between_lecture_and_an_option(views, pool):
    state = analysis_state(SCENE, view_mode=COMPARE, compare_layout=WIPE, contrast=OPTION,
                           contrast_option="specular", wipe_split=0.5)
    _, image = draw(views, state)
    viewport = LAYOUT.viewport()
    shown, split = region(image, viewport), round(0.5 * viewport[2])
    lecture, blinn = (pool.render(s, *viewport[2:], float_target=False) for s in option_pair(SCENE, "specular"))
    assert np.abs(shown[:, :split - 1] - lecture[:, :split - 1]).max() <= 2
    assert np.abs(shown[:, split + 1:] - blinn[:, split + 1:]).max() <= 2


def test_error_view_measures_the_mistake(views):
    """Error view measures the mistake against the correct picture."""
    analysis, _ = views
    scene = SCENE.with_(shading="gouraud")
    state, _ = draw(views, analysis_state(scene, view_mode=ERROR, contrast=MISTAKE,
                                          contrast_mistake="model_view_normals"))
    current, reference, covered = analysis.error_map.pictures()
    assert state.analysis.error == error_stats(current, reference, covered)
    assert state.analysis.error.max_level > 10
    size = LAYOUT.viewport()[2:]
    correct, mistaken = mistake_pair(scene, "model_view_normals")
    assert analysis.error_map.measured[:3] == (mistaken, correct, size)   # |mistake - correct|, not |Gouraud - Phong|
    count = analysis.error_map.update_count
    ignored, _ = draw(views, state.with_(analysis=state.analysis.with_(contrast_mistake="no_renormalize")))
    assert ignored.analysis.error.max_level == 0 and analysis.error_map.update_count == count + 1


def test_probe_in_a_contrast_pane_probes_that_panes_scene(views):
    panes = view_panes(LAYOUT, analysis_state(SCENE, view_mode=COMPARE, contrast=OPTION).analysis)
    size = panes[1].size
    at = ProbeTarget(1, (size[0] // 2, size[1] // 2), size)
    state, _ = draw(views, analysis_state(SCENE, view_mode=COMPARE, contrast=OPTION, contrast_option="specular",
                                          probe_at=at))
    assert state.analysis.probed.lighting.specular == "blinn"
    ui = ScriptedAnalysisWidgets()
    probe_panel(state, ui)
    assert "N·H" in rows_per_light(ui)[0] and "R·V" not in rows_per_light(ui)[0]


def test_probe_in_a_contrast_wipe_probes_the_side_of_the_divider(views):
    size = LAYOUT.viewport()[2:]
    for x, specular in ((size[0] // 2 - 30, "phong"), (size[0] // 2 + 30, "blinn")):
        at = ProbeTarget(0, (x, size[1] // 2), size)
        state, _ = draw(views, analysis_state(SCENE, view_mode=COMPARE, compare_layout=WIPE, contrast=OPTION,
                                              contrast_option="specular", wipe_split=0.5, probe_at=at))
        assert state.analysis.probe is not None and state.analysis.probed.lighting.specular == specular
        assert state.scene == SCENE                                  # the scene itself is left as it was
    single, _ = draw(views, state.with_(analysis=state.analysis.with_(view_mode="single")))
    assert single.analysis.probed is None and single.analysis.probe is not None


# -- the probe panel's new terms ------------------------------------------------

PROBE_SCENE = Scene(mesh=MeshSpec("builtin:plane"), camera=Camera(eye=(0.0, 1.5, 2.0)),
                    lights=(Light(type="spot", position=(0.0, 1.2, 0.4), direction=(0.0, -1.0, -0.2),
                                  cutoff_deg=30.0, edge_deg=15.0, ambient=(0.1, 0.1, 0.1)),),
                    material=Material((0.2, 0.2, 0.2), (0.5, 0.5, 0.5), (0.8, 0.8, 0.8), 20.0, None,
                                      emission=(0.05, 0.02, 0.0)),
                    lighting=Lighting(specular="blinn", global_ambient=(0.3, 0.3, 0.3), output="srgb", dither=True))


def test_probe_panel_shows_the_options_terms():
    mesh = load_mesh(PROBE_SCENE.mesh.source, PROBE_SCENE.mesh.normalize, PROBE_SCENE.mesh.crease_angle_deg)
    size, pixel = (80, 60), (28, 20)
    probe = probe_pixel(PROBE_SCENE, mesh, *size, *pixel)
    assert probe is not None
    state = analysis_state(PROBE_SCENE, probe_at=ProbeTarget(0, pixel, size), probe=probe)
    ui = ScriptedAnalysisWidgets()
    assert probe_panel(state, ui) == state
    light = rows_per_light(ui)[0]
    assert np.allclose(numbers(light["H"]), probe.lights[0].H, atol=5e-5)
    assert np.allclose(numbers(light["N·H"]), probe.lights[0].terms["n_dot_h"], atol=5e-5)
    edge = float(numbers(light["edge factor"])[0])
    assert 0.0 < edge < 1.0 and edge == pytest.approx(probe.lights[0].terms["edge"], abs=5e-5)
    assert "R·V" not in light and "R" not in light
    rows = dict(ui.key_rows())
    assert np.allclose(numbers(rows["emission"]), (0.05, 0.02, 0.0), atol=5e-5)
    assert np.allclose(numbers(rows["ka×global ambient"]), (0.06, 0.06, 0.06), atol=5e-5)
    assert np.allclose(numbers(rows["after sRGB"]), srgb_encode(probe.colour), atol=5e-5)
    offset = (bayer_matrix(8)[pixel[1] % 8, pixel[0] % 8] + 0.5) / 64.0
    expected = np.minimum(255, np.floor(255.0 * srgb_encode(probe.colour) + offset)).astype(int)
    assert rows["8-bit (dithered)"] == "(" + ", ".join(str(v) for v in expected) + ")"


@pytest.mark.parametrize("shading, said", [("phong", True), ("gouraud", True), ("flat", False)])
def test_probe_panel_says_which_mistakes_its_numbers_leave_out(shading, said):
    mesh = load_mesh(PROBE_SCENE.mesh.source, PROBE_SCENE.mesh.normalize, PROBE_SCENE.mesh.crease_angle_deg)
    scene = PROBE_SCENE.with_(shading=shading, lighting=Lighting(mistakes=("affine_interpolation",)))
    probe = probe_pixel(scene, mesh, 80, 60, 37, 29)
    ui = ScriptedAnalysisWidgets()
    probe_panel(analysis_state(scene, probe_at=ProbeTarget(0, (37, 29), (80, 60)), probe=probe), ui)
    note = "The probe evaluates one point, so these numbers leave out affine interpolation."
    assert (note in [e[1] for e in ui.seen if isinstance(e, tuple) and e[0] == "text"]) == said


def test_probe_panel_shows_lecture_rows_only():
    """Probe panel without options shows the lectures rows only."""
    mesh = load_mesh(PROBE_SCENE.mesh.source, PROBE_SCENE.mesh.normalize, PROBE_SCENE.mesh.crease_angle_deg)
    plain = PROBE_SCENE.with_(lighting=Lighting(), material=replace(PROBE_SCENE.material, emission=(0.0, 0.0, 0.0)),
                              lights=(replace(PROBE_SCENE.lights[0], edge_deg=0.0),))
    probe = probe_pixel(plain, mesh, 80, 60, 37, 29)
    ui = ScriptedAnalysisWidgets()
    probe_panel(analysis_state(plain, probe_at=ProbeTarget(0, (37, 29), (80, 60)), probe=probe), ui)
    light, rows = rows_per_light(ui)[0], dict(ui.key_rows())
    assert "R·V" in light and "N·H" not in light and "edge factor" not in light
    assert not {"emission", "ka×global ambient", "after sRGB", "8-bit (dithered)"} & set(rows)
    assert rows["8-bit"] == "(" + ", ".join(str(int(round(255 * c))) for c in probe.colour) + ")"
