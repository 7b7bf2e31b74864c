"""The Model panel and the option editors in Material and Lights, as
functions (scripted widgets, no window, no GL): each option edits the scene's
`lighting` key, the α conversion is offered after a specular switch and
applied only on a click, the one-click switches give the scene and the note
of app.scene.lighting, the mistakes' checklist greys those that cannot act in
the shading mode, and the mistakes' sentences are the docs' own."""
from __future__ import annotations

import re
from dataclasses import replace

import pytest

from app.scene.lighting import switch_to_lecture, switch_to_opengl1
from app.scene.mistakes import MISTAKE_TITLES, MISTAKE_WRONGS, ignored_text
from app.scene.model import MISTAKES, OPENGL1, Light, Lighting, Material, Scene
from app.ui.panels.lights import light_panel
from app.ui.panels.material import material_panel
from app.ui.panels.model import model_panel
from app.ui.state.highlight import HighlightOffer
from app.ui.state.ui_state import UiState
from ui_support import ScriptedWidgets, Track
from repo_paths import ROOT

DOCS = ROOT / "docs" / "lighting-model.md"
BLINN, PHONG = "Blinn (N·H)", "Phong (R·V)"


def state_with(**scene_changes) -> UiState:
    return UiState(scene=Scene().with_(**scene_changes))


def edit(panel, state, edits=None, clicks=()):
    ui = ScriptedWidgets(edits, clicks)
    return panel(state, ui), ui


def mistake_label(name: str) -> str:
    return f"{MISTAKE_TITLES[name]}##mistake.{name}"


def texts(ui) -> list[str]:
    return [entry[1] for entry in ui.seen if isinstance(entry, tuple) and entry[0] == "text"]


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_untouched_model_panel_changes_nothing(shading):
    state = state_with(shading=shading, lighting=Lighting(mistakes=("no_renormalize", "specular_everywhere")))
    new, ui = edit(model_panel, state)
    assert new == state
    assert "OpenGL 1.x" in ui.seen and "Lecture" in ui.seen


def test_blinn_switch_offers_four_alpha():
    """Blinn switch offers four alpha and never applies it silently."""
    state = state_with(material=Material(shininess=50.0, name="x"))
    blinn, ui = edit(model_panel, state, {"Specular": BLINN})
    assert blinn.scene.lighting.specular == "blinn"
    assert blinn.scene.material.shininess == 50.0                  # not changed by the switch
    assert blinn.highlight_offer == HighlightOffer("blinn", 50.0, 200.0)
    assert "Match the highlight: α 50 to 200" in ui.seen           # offered in the same frame
    shown, ui = edit(model_panel, blinn)
    assert shown == blinn and "Match the highlight: α 50 to 200" in ui.seen   # it stays until answered
    matched, _ = edit(model_panel, blinn, clicks={"Match the highlight: α 50 to 200"})
    assert matched.scene.material.shininess == 200.0 and matched.scene.material.name is None
    assert matched.highlight_offer is None
    assert "200" in matched.status.text and "50" in matched.status.text
    back, ui = edit(model_panel, matched, {"Specular": PHONG})
    assert back.highlight_offer == HighlightOffer("phong", 200.0, 50.0)   # α/4 going back
    kept, ui = edit(model_panel, back, clicks={"Keep α"})
    assert kept.highlight_offer is None and kept.scene.material.shininess == 200.0


def test_blinn_offer_lapses():
    """The offer lapses when alpha or the model changes otherwise."""
    blinn, _ = edit(model_panel, state_with(), {"Specular": BLINN})
    moved = blinn.with_(scene=blinn.scene.with_(material=replace(blinn.scene.material, shininess=10.0)))
    lapsed, ui = edit(model_panel, moved)
    assert lapsed.highlight_offer is None
    assert not any(isinstance(s, str) and s.startswith("Match the highlight") for s in ui.seen)
    zero, _ = edit(model_panel, state_with(material=Material(shininess=0.0)), {"Specular": BLINN})
    assert zero.highlight_offer is None                            # α = 0 has no lobe to match


def test_opengl1_and_lecture_buttons_say_what_they_changed():
    scene = Scene().with_(lighting=Lighting(output="srgb", mistakes=("no_renormalize",)),
                          lights=(Light(), Light(ambient=(0.0, 0.0, 0.0)), Light(ambient=(0.1, 0.0, 0.0))))
    state = UiState(scene=scene)
    opengl1, _ = edit(model_panel, state, clicks={"OpenGL 1.x"})
    expected, note = switch_to_opengl1(scene)
    assert opengl1.scene == expected and opengl1.status.text == note.removesuffix(".") + "; Lecture gives them back."
    assert opengl1.scene.lighting == replace(OPENGL1, output="srgb")
    assert [l.ambient for l in opengl1.scene.lights] == [(0.0, 0.0, 0.0)] * 3
    assert "lights[0], lights[2]" in opengl1.status.text and "set to 0" in opengl1.status.text
    lecture, _ = edit(model_panel, opengl1, clicks={"Lecture"})
    # The La values OpenGL 1.x took come back (light 2 had none), and the note says which.
    assert lecture.scene == switch_to_lecture(opengl1.scene)[0].with_(lights=scene.lights)
    assert lecture.scene.lighting == Lighting(output="srgb")
    assert lecture.status.text == ("Lighting set to the lecture's model; ambient La given back (as before "
                                   "OpenGL 1.x): lights[0] (0.2, 0.2, 0.2), lights[2] (0.1, 0, 0).")
    assert lecture.taken_ambients == ()
    # An La set by hand after the switch is the user's: Lecture leaves it.
    edited = opengl1.with_(scene=opengl1.scene.with_(lights=(replace(opengl1.scene.lights[0], ambient=(0.5,) * 3),
                                                             *opengl1.scene.lights[1:])))
    lecture, _ = edit(model_panel, edited, clicks={"Lecture"})
    assert [l.ambient for l in lecture.scene.lights] == [(0.5,) * 3, (0.0,) * 3, (0.1, 0.0, 0.0)]
    # Nothing taken (lights at 0 from the start): the lecture's own note, nothing given back.
    plain, _ = edit(model_panel, UiState(scene=expected), clicks={"Lecture"})
    assert (plain.scene, plain.status.text) == switch_to_lecture(expected)
    assert "ambient is 0" in plain.status.text


def test_each_option_edits_the_lighting_key():
    edits = {"Viewer": "infinite", "Ambient attenuated": True, "Output": "sRGB", "Dither (8x8 Bayer)": True,
             "Global ambient##lighting.global_ambient": (0.2, 0.3, 0.4)}
    new, _ = edit(model_panel, state_with(), edits)
    assert new.scene.lighting == Lighting(viewer="infinite", ambient_attenuated=True,
                                          global_ambient=(0.2, 0.3, 0.4), output="srgb", dither=True)
    assert new.scene.material == Scene().material and new.scene.lights == Scene().lights
    stronger, _ = edit(model_panel, new, {"strength##lighting.global_ambient": 0.8})
    assert stronger.scene.lighting.global_ambient == pytest.approx((0.4, 0.6, 0.8))


def test_mistakes_checklist_in_phong_with_a_sentence_each():
    new, ui = edit(model_panel, state_with(shading="phong"),
                   {mistake_label("no_renormalize"): True, mistake_label("affine_interpolation"): True})
    assert new.scene.lighting.mistakes == ("no_renormalize", "affine_interpolation")
    shown = texts(ui)
    for name in MISTAKES:
        assert MISTAKE_WRONGS[name] in shown
    assert not [e for e in ui.seen if isinstance(e, tuple) and e[0] == "disabled"]   # all act in Phong
    cleared, _ = edit(model_panel, new, {mistake_label("no_renormalize"): False})
    assert cleared.scene.lighting.mistakes == ("affine_interpolation",)


def test_mistakes_outside_modes_are_greyed():
    """Mistakes outside their modes are greyed with why and kept."""
    state = state_with(shading="flat", lighting=Lighting(mistakes=("no_renormalize",)))
    edits = {mistake_label("no_renormalize"): False, mistake_label("affine_interpolation"): True,
             mistake_label("specular_everywhere"): True}
    new, ui = edit(model_panel, state, edits)
    disabled = {e[1] for e in ui.seen if isinstance(e, tuple) and e[0] == "disabled"}
    assert disabled == {mistake_label(m) for m in ("lecture_interpolation", "no_renormalize",
                                                   "model_view_normals", "affine_interpolation")}
    # Only the box that can act took the click; the greyed one stays checked in the scene.
    assert new.scene.lighting.mistakes == ("no_renormalize", "specular_everywhere")
    shown = texts(ui)
    assert ignored_text("affine_interpolation", "flat") in shown
    assert "Ignored in flat shading: flat shading interpolates nothing" in ignored_text("affine_interpolation", "flat")
    gouraud, ui = edit(model_panel, state_with(shading="gouraud"))
    assert {e[1] for e in ui.seen if isinstance(e, tuple) and e[0] == "disabled"} == \
        {mistake_label("lecture_interpolation"), mistake_label("no_renormalize")}


def test_mistakes_sentences_are_the_docs_own():
    """docs/lighting-model.md's "What it gets wrong:" line of each mistake is its sentence here."""
    docs = DOCS.read_text()
    for name in MISTAKES:
        section = docs.split(f"### `{name}`")[1].split("###")[0]
        found = re.search(r"What it gets wrong: (.+?)(?:\n\n|$)", section, re.S)
        assert found, f"{name}: no 'What it gets wrong' line in the docs"
        first = " ".join(found.group(1).split())
        sentence = MISTAKE_WRONGS[name]
        assert (first[:1].upper() + first[1:]).startswith(sentence), name


def test_emission_in_the_material_panel():
    new, _ = edit(material_panel, UiState(scene=Scene()), {"Emission##material.emission": (0.5, 0.2, 0.0)})
    assert new.scene.material.emission == (0.5, 0.2, 0.0) and new.scene.material.name is None
    brighter, _ = edit(material_panel, new, {"strength##material.emission": 2.0})
    assert brighter.scene.material.emission == pytest.approx((2.0, 0.8, 0.0))   # may exceed 1


def spot_state(**light) -> UiState:
    return UiState(scene=Scene().with_(lights=(Light(type="spot", cutoff_deg=20.0, **light),)))


def test_soft_edge_per_spot_light_from_0_to_the_cone():
    new, ui = edit(light_panel, spot_state(), {"Soft edge##light0": 8.0})
    assert new.scene.lights[0].edge_deg == 8.0
    widest, _ = edit(light_panel, spot_state(), {"Soft edge##light0": Track(1.0)})
    assert widest.scene.lights[0].edge_deg == 20.0
    typed, _ = edit(light_panel, spot_state(), {"Soft edge##light0": 35.0})
    assert typed.scene.lights[0].edge_deg == 20.0                 # never wider than the cone
    narrower, _ = edit(light_panel, new, {"Cone δ##light0": 5.0})
    assert narrower.scene.lights[0].edge_deg == 5.0               # a narrower cone takes the edge in
    no_cone = UiState(scene=Scene().with_(lights=(Light(type="spot", cutoff_deg=180.0, edge_deg=10.0),)))
    kept, ui = edit(light_panel, no_cone)
    assert kept == no_cone and "Soft edge##light0" not in ui.seen                     # no cone, no edge to soften
    _, ui = edit(light_panel, UiState(scene=Scene()))
    assert "Soft edge##light0" not in ui.seen                     # point lights have none
