"""The window side of issue 18 as functions, with scripted widgets: the terms
view's panes and labels, materials side by side, the Lobe window's plotted
numbers (against a hand evaluation of the lobe formula and app.model.lobe),
the lit sphere's pointer, the tour's steps and leaving it, the figures
window and the sweep's material axis and fitted sheet. The real windows:
tests/ui/window/test_ui_lecture_views.py."""
from __future__ import annotations

import math

import numpy as np
import pytest

import app.ui.window.features  # noqa: F401  (registers every feature, as the window does)
from app.lecture.tour import load_tour
from app.model.lobe import lobe
from app.scene.materials import load_preset
from app.scene.model import Light, Material, Scene
from app.ui.analysis.commands import analysis_menu_items, first_materials, next_view_mode
from app.ui.analysis.contrast import vary_scenes
from app.ui.analysis.input import AnalysisGesture, picked_term
from app.ui.analysis.labels import view_overlay
from app.ui.analysis.view_rows import view_mode_rows
from app.ui.layout import Layout
from app.ui.state.analysis import COMPARE, CURRENT, ERROR, SINGLE, TERMS, VARY, AnalysisState
from app.ui.state.ui_state import CHOOSE, UiState
from app.ui.view.panes import PANE_GAP, view_panes
from analysis_support import ScriptedAnalysisWidgets

LAYOUT = Layout(1280, 720, 20, 22)


def state_with(scene: Scene | None = None, **analysis) -> UiState:
    return UiState(scene=scene or Scene(), analysis=AnalysisState(**analysis))


# -- the terms view -----------------------------------------------------------

def test_v_cycles_single_compare_terms_error():
    assert [next_view_mode(m) for m in (SINGLE, COMPARE, TERMS, ERROR)] == [COMPARE, TERMS, ERROR, SINGLE]


def test_terms_panes_are_four_equal_squares_in_a_row():
    """The terms view: four equal squares in a row, inside the view."""
    panes = view_panes(LAYOUT, AnalysisState(view_mode=TERMS))
    x, y, w, h = LAYOUT.view_rect
    assert [p.term for p in panes] == ["ambient", "diffuse", "specular", "sum"]
    side = min(h, (w - 3 * PANE_GAP) / 4)
    for i, pane in enumerate(panes):
        px, py, pw, ph = pane.rect
        assert pw == pytest.approx(side) and ph == pytest.approx(side)
        assert x <= px and px + pw <= x + w + 1e-9 and y <= py and py + ph <= y + h + 1e-9
        if i:
            assert px == pytest.approx(panes[i - 1].rect[0] + side + PANE_GAP)
        assert pane.viewport[2] == pane.viewport[3]   # square in pixels too: the same size for every pane
    assert len({p.size for p in panes}) == 1


def test_a_picked_terms_pane_fills_the_view():
    """A picked terms pane fills the view above the four small ones."""
    panes = view_panes(LAYOUT, AnalysisState(view_mode=TERMS, terms_pane="diffuse"))
    assert [p.term for p in panes] == ["diffuse", "ambient", "diffuse", "specular", "sum"]
    big, small = panes[0], panes[1:]
    x, y, w, h = LAYOUT.view_rect
    assert big.rect[2] == pytest.approx(w) and big.rect[3] > 0.7 * h
    assert all(s.rect[1] >= big.rect[1] + big.rect[3] for s in small)   # below it
    assert all(s.rect[2] < big.rect[3] / 2 for s in small)


def test_a_double_press_picks_a_terms_pane():
    """A double press on a terms pane picks it; again on it goes back to four."""
    state = state_with(view_mode=TERMS)
    specular = view_panes(LAYOUT, state.analysis)[2]
    cx, cy = specular.rect[0] + specular.rect[2] / 2, specular.rect[1] + specular.rect[3] / 2
    gesture = AnalysisGesture()
    assert not gesture.double_press(cx, cy, now=10.0)                # one press: the camera's (orbit)
    assert gesture.double_press(cx, cy, now=10.2)                    # two within 0.4 s
    assert not gesture.double_press(cx, cy, now=11.0) and not gesture.double_press(cx, cy, now=11.9)
    picked = picked_term(state, LAYOUT, cx, cy)
    assert picked.analysis.terms_pane == "specular"
    big = view_panes(LAYOUT, picked.analysis)[0]
    again = picked_term(picked, LAYOUT, big.rect[0] + 10, big.rect[1] + 10)
    assert again.analysis.terms_pane is None


def test_terms_panes_framed_and_labelled_by_equation():
    """Each terms pane is framed and labelled with its equation number."""
    ui = ScriptedAnalysisWidgets()
    view_overlay(state_with(view_mode=TERMS), ui, LAYOUT)
    labels = [text for _, _, text in ui.labels]
    assert labels[:4] == ["(1) ambient", "(2) diffuse", "(4) specular", "(6) sum"]
    assert [rect for rect, _ in ui.frames] == [p.rect for p in view_panes(LAYOUT, AnalysisState(view_mode=TERMS))]


def test_the_view_panel_enlarges_a_terms_pane():
    ui = ScriptedAnalysisWidgets(edits={"view mode": "Terms", "Enlarge": "(4) specular"})
    state = view_mode_rows(state_with(), ui)
    assert (state.analysis.view_mode, state.analysis.terms_pane) == (TERMS, "specular")
    assert ui.combos["Enlarge"][1] == ["All four, equal", "(1) ambient", "(2) diffuse", "(4) specular", "(6) sum"]


# -- materials side by side ---------------------------------------------------

def test_materials_side_by_side_from_the_view_menu():
    ui = ScriptedAnalysisWidgets(clicks={"Materials side by side"})
    state = analysis_menu_items(state_with(), ui)
    analysis = state.analysis
    assert (analysis.view_mode, analysis.contrast, analysis.vary_key) == (COMPARE, VARY, "material")
    assert analysis.vary_values == (CURRENT, "gold", "chrome", "jade")   # emerald is the current one
    assert first_materials("gold") == (CURRENT, "emerald", "chrome", "jade")
    assert len(view_panes(LAYOUT, analysis)) == 4


def test_vary_panes_are_the_scene_with_each_value():
    scene = Scene()
    panes = vary_scenes(scene, "material", (CURRENT, "gold", "ruby"))
    assert [label for label, _ in panes] == ["Current (emerald)", "Gold", "Ruby"]
    assert panes[0][1] is scene
    for (_, pane), name in zip(panes[1:], ("gold", "ruby")):
        assert pane.material == load_preset(name) and pane.lights == scene.lights
    alpha = vary_scenes(scene, "material.shininess", (3, 10, 100))
    assert [label for label, _ in alpha] == ["α = 3", "α = 10", "α = 100"]
    assert [s.material.shininess for _, s in alpha] == [3.0, 10.0, 100.0]
    bad = vary_scenes(scene, "material.shininess", (-5,))
    assert bad[0][1] is scene and "-5" in bad[0][0]   # refused by the scene's validation, said in the label


def test_the_view_panel_picks_2_to_4_materials():
    ui = ScriptedAnalysisWidgets(edits={"view mode": "Compare", "Compare": "Materials side by side", "Panes": 3,
                                        "Pane 2": "Ruby"})
    state = view_mode_rows(state_with(), ui)
    assert state.analysis.contrast == VARY and state.analysis.vary_values == (CURRENT, "ruby", "gold")
    assert "Compare as" not in ui.seen          # 2–4 panes: side by side only
    labels = []
    ui = ScriptedAnalysisWidgets()
    view_overlay(state, ui, LAYOUT)
    labels = [text for _, _, text in ui.labels]
    assert labels[:3] == ["Current (emerald)", "Ruby", "Gold"] and len(ui.frames) == 3


# -- the Lobe window ----------------------------------------------------------

from app.ui.lobe.curves import directions, incidence_at, lobe_curves, lobe_surface  # noqa: E402
from app.ui.lobe.panel import lobe_window  # noqa: E402
from app.ui.lobe.sphere import CAMERA, pointed_light, sphere_scene  # noqa: E402
from app.ui.lobe.state import NAME as LOBE, LobeState, Overlay  # noqa: E402


def hand_lobe(material: Material, light: Light, theta_deg: float, phi_deg: float, blinn: bool = False):
    """I = ka·La + kd·Ld·cos θ + ks·Ls·max(R·V, 0)^α (N·H under Blinn), N = z, by hand."""
    t, p = math.radians(theta_deg), math.radians(phi_deg)
    L, V = (-math.sin(t), 0.0, math.cos(t)), (math.sin(p), 0.0, math.cos(p))
    if blinn:
        H = [a + b for a, b in zip(L, V)]
        norm = math.sqrt(sum(c * c for c in H))
        s = max(H[2] / norm, 0.0)
    else:
        R = (-L[0], 0.0, L[2])   # 2N(N·L) − L for N = z
        s = max(sum(a * b for a, b in zip(R, V)), 0.0)
    return np.array([ka * La + kd * Ld * math.cos(t) + ks * Ls * s ** material.shininess
                     for ka, La, kd, Ld, ks, Ls in zip(material.ambient, light.ambient, material.diffuse,
                                                       light.diffuse, material.specular, light.specular)])


class ScriptedLobeWidgets(ScriptedAnalysisWidgets):
    def __init__(self, edits=None, clicks=(), drag_tip=None, pointer=None):
        super().__init__(edits, clicks)
        self.drag_tip, self.pointer, self.rendered = drag_tip, pointer, []

    def polar_plot(self, title, curves, arrows, light_tip):
        self.polar = (curves, arrows, light_tip)
        return self.drag_tip

    def lobe_3d(self, title, surface, curves):
        self.surface = surface

    def sphere(self, label, texture, size):
        return self.pointer


def open_lobe(scene=None, **lobe_state) -> UiState:
    state = UiState(scene=scene or Scene())
    return state.with_feature(LOBE, LobeState(show=True, **lobe_state))


def run_lobe(state, ui):
    def render(s, size):
        ui.rendered.append(sphere_scene(s.scene, s.feature(LOBE)))
        return 7
    return lobe_window(state, ui, LAYOUT, render)


def test_the_polar_plot_is_the_model_lobe_at_the_same_angles():
    scene = Scene()
    ui = ScriptedLobeWidgets()
    run_lobe(open_lobe(scene, incidence_deg=30.0, channel="red", overlays=(Overlay(), Overlay("gold", "blinn"))), ui)
    curves, arrows, tip = ui.polar
    assert [c.label for c in curves] == ["current (emerald), Phong", "gold, Blinn"]
    emerald, gold = curves
    model = lobe(scene, 30.0, 0, 181)
    assert np.array_equal(emerald.angles_deg, model.angles_deg)
    assert np.array_equal(emerald.intensity, model.rgb[:, 0])
    phi = np.radians(emerald.angles_deg)
    assert np.allclose(emerald.x, emerald.intensity * np.sin(phi)) and np.allclose(emerald.y, emerald.intensity * np.cos(phi))
    for phi_deg in (-60.0, -20.0, 0.0, 30.0, 55.0):
        k = int(round(phi_deg + 90))
        assert emerald.intensity[k] == pytest.approx(hand_lobe(scene.material, scene.lights[0], 30, phi_deg)[0], rel=1e-12)
        assert gold.intensity[k] == pytest.approx(hand_lobe(load_preset("gold"), scene.lights[0], 30, phi_deg,
                                                            blinn=True)[0], rel=1e-12)
    assert int(np.argmax(emerald.intensity)) == 90 + 30          # the peak at the mirror direction R
    assert np.allclose([arrows["R"][0][1], arrows["R"][1][1]], np.array([math.sin(math.radians(30)), math.cos(math.radians(30))]) * np.hypot(*tip))


def test_luminance_and_the_hemisphere_are_the_model_numbers():
    scene = Scene()
    ui = ScriptedLobeWidgets()
    run_lobe(open_lobe(scene, incidence_deg=45.0), ui)
    (curve,), _, _ = ui.polar
    model = lobe(scene, 45.0)
    assert np.allclose(curve.intensity, model.rgb @ np.array([0.2126, 0.7152, 0.0722]), rtol=0, atol=1e-15)
    surface = ui.surface
    # the surface's azimuth 0 row is the plane of incidence on R's side: (x, z) = I·(sin φ, cos φ), φ ≥ 0
    polar = np.linspace(0.0, 90.0, surface.x.shape[0])
    expected = np.array([hand_lobe(scene.material, scene.lights[0], 45.0, p) for p in polar]) @ [0.2126, 0.7152, 0.0722]
    assert np.allclose(surface.x[:, 0], expected * np.sin(np.radians(polar)), atol=1e-12)
    assert np.allclose(surface.z[:, 0], expected * np.cos(np.radians(polar)), atol=1e-12)
    assert np.allclose(surface.y[:, 0], 0.0, atol=1e-12)


def test_dragging_l_on_the_plot_or_typing_theta_moves_the_light():
    ui = ScriptedLobeWidgets(drag_tip=(-1.0, 1.0))                 # 45° on the light's side
    state = run_lobe(open_lobe(incidence_deg=10.0), ui)
    assert state.feature(LOBE).incidence_deg == pytest.approx(45.0)
    assert incidence_at(-1.0, 0.0) == pytest.approx(90.0) and incidence_at(0.5, 1.0) == 0.0
    typed = run_lobe(open_lobe(), ScriptedLobeWidgets(edits={"Incidence θ (°)": 62.5}))
    assert typed.feature(LOBE).incidence_deg == 62.5
    L = directions(62.5, 2.0)["L"]
    assert (L[0][1], L[1][1]) == pytest.approx((-2 * math.sin(math.radians(62.5)), 2 * math.cos(math.radians(62.5))))


def test_overlays_are_added_up_to_four_and_removed():
    state = open_lobe()
    for expected in (2, 3, 4, 4):
        state = run_lobe(state, ScriptedLobeWidgets(clicks={"Add overlay"}))
        assert len(state.feature(LOBE).overlays) == expected
    assert [o.material for o in state.feature(LOBE).overlays] == [CURRENT, "gold", "chrome", "jade"]
    state = run_lobe(state, ScriptedLobeWidgets(clicks={"Remove##overlay1"}, edits={"##model0": "Blinn"}))
    assert state.feature(LOBE).overlays == (Overlay(CURRENT, "blinn"), Overlay("chrome"), Overlay("jade"))


def _pixel_of(normal):
    """Where the camera sees the sphere's point with this normal (radius 1), −1…1 (v up)."""
    eye = np.array(CAMERA.eye)
    p = np.array(normal)
    t = math.tan(math.radians(CAMERA.fov_y_deg) / 2)
    return p[0] / (eye[2] - p[2]) / t, p[1] / (eye[2] - p[2]) / t


def test_the_lit_sphere_follows_the_pointer():
    assert pointed_light(0.0, 0.0)[0] == pytest.approx(0.0, abs=1e-9)
    for theta, side in ((30.0, (1.0, 0.0)), (50.0, (0.0, 1.0)), (70.0, (-0.6, -0.8))):
        t = math.radians(theta)
        normal = (math.sin(t) * side[0], math.sin(t) * side[1], math.cos(t))
        got, azimuth = pointed_light(*_pixel_of(normal))
        assert got == pytest.approx(theta, abs=1e-6) and azimuth == pytest.approx(side, abs=1e-9)
    rim = math.degrees(math.acos(1.0 / CAMERA.eye[2]))          # the silhouette: N ⟂ the eye's ray
    for (u, v), side in (((0.99, 0.0), (1.0, 0.0)), ((0.0, -0.99), (0.0, -1.0))):   # off the sphere: its edge
        theta, azimuth = pointed_light(u, v)
        assert theta == pytest.approx(rim) and azimuth == pytest.approx(side)
    ui = ScriptedLobeWidgets(pointer=_pixel_of((math.sin(0.5), 0.0, math.cos(0.5))))
    state = run_lobe(open_lobe(), ui)
    lobe_now = state.feature(LOBE)
    assert lobe_now.incidence_deg == pytest.approx(math.degrees(0.5)) and lobe_now.azimuth == pytest.approx((1.0, 0.0))
    lamp = sphere_scene(state.scene, lobe_now).lights[0]
    assert (lamp.type, lamp.space) == ("directional", "camera")
    assert lamp.direction == pytest.approx((-math.sin(0.5), 0.0, -math.cos(0.5)))


# -- the tour -----------------------------------------------------------------

from app.ui.tour.panel import tour_help_item, tour_window  # noqa: E402
from app.ui.tour.steps import control_place, gone_to, in_language, left, live_numbers, started, tour_state  # noqa: E402


def test_each_step_sets_up_its_view_and_leaving_restores():
    """Each step sets up its scene and view; leaving gives the scene back."""
    mine = Scene(material=load_preset("ruby"), shading="gouraud")
    before = state_with(mine, view_mode=ERROR, contrast="mistake")
    state = tour_help_item(before, ScriptedAnalysisWidgets(clicks={"Lecture tour"}))
    english = load_tour("en")
    for index, step in enumerate(english.steps):
        state = gone_to(state, index)
        analysis = state.analysis
        assert state.scene == step.scene and tour_state(state).step == index
        if step.view.kind == "terms":
            assert (analysis.view_mode, analysis.terms_pane) == (TERMS, step.view.pane)
        elif step.view.kind == "compare":
            assert (analysis.view_mode, analysis.contrast, analysis.vary_key, analysis.vary_values) == \
                (COMPARE, VARY, step.view.key, step.view.values)
            panes = vary_scenes(state.scene, analysis.vary_key, analysis.vary_values)
            assert tuple(s for _, s in panes) == step.pane_scenes
        else:
            assert analysis.view_mode == SINGLE
    assert gone_to(state, 99).feature("tour").step == len(english.steps) - 1
    back = left(state)
    assert back.scene == mine and back.analysis == before.analysis and not tour_state(back).open


def test_closing_the_tour_window_and_the_language_switch():
    state = started(state_with())
    state = gone_to(state, 2)
    moved = state.with_(scene=state.scene.with_(material=load_preset("gold")))   # the user touches the scene
    ui = ScriptedAnalysisWidgets(edits={"Language##tour": "Español"})
    spanish = tour_window(moved, ui, LAYOUT)
    assert tour_state(spanish).language == "es" and spanish.scene == moved.scene   # only the words change
    ui = ScriptedAnalysisWidgets()
    tour_window(spanish, ui, LAYOUT)
    texts = [entry[1] for entry in ui.seen if isinstance(entry, tuple) and entry[0] == "text"]
    assert "Paso 3 de 12" in texts and load_tour("es").steps[2].title in texts
    assert "Siguiente##tour" in ui.seen and "Atrás##tour" in ui.seen
    closed = tour_window(spanish, ScriptedAnalysisWidgets(clicks={"close:Lecture tour"}), LAYOUT)
    assert not tour_state(closed).open and closed.scene == Scene()


def test_live_numbers_and_the_control_follow_the_scene():
    step = load_tour("en").step("diffuse")
    scene = step.scene.with_(material=Material(diffuse=(0.25, 0.5, 0.125)))
    assert live_numbers(step, scene)[0] == "kd = (0.25, 0.5, 0.125)"
    from dataclasses import replace
    from app.lecture.tour import Number
    gone = replace(step, numbers=(Number("Ld2", "lights[1].diffuse"),))   # a key the user's scene lacks
    assert live_numbers(gone, scene) == ["Ld2 = —"]
    assert control_place("lights[0].position") == "Lights panel, light 1: position (or Ctrl + drag in the view)"
    assert control_place("material.shininess") == "Material panel: shininess α"
    assert control_place("lights[1].attenuation", "es") == "panel Lights, luz 2: attenuation a, b, c"
    state = gone_to(started(state_with()), 2)
    ui = ScriptedAnalysisWidgets(edits={"lights[0].position##tour": (1.0, 2.0, 4.0)})
    moved = tour_window(state, ui, LAYOUT)
    assert moved.scene.lights[0].position == (1.0, 2.0, 4.0)
    alpha = gone_to(state, 5)
    refused = tour_window(alpha, ScriptedAnalysisWidgets(edits={"material.shininess##tour": -3.0}), LAYOUT)
    assert refused.scene == alpha.scene and refused.status.error and "shininess" in refused.status.text


# -- the figures window -------------------------------------------------------

from app.lecture.gallery import FIGURES  # noqa: E402
from app.ui.figures.panel import figures_help_item, figures_window, shown_size, write_requested  # noqa: E402
from app.ui.figures.state import WRITE_FIGURES  # noqa: E402
from app.ui.state.ui_state import Request  # noqa: E402


class ScriptedFiguresWidgets(ScriptedAnalysisWidgets):
    def image(self, texture, size):
        self.images = [*getattr(self, "images", []), (texture, size)]


def test_figures_window_shows_each_figure_and_writes(tmp_path):
    """Each figure with its sentence; the button asks for a folder, asked first before replacing."""
    state = figures_help_item(UiState(scene=Scene()), ScriptedAnalysisWidgets(clicks={"Lecture figures"}))
    assert state.feature("figures").show
    ui = ScriptedFiguresWidgets(clicks={"Write them to a folder..."})
    ui.width = 600.0
    sizes = {"terms": (1280, 240)}
    done = figures_window(state, ui, LAYOUT, lambda f: (1, sizes.get(f.name, (320, 240))))
    assert done.requests[-1] == Request(CHOOSE, WRITE_FIGURES)
    texts = [entry[1] for entry in ui.seen if isinstance(entry, tuple) and entry[0] == "text"]
    assert all(f.caption in texts for f in FIGURES) and len(ui.images) == len(FIGURES)
    row_width = (600.0 - 2 * 8.0) / 3                   # (a)–(c) share a row
    assert ui.images[0][1] == pytest.approx((row_width, 240 * row_width / 320))
    assert shown_size((1280, 240), 600.0) == pytest.approx((600.0, 112.5)) and shown_size((100, 50), 600) == (100, 50)
    (tmp_path / "alpha-3.png").write_bytes(b"x")
    asked = write_requested(UiState(scene=Scene()), Request(WRITE_FIGURES, str(tmp_path)), None)
    assert asked.confirm is not None and "alpha-3.png" in asked.confirm.question and not asked.requests
    handed = write_requested(UiState(scene=Scene()), Request(WRITE_FIGURES, str(tmp_path / "new")), None)
    assert handed.requests == (Request(WRITE_FIGURES, str(tmp_path / "new"), confirmed=True),)


# -- the Sweep window ---------------------------------------------------------

from app.sweep.plan import make_sweep  # noqa: E402
from app.ui.sweep.panel import CELL_PADDING, fitted_size  # noqa: E402
from app.ui.sweep.params import make_vary, parameter  # noqa: E402


def test_the_sweep_has_the_material_preset_axis():
    """The material preset axis is the command line's --vary material=…"""
    material = parameter("material preset")
    vary = make_vary(material, material.values, Scene(), 0)
    assert vary == make_sweep(Scene(), ["material=emerald,gold,chrome"]).columns


def test_a_fitted_sheet_is_no_wider_than_its_window():
    measure = lambda text: 7.0 * len(text)   # noqa: E731
    columns, rows = ("emerald", "gold", "chrome", "jade", "ruby"), ("gouraud", "phong")
    w, h = fitted_size((160, 120), columns, rows, 600.0, measure)
    total = measure("gouraud") + CELL_PADDING + 5 * max(w + CELL_PADDING, measure("emerald") + CELL_PADDING)
    assert total <= 600.0 and w < 160 and h == int(120 * w / 160) or abs(h - 120 * w / 160) <= 1
    assert fitted_size((160, 120), columns, rows, 5000.0, measure) == (160, 120)   # never scaled up
    assert fitted_size((160, 120), columns, rows, 10.0, measure) == (16, 12)        # at least a tenth: then it scrolls


def test_each_steps_control_is_framed_where_its_panel_draws_it():
    from app.ui.panels.lights import light_panel
    from app.ui.panels.material import material_panel
    from app.ui.panels.shading import shading_panel
    from app.ui.tour.steps import control_labels
    for language in ("en", "es"):
        for index, step in enumerate(load_tour(language).steps):
            state = gone_to(started(state_with()), index)
            ui = ScriptedAnalysisWidgets()
            tour_window(state, ui, LAYOUT)
            assert ui.pointed == control_labels(step.control) and ui.pointed, step.control
            panels = ScriptedAnalysisWidgets()
            for panel in (shading_panel, material_panel, light_panel):
                panel(state, panels)
            drawn = {label for label in panels.seen if isinstance(label, str)}
            for label in ui.pointed:   # a radio's option is framed: the radio's label is drawn
                assert label in drawn or label.split(":")[0] in drawn, (step.id, label)
    closed = ScriptedAnalysisWidgets()
    tour_window(state_with(), closed, LAYOUT)
    assert closed.pointed == ()


def test_the_formula_gets_the_probed_points_numbers():
    from app.mesh.load import load_mesh
    from app.model.probe import probe_pixel
    from app.ui.tour.steps import probe_numbers
    step = load_tour("en").step("diffuse")
    assert probe_numbers(step, None).startswith("Alt + click")
    assert probe_numbers(load_tour("es").step("diffuse"), None).startswith("Alt + clic")
    assert probe_numbers(load_tour("en").step("models"), None) is None        # no equation in that step
    scene = step.scene
    mesh = load_mesh(scene.mesh.source)
    probe = probe_pixel(scene, mesh, 64, 64, 30, 28)
    terms = probe.lights[0].terms
    n_dot_l, diffuse = float(terms["n_dot_l"]), [float(c) for c in terms["diffuse"]]
    # the diffuse term by hand from the probe's own vectors: kd⊙Ld·max(N·L, 0), attenuation 1 here
    assert n_dot_l == pytest.approx(float(probe.normal @ probe.lights[0].L))
    assert diffuse == pytest.approx([kd * ld * max(n_dot_l, 0.0) for kd, ld in
                                     zip(scene.material.diffuse, scene.lights[0].diffuse)])
    text = probe_numbers(step, probe)
    assert text == f"At the probed point: N·L = {n_dot_l:.4g}, Id = ({', '.join(f'{c:.4g}' for c in diffuse)})"


def test_the_session_keeps_the_users_scene_while_the_tour_runs():
    from app.ui.tour.steps import kept_scene
    mine = Scene(material=load_preset("jade"))
    touring = gone_to(started(state_with(mine)), 3)
    assert touring.scene != mine and kept_scene(touring) == mine
    assert kept_scene(left(touring)) == mine and kept_scene(state_with(mine)) == mine


def test_quitting_in_the_tour_asks_about_the_users_own_scene(tmp_path):
    """The tour's step scene is not the user's: with theirs as saved, quitting
    asks nothing; with theirs edited, it asks, and Save writes theirs."""
    import json

    from app.scene.io import load_scene, save_scene
    from app.ui.panels.dialogs import confirm_panel
    from app.ui.state.actions import run_requests
    from app.ui.state.ui_state import QUIT

    path = tmp_path / "mine.json"
    mine = Scene(material=load_preset("ruby"), shading="gouraud")
    save_scene(mine, path)
    saved = state_with(mine).with_(saved_scene=mine, scene_path=str(path), scene_path_confirmed=True)
    touring = gone_to(started(saved), 2)
    assert touring.scene != mine   # the step's scene: what the question used to be about
    quit_now = run_requests(touring.ask(QUIT), None)
    assert quit_now.quit and quit_now.confirm is None

    edited = mine.with_(shading="phong")
    asked = run_requests(gone_to(started(saved.with_(scene=edited)), 2).ask(QUIT), None)
    assert not asked.quit and asked.confirm is not None and asked.confirm.offers_save
    answered = confirm_panel(asked, ScriptedAnalysisWidgets(clicks={"Save##confirm"}))
    for _ in range(3):   # the save, then the quit it queues
        answered = run_requests(answered, None)
    assert answered.quit and load_scene(path) == edited
    assert json.loads(path.read_text())["shading"] == "phong"
