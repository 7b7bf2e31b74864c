"""The plot curves equal the spec's formulas at their sample points, and the
probe marks sit on them (numpy only)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from app.model.curves import (attenuation_curve, attenuation_range, lobe_curve, probe_marks,
                                 spot_angles, spot_curve)
from app.mesh.load import load_mesh
from app.model.lighting import lights_in_eye_space, surface_terms
from app.model.probe import probe_pixel
from app.model.transforms import view_matrix
from app.scene.model import Camera, Light, Lighting, Material, MeshSpec, Scene


@pytest.mark.parametrize("abc", [(1.0, 0.0, 0.0), (1.0, 0.5, 0.25), (0.0, 0.0, 1.0), (0.2, 1.5, 0.0)])
def test_attenuation_is_one_over_the_quadratic(abc):
    a, b, c = abc
    curve = attenuation_curve(abc, 6.0)
    assert curve.x[0] == 0.0 and curve.x[-1] == pytest.approx(6.0)
    d = curve.x[1:]            # d = 0 with a = 0 saturates instead of dividing by zero
    assert np.allclose(curve.y[1:], 1.0 / (a + b * d + c * d * d), rtol=1e-12)
    assert np.all(np.isfinite(curve.y))


def test_attenuation_range_reaches_the_probed_point():
    assert attenuation_range(2.0, None) == 4.0
    assert attenuation_range(2.0, 10.0) == pytest.approx(12.5)
    assert attenuation_range(0.0, math.inf) == 1.0


@pytest.mark.parametrize("exponent", [0.0, 1.0, 2.0, 7.5, 128.0])
@pytest.mark.parametrize("cutoff", [5.0, 30.0, 60.0, 90.0])
def test_spot_curve(cutoff, exponent):
    curve = spot_curve(cutoff, exponent)
    assert curve.y[0] == 1.0                                   # θ = 0: cos 0 ^ e = 1 for any e
    inside = curve.x <= cutoff
    expected = np.cos(np.radians(curve.x[inside])) ** exponent
    assert np.allclose(curve.y[inside], expected, rtol=1e-9, atol=1e-12)
    assert np.all(curve.y[~inside] == 0.0)                     # 0 just outside δ and beyond
    just_outside = np.flatnonzero(curve.x > cutoff)[0]
    assert 0.0 < curve.x[just_outside] - cutoff <= 1e-5 * cutoff
    assert curve.x[just_outside - 1] == cutoff and np.all(np.diff(curve.x) > 0)


def test_spot_curve_without_a_cone_is_one_everywhere():
    curve = spot_curve(180.0, 10.0)
    assert curve.x[-1] == 180.0 and np.all(curve.y == 1.0)


def test_spot_angles_go_past_the_edge():
    assert spot_angles(30.0)[-1] == pytest.approx(37.5)
    assert spot_angles(2.0)[-1] == pytest.approx(7.0)
    assert spot_angles(170.0)[-1] == 180.0


@pytest.mark.parametrize("alpha", [0.0, 1.0, 10.0, 76.8])
def test_specular_lobe_is_cos_phi_to_the_alpha(alpha):
    curve = lobe_curve(alpha)
    assert curve.x[0] == -90.0 and curve.x[-1] == 90.0
    expected = np.maximum(np.cos(np.radians(curve.x)), 0.0) ** alpha
    if alpha > 0:
        expected[np.abs(curve.x) == 90.0] = 0.0                # pow0: 0^α = 0
    assert np.allclose(curve.y, expected, atol=1e-12)
    assert curve.y[len(curve.y) // 2] == 1.0                   # φ = 0


def test_probe_marks_lie_on_the_curves():
    light = Light(type="spot", position=(0.5, 0.4, 3.0), direction=(-0.1, -0.1, -1.0), cutoff_deg=35.0,
                  exponent=3.0, attenuation=(1.0, 0.2, 0.05))
    scene = Scene(mesh=MeshSpec("builtin:icosphere:3"), camera=Camera(eye=(0.0, 0.0, 3.0)), lights=(light,),
                  material=Material(shininess=20.0))
    mesh = load_mesh("builtin:icosphere:3", True, 180.0)
    probe = probe_pixel(scene, mesh, 64, 64, 36, 28)
    axis = lights_in_eye_space(scene.lights, view_matrix(scene.camera))[0].direction
    marks = probe_marks(probe, 0, axis)
    d, att = marks.attenuation
    assert att == pytest.approx(1.0 / (1.0 + 0.2 * d + 0.05 * d * d), rel=1e-12)
    theta, spot = marks.spot
    assert 0.0 < spot and spot == pytest.approx(math.cos(math.radians(theta)) ** 3.0, rel=1e-9)
    phi, lobe = marks.lobe
    assert lobe == pytest.approx(max(math.cos(math.radians(phi)), 0.0) ** 20.0, rel=1e-9, abs=1e-300)
    terms = probe.lights[0].terms
    ks_ls = np.multiply(scene.material.specular, light.specular)
    assert np.allclose(terms["specular"], ks_ls * lobe)


def test_soft_spot_curve_holds_edge_and_mark():
    """The plot once left the soft edge out: at θ = 18.09° of a 20° cone with a
    10° edge the curve read 0.904 where the point's spot factor was 0.132."""
    light = Light(type="spot", position=(0.0, 0.0, 3.0), direction=(0.0, 0.0, -1.0), cutoff_deg=20.0,
                  exponent=2.0, edge_deg=10.0)
    curve = spot_curve(20.0, 2.0, edge_deg=10.0)
    assert 10.0 in curve.x  # where the edge starts
    inside = (curve.x <= 10.0)
    assert np.allclose(curve.y[inside], np.cos(np.radians(curve.x[inside])) ** 2.0, atol=1e-12)
    assert curve.y[curve.x == 20.0][0] == pytest.approx(0.0, abs=1e-12)
    scene = Scene(mesh=MeshSpec("builtin:plane"), camera=Camera(eye=(0.0, 0.0, 3.0)), lights=(light,))
    mesh = load_mesh("builtin:plane", True, 180.0)
    axis = lights_in_eye_space(scene.lights, view_matrix(scene.camera))[0].direction
    checked = 0
    for column in range(32, 64, 2):
        probe = probe_pixel(scene, mesh, 64, 64, column, 32)
        if probe is None:
            continue
        theta, spot = probe_marks(probe, 0, axis).spot
        if 10.0 < theta < 20.0:  # on the soft edge: between the curve's samples, so interpolated
            assert np.interp(theta, curve.x, curve.y) == pytest.approx(spot, abs=2e-3), theta
            checked += 1
    assert checked >= 2


def test_under_blinn_the_lobe_mark_is_n_dot_h_to_the_alpha():
    light = Light(type="point", position=(0.5, 0.4, 3.0))
    scene = Scene(mesh=MeshSpec("builtin:icosphere:3"), camera=Camera(eye=(0.0, 0.0, 3.0)), lights=(light,),
                  material=Material(shininess=20.0), lighting=Lighting(specular="blinn"))
    mesh = load_mesh("builtin:icosphere:3", True, 180.0)
    probe = probe_pixel(scene, mesh, 64, 64, 36, 28)
    axis = lights_in_eye_space(scene.lights, view_matrix(scene.camera))[0].direction
    terms = probe.lights[0].terms
    phi, lobe = probe_marks(probe, 0, axis, blinn=True).lobe
    assert phi == pytest.approx(math.degrees(math.acos(float(terms["n_dot_h"]))), rel=1e-12)
    assert lobe == pytest.approx(float(terms["n_dot_h"]) ** 20.0, rel=1e-12)
    ks_ls = np.multiply(scene.material.specular, light.specular)
    assert np.allclose(terms["specular"], ks_ls * lobe)
    assert float(terms["r_dot_v"]) ** 20.0 != pytest.approx(lobe, rel=1e-3)  # (R·V)^α differs
    # Without the flag the mark's angle is R·V's (the lobe is the model's either way).
    assert probe_marks(probe, 0, axis).lobe[0] == pytest.approx(math.degrees(math.acos(float(terms["r_dot_v"]))))


def test_lobe_mark_not_cut_on_dark_side():
    # A point lit from behind (N·L = -0.2) whose R·V is 0.9: the model's own
    # terms there, without and with the mistake, as the probe carries them.
    """With specular everywhere the lobe mark is not cut on the dark side."""
    N = np.array([[0.0, 0.0, 1.0]])
    L = np.array([[math.sqrt(1.0 - 0.04), 0.0, -0.2]])
    R = 2.0 * N * -0.2 - L
    V = 0.9 * R + math.sqrt(1.0 - 0.81) * np.array([[0.0, 1.0, 0.0]])
    light, material = Light(type="point"), Material(shininess=10.0)

    def probe_with(mistakes):
        t = surface_terms(light, material, N, L, V, np.ones(1), mistakes=mistakes)
        terms = {"attenuation": 1.0, "spot": 1.0, **{k: t[k][0] for k in ("n_dot_l", "r_dot_v", "n_dot_h", "lobe")}}
        probe = type("P", (), {})()
        probe.lights = [type("L", (), {"terms": terms, "distance": 2.0, "L": L[0]})()]
        return probe

    axis = np.array([0.0, 0.0, -1.0])
    assert probe_marks(probe_with(()), 0, axis).lobe[1] == 0.0
    assert probe_marks(probe_with(("specular_everywhere",)), 0, axis).lobe[1] == pytest.approx(0.9 ** 10)
