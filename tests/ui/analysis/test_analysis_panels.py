"""The analysis panels as functions (no window, no GL): the view-mode
choice, the error numbers, the plots' curves and marks, and the labels drawn
over the 3D view."""
from __future__ import annotations

import numpy as np
import pytest

from app.model.curves import lobe_curve, spot_curve
from app.accuracy.error_stats import ErrorStats
from app.mesh.load import load_mesh
from app.model.probe import probe_pixel
from app.scene.model import Camera, Light, Material, MeshSpec, Scene
from app.ui.state.analysis import COMPARE, ERROR, SINGLE, WIPE, ProbeTarget
from app.ui.layout import Layout
from app.ui.analysis.view_rows import error_text, view_mode_rows
from app.ui.analysis.window import analysis_window
from app.ui.analysis.curves_panel import curves_panel
from app.ui.analysis.labels import view_overlay
from app.ui.state.ui_state import FrameStats
from app.ui.view.panes import view_panes
from analysis_support import ScriptedAnalysisWidgets, analysis_state

SPOT = Light(type="spot", position=(0.0, 0.5, 3.0), direction=(0.0, -0.15, -1.0), cutoff_deg=25.0,
             exponent=6.0, attenuation=(1.0, 0.1, 0.05))
SCENE = Scene(mesh=MeshSpec("builtin:icosphere:3"), camera=Camera(eye=(0.0, 0.0, 3.0)), lights=(SPOT,),
              material=Material(shininess=40.0))
LAYOUT = Layout(1280.0, 720.0, 20.0, 22.0)


def run(panel, state, edits=None, clicks=(), *args):
    ui = ScriptedAnalysisWidgets(edits, clicks)
    return panel(state, ui, *args), ui


@pytest.mark.parametrize("mode", [SINGLE, COMPARE, ERROR])
def test_untouched_view_mode_rows_keep_the_state(mode):
    state = analysis_state(SCENE, view_mode=mode)
    new, ui = run(view_mode_rows, state)
    assert new == state and "view mode" in ui.seen


def test_choosing_compare_then_wipe_then_error():
    state, _ = run(view_mode_rows, analysis_state(SCENE), {"view mode": "Compare"})
    assert state.analysis.view_mode == COMPARE
    state, _ = run(view_mode_rows, state, {"Compare as": "Wipe", "Left of divider": "Flat"})
    assert state.analysis.compare_layout == WIPE and state.analysis.wipe_modes == ("flat", "phong")
    state, _ = run(view_mode_rows, state, {"view mode": "Error", "Colour scale": "16 levels"})
    assert state.analysis.view_mode == ERROR and state.analysis.error_scale == "16"


def test_error_numbers_are_shown():
    stats = ErrorStats(3.14159, 87, 1234, 5000)
    state = analysis_state(SCENE.with_(shading="gouraud"), view_mode=ERROR, error=stats)
    _, ui = run(view_mode_rows, state)
    texts = [e[1] for e in ui.seen if isinstance(e, tuple) and e[0] == "text"]
    assert "RMSE 3.142, max 87 levels over 1234 pixels" in texts
    assert any("Gouraud" in t and "Phong" in t for t in texts)
    assert error_text(None) == "Building the reference mesh (once per mesh), then measuring..."
    assert "No pixel" in error_text(ErrorStats(0.0, 0, 0, 10))


@pytest.mark.parametrize("source, words", [
    ("builtin:teapot", "Reference: Newell's Bezier patches tessellated 64 x 64 per patch"),
    ("builtin:plane", "Reference: the mesh itself: its faces are flat, so Phong is exact on them."),
    ("builtin:icosphere:3", "Reference: the sphere itself (a level-7 icosphere, 327,680 triangles)."),
])
def test_the_error_rows_say_which_reference(source, words):
    scene = SCENE.with_(shading="phong", mesh=MeshSpec(source))
    _, ui = run(view_mode_rows, analysis_state(scene, view_mode=ERROR))
    texts = [e[1] for e in ui.seen if isinstance(e, tuple) and e[0] == "text"]
    assert any(t.startswith("|Phong - Phong (per fragment) on the finer surface|") and words in t for t in texts), texts


def test_plots_are_the_curves_of_the_selected_light():
    state = analysis_state(SCENE)
    _, ui = run(curves_panel, state)
    assert set(ui.plots) == {"attenuation", "spot", "lobe"}
    curve, *_ , mark, y_max = ui.plots["spot"]
    expected = spot_curve(25.0, 6.0)
    assert np.array_equal(curve.x, expected.x) and np.array_equal(curve.y, expected.y) and mark is None
    curve, *_ = ui.plots["lobe"]
    assert np.array_equal(curve.y, lobe_curve(40.0).y)
    curve, _, _, _, y_max = ui.plots["attenuation"]
    d = curve.x
    assert np.allclose(curve.y, 1.0 / (1.0 + 0.1 * d + 0.05 * d * d)) and d[-1] == pytest.approx(2.0 * np.sqrt(0.25 + 9.0))
    assert y_max == pytest.approx(1.05)


def test_plots_mark_the_probed_point():
    mesh = load_mesh(SCENE.mesh.source, True, 180.0)
    probe = probe_pixel(SCENE, mesh, 64, 64, 32, 30)
    terms = probe.lights[0].terms
    state = analysis_state(SCENE, probe_at=ProbeTarget(0, (32, 30), (64, 64)), probe=probe)
    _, ui = run(curves_panel, state)
    assert ui.plots["attenuation"][3] == (pytest.approx(probe.lights[0].distance), pytest.approx(terms["attenuation"]))
    theta, spot = ui.plots["spot"][3]
    assert spot == pytest.approx(terms["spot"]) and spot == pytest.approx(np.cos(np.radians(theta)) ** 6.0)
    phi, lobe = ui.plots["lobe"][3]
    assert lobe == pytest.approx(max(terms["r_dot_v"], 0.0) ** 40.0)
    assert phi == pytest.approx(np.degrees(np.arccos(terms["r_dot_v"])))


def test_directional_light_has_no_attenuation_plot():
    state = analysis_state(SCENE.with_(lights=(Light(type="directional"),)))
    _, ui = run(curves_panel, state)
    assert set(ui.plots) == {"spot", "lobe"}


def test_analysis_window_holds_probe_and_plots_and_closes():
    state = analysis_state(SCENE, show_window=True, probe_tool=True)
    new, ui = run(analysis_window, state, None, (), LAYOUT)
    assert new == state and "Probe" in ui.seen and set(ui.plots) == {"attenuation", "spot", "lobe"}
    (title, (x, y, w, h)), = ui.floats
    vx, vy, vw, vh = LAYOUT.view_rect
    assert vx < x and x + w < vx + vw and vy < y and y + h < vy + vh
    closed, _ = run(analysis_window, state, None, {"close:Analysis"}, LAYOUT)
    assert not closed.analysis.show_window and not closed.analysis.probe_tool
    hidden, ui = run(analysis_window, analysis_state(SCENE), None, (), LAYOUT)
    assert ui.seen == []


def test_compare_labels_name_each_pane():
    state = analysis_state(SCENE, view_mode=COMPARE).with_(stats=FrameStats(None, None, True, 24.56))
    _, ui = run(view_overlay, state, None, (), LAYOUT)
    panes = view_panes(LAYOUT, state.analysis)
    assert [t for _, _, t in ui.labels] == ["Flat", "Gouraud", "Phong", "all 3 panes, one frame: frame 24.6 ms (wall)"]
    for (x, y, _), pane in zip(ui.labels, panes):
        px, py, pw, _ = pane.rect
        assert px <= x < px + pw / 2 and py <= y < py + 20


def test_error_legend_runs_from_zero_to_the_scale():
    stats = ErrorStats(2.0, 37, 100, 200, p99_level=12)
    state = analysis_state(SCENE.with_(shading="flat"), view_mode=ERROR, error=stats)
    _, ui = run(view_overlay, state, None, (), LAYOUT)
    (rect, colours, ticks, caption), = ui.bars
    # auto: the 99th percentile, said on the legend; the max stays in the numbers, past the top colour
    assert ticks[0] == (0.0, "0") and ticks[-1] == (1.0, "12+")
    assert "99th percentile (12)" in caption and "max 37" in caption and colours.shape[1] == 3
    _, ui = run(view_overlay, state.with_(analysis=state.analysis.with_(error_scale="max")), None, (), LAYOUT)
    assert ui.bars[0][2][-1] == (1.0, "37") and "scale: max (37)" in ui.bars[0][3]
    assert [t for _, _, t in ui.labels] == [
        "Error: |Flat - Phong on the finer surface|",
        "Reference: the sphere itself (a level-7 icosphere, 327,680 triangles)"]
    fixed = state.with_(analysis=state.analysis.with_(error_scale="16"))
    _, ui = run(view_overlay, fixed, None, (), LAYOUT)
    assert ui.bars[0][2][-1] == (1.0, "16+")                    # errors above the scale saturate


def test_probe_labels_at_the_arrow_tips():
    mesh = load_mesh(SCENE.mesh.source, True, 180.0)
    _, _, w, h = LAYOUT.viewport()
    probe = probe_pixel(SCENE, mesh, w, h, w // 2, h // 2)
    state = analysis_state(SCENE, probe_at=ProbeTarget(0, (w // 2, h // 2), (w, h)), probe=probe)
    _, ui = run(view_overlay, state, None, (), LAYOUT)
    assert sorted(t for _, _, t in ui.labels) == ["L", "N", "R", "V"]
    vx, vy, vw, vh = LAYOUT.view_rect
    assert all(vx <= x < vx + vw and vy <= y < vy + vh for x, y, _ in ui.labels)
