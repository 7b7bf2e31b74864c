"""The Probe panel shows the float64 model at the probed point; the pointer
maps to the right pixel of the right pane; the probe's arrows start at the
point under that pixel (numpy only, no window)."""
from __future__ import annotations

import re

import numpy as np
import pytest

from app.mesh.load import load_mesh
from app.model.lighting import light_terms, lights_in_eye_space, unit_or
from app.model.probe import probe_pixel
from app.model.transforms import projection_matrix, view_matrix
from app.model.probe_arrows import eye_to_pixel, probe_arrows
from app.scene.model import Camera, Light, Material, MeshSpec, Scene
from app.ui.analysis.input import AnalysisGesture
from app.ui.state.analysis import COMPARE, WIPE, ProbeTarget
from app.ui.view.input import LEFT, RIGHT
from app.ui.layout import Layout
from app.ui.analysis.probe_panel import TERM_ROWS, probe_panel, probe_tool_rows
from app.ui.view.panes import pane_pixel, pixel_at, pixel_to_window, split_rect, view_panes
from analysis_support import ScriptedAnalysisWidgets, analysis_state

SIZE = (80, 60)
LIGHTS = (Light(type="spot", position=(0.6, 0.8, 2.5), direction=(-0.2, -0.3, -1.0), cutoff_deg=40.0,
                exponent=4.0, attenuation=(1.0, 0.3, 0.1), ambient=(0.1, 0.1, 0.1)),
          Light(type="point", position=(-2.0, 1.0, 1.0), attenuation=(0.5, 0.0, 0.2), diffuse=(0.9, 0.7, 0.5)),
          Light(type="directional", direction=(0.3, -1.0, -0.5), specular=(0.5, 0.5, 0.5)))
SCENE = Scene(mesh=MeshSpec("builtin:torus"), camera=Camera(eye=(0.3, 1.2, 2.8)), lights=LIGHTS,
              material=Material((0.1, 0.05, 0.0), (0.6, 0.5, 0.4), (0.9, 0.9, 0.9), 30.0, None))
NUMBER = re.compile(r"-?\d+\.\d+|-?inf")


@pytest.fixture(scope="module")
def mesh():
    return load_mesh(SCENE.mesh.source, SCENE.mesh.normalize, SCENE.mesh.crease_angle_deg)


def probed_state(mesh, pixel):
    probe = probe_pixel(SCENE, mesh, *SIZE, *pixel)
    return analysis_state(SCENE, probe_at=ProbeTarget(0, pixel, SIZE), probe=probe), probe


def numbers(text: str) -> np.ndarray:
    return np.array([float(n) for n in NUMBER.findall(text)])


def rows_per_light(ui) -> list[dict]:
    """The panel's key rows, grouped under each "Light i" heading."""
    groups, current = [], None
    for entry in ui.seen:
        if isinstance(entry, tuple) and entry[0] == "text" and entry[1].startswith("Light "):
            current = {}
            groups.append(current)
        elif isinstance(entry, tuple) and entry[0] == "key" and current is not None:
            current.setdefault(entry[1], entry[2])
    return groups


@pytest.mark.parametrize("pixel", [(24, 20), (50, 28), (40, 40), (36, 12)])
def test_panel_numbers_are_the_float64_model_at_the_probed_point(mesh, pixel):
    state, probe = probed_state(mesh, pixel)
    assert probe is not None, "the test pixel should show the torus"
    ui = ScriptedAnalysisWidgets()
    assert probe_panel(state, ui) == state
    # The model itself, evaluated at the probe's point and normal.
    P, N = probe.position[None], probe.normal[None]
    V = unit_or(-P, N)
    eye_lights = lights_in_eye_space(SCENE.lights, view_matrix(SCENE.camera))
    expected = [light_terms(el, SCENE.material, P, N, V) for el in eye_lights]
    groups = rows_per_light(ui)
    assert len(groups) == len(LIGHTS)
    for shown, terms in zip(groups, expected):
        assert np.allclose(numbers(shown["L"]), terms["L"][0], atol=5e-5)
        assert np.allclose(numbers(shown["R"]), terms["R"][0], atol=5e-5)
        for label, key in TERM_ROWS:
            assert np.allclose(numbers(shown[label]), np.ravel(terms[key][0] if np.ndim(terms[key]) else terms[key]),
                               atol=5e-5), label
    total = sum(t["total"][0] for t in expected)
    rows = dict(ui.key_rows())
    assert np.allclose(numbers(rows["sum I (unclamped)"]), total, atol=5e-5)
    assert np.allclose(numbers(rows["clamp(I, 0, 1)"]), np.clip(total, 0.0, 1.0), atol=5e-5)
    assert numbers(groups[2]["distance d"]).tolist() == [float("inf")]


def test_spot_and_attenuation_rows_by_hand(mesh):
    """The spot light's rows against the spec's formulas written out here."""
    state, probe = probed_state(mesh, (24, 20))
    ui = ScriptedAnalysisWidgets()
    probe_panel(state, ui)
    spot = rows_per_light(ui)[0]
    eye = lights_in_eye_space(SCENE.lights, view_matrix(SCENE.camera))[0]
    to_light = eye.position - probe.position
    d = np.linalg.norm(to_light)
    L = to_light / d
    cos_theta = -L @ eye.direction
    assert numbers(spot["distance d"])[0] == pytest.approx(d, abs=5e-5)
    assert numbers(spot["attenuation"])[0] == pytest.approx(1.0 / (1.0 + 0.3 * d + 0.1 * d * d), abs=5e-5)
    expected_spot = cos_theta ** 4.0 if cos_theta >= np.cos(np.radians(40.0)) else 0.0
    assert numbers(spot["spot factor"])[0] == pytest.approx(expected_spot, abs=5e-5)
    assert numbers(spot["N·L"])[0] == pytest.approx(probe.normal @ L, abs=5e-5)


def test_the_probed_point_projects_to_the_pixel_centre(mesh):
    state, probe = probed_state(mesh, (50, 28))
    projection = projection_matrix(SCENE.camera, *SIZE)
    assert np.allclose(eye_to_pixel(probe.position, projection, *SIZE), (50.5, 28.5), atol=1e-6)
    labels = [a.label for a in probe_arrows(probe)]
    assert labels == ["N", "V", "L1", "R1", "L2", "R2", "L3", "R3"]
    for arrow in probe_arrows(probe):
        assert np.allclose(arrow.origin, probe.position) and np.isclose(np.linalg.norm(arrow.direction), 1.0)


def test_background_and_no_probe(mesh):
    state = analysis_state(SCENE, probe_at=ProbeTarget(0, (0, 0), SIZE), probe=None)
    ui = ScriptedAnalysisWidgets()
    probe_panel(state, ui)
    assert any("background" in e[1] for e in ui.seen if isinstance(e, tuple) and e[0] == "text")
    cleared = probe_panel(state, ScriptedAnalysisWidgets(clicks={"Clear probe"}))
    assert cleared.analysis.probe_at is None
    tool = probe_tool_rows(analysis_state(SCENE), ScriptedAnalysisWidgets({"Probe tool (left click probes)": True}))
    assert tool.analysis.probe_tool and tool.analysis.show_window   # the numbers will show
    hidden = probe_tool_rows(tool, ScriptedAnalysisWidgets({"Analysis window (probe, plots)": False}))
    assert hidden.analysis.probe_tool and not hidden.analysis.show_window


LAYOUT = Layout(1280.0, 720.0, 20.0, 22.0)


def test_pointer_to_view_pixel():
    pane = view_panes(LAYOUT, analysis_state().analysis)[0]
    assert pane.viewport == LAYOUT.viewport() == (380, 22, 900, 678)
    # moderngl-window's pyglet y is the X11 row + 1 (see panes.POINTER_ROW_OFFSET)
    assert pane_pixel(LAYOUT, pane, 380.0, 21.0) == (0, 0)
    assert pane_pixel(LAYOUT, pane, 390.7, 26.2) == (10, 5)
    assert pane_pixel(LAYOUT, pane, 1279.0, 698.0) == (899, 677)
    assert pane_pixel(LAYOUT, pane, 379.0, 100.0) is None and pane_pixel(LAYOUT, pane, 500.0, 20.0) is None
    x, y = pixel_to_window(LAYOUT, pane, 10.5, 5.5)
    assert pane_pixel(LAYOUT, pane, x, y + 1.0) == (10, 5)


def test_pointer_on_a_high_dpi_framebuffer():
    layout = Layout(640.0, 360.0, 20.0, 22.0, scale=(2.0, 2.0), side_width=190.0)
    pane = view_panes(layout, analysis_state().analysis)[0]
    assert pane.viewport == (380, 44, 900, 636)
    assert pane_pixel(layout, pane, 200.25, 31.0) == (20, 20)


def test_compare_panes_split_the_view():
    compare = analysis_state(view_mode=COMPARE).analysis
    panes = view_panes(LAYOUT, compare)
    assert [p.shading for p in panes] == ["flat", "gouraud", "phong"]
    widths = [p.viewport[2] for p in panes]
    assert max(widths) - min(widths) <= 1 and sum(widths) <= 900 - 2 * 4
    assert all(p.viewport[1] == 22 and p.viewport[3] == 678 for p in panes)
    assert all(a.viewport[0] + a.viewport[2] < b.viewport[0] for a, b in zip(panes, panes[1:]))
    index, pane, pixel = pixel_at(LAYOUT, compare, panes[2].viewport[0] + 3.2, 21.0 + 7.0)
    assert (index, pixel) == (2, (3, 7)) and pane == panes[2]
    assert pixel_at(LAYOUT, compare, panes[0].rect[0] + panes[0].rect[2] + 1.0, 100.0) is None  # the gap
    assert split_rect((0.0, 0.0, 100.0, 10.0), 2, 0.0) == [(0.0, 0.0, 50.0, 10.0), (50.0, 0.0, 50.0, 10.0)]


def test_gestures_probe_only_with_alt_or_the_tool():
    state, gesture = analysis_state(SCENE), AnalysisGesture()
    assert gesture.press(state, LAYOUT, 500.0, 300.0, LEFT, alt=False) is None   # the camera orbits
    assert gesture.press(state, LAYOUT, 500.0, 300.0, RIGHT, alt=True) is None   # pan
    probed = gesture.press(state, LAYOUT, 500.0, 301.0, LEFT, alt=True)
    assert probed.analysis.probe_at == ProbeTarget(0, (120, 280), (900, 678)) and probed.analysis.show_window
    moved = gesture.move(probed, LAYOUT, 510.0, 301.0)
    assert moved.analysis.probe_at.pixel == (130, 280)
    gesture.release(LEFT)
    tool = analysis_state(SCENE, probe_tool=True)
    assert gesture.press(tool, LAYOUT, 400.0, 31.0, LEFT, alt=False).analysis.probe_at.pixel == (20, 10)


def test_wipe_divider_drag():
    state, gesture = analysis_state(SCENE, view_mode=COMPARE, compare_layout=WIPE), AnalysisGesture()
    divider = 380.0 + 0.5 * 900.0
    grabbed = gesture.press(state, LAYOUT, divider + 3.0, 300.0, LEFT, alt=False)
    assert gesture.mode == "divider" and grabbed.analysis.wipe_split == pytest.approx(453.0 / 900.0)
    assert gesture.move(grabbed, LAYOUT, 380.0 + 90.0, 300.0).analysis.wipe_split == pytest.approx(0.1)
    assert gesture.move(grabbed, LAYOUT, 2000.0, 300.0).analysis.wipe_split == 1.0
    gesture.release(LEFT)
    assert gesture.press(state, LAYOUT, divider + 40.0, 300.0, LEFT, alt=False) is None
