"""The probe's numbers are the float64 evaluation of the spec at the probed point."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.mesh.load import load_mesh
from app.model.probe import probe_pixel
from app.model.probe_arrows import probe_arrows
from app.scene.model import Camera, Light, Lighting, Material, MeshSpec, Scene

MATERIAL = Material((0.1, 0.2, 0.3), (0.5, 0.6, 0.7), (0.8, 0.8, 0.8), 20.0)
LIGHT = Light(type="spot", position=(0.0, 0.0, 3.0), direction=(0.0, 0.0, -1.0), cutoff_deg=40.0,
              exponent=2.0, attenuation=(1.0, 0.1, 0.01), ambient=(0.2, 0.2, 0.2))
PLANE = Scene(mesh=MeshSpec("builtin:plane", normalize=False), camera=Camera(eye=(0.0, 0.0, 3.0)),
              material=MATERIAL, lights=(LIGHT,))


def test_centre_of_a_plane_facing_the_camera_and_light():
    """At the centre: N = L = V = R = +z (eye space), d = 3: every term by hand."""
    mesh = load_mesh("builtin:plane", normalize=False)
    probe = probe_pixel(PLANE, mesh, 101, 101, 50, 50)
    assert probe is not None and probe.front
    assert np.allclose(probe.position, [0.0, 0.0, -3.0], atol=1e-12)
    assert np.allclose(probe.normal, [0, 0, 1]) and np.allclose(probe.view, [0, 0, 1])
    light = probe.lights[0]
    assert np.allclose(light.L, [0, 0, 1]) and np.allclose(light.R, [0, 0, 1])
    att = 1.0 / (1.0 + 0.1 * 3.0 + 0.01 * 9.0)
    assert np.isclose(light.terms["attenuation"], att)
    assert np.isclose(light.terms["spot"], 1.0)
    assert np.allclose(light.terms["ambient"], [0.02, 0.04, 0.06])
    assert np.allclose(light.terms["diffuse"], [0.5, 0.6, 0.7])
    assert np.allclose(light.terms["specular"], [0.8, 0.8, 0.8])
    expected = np.array([0.02, 0.04, 0.06]) + att * (np.array([0.5, 0.6, 0.7]) + 0.8)
    assert np.allclose(probe.unclamped, expected) and np.allclose(probe.colour, np.minimum(expected, 1.0))
    assert np.allclose(probe.world_position, [0.0, 0.0, 0.0], atol=1e-12)


def test_off_axis_point_matches_the_formulas():
    mesh = load_mesh("builtin:plane", normalize=False)
    probe = probe_pixel(PLANE, mesh, 101, 101, 70, 40)
    P = probe.position
    L = -P / np.linalg.norm(P)                 # light at the eye: L = V
    cos_theta = -L @ np.array([0.0, 0.0, -1.0])
    assert np.isclose(probe.lights[0].terms["spot"], cos_theta ** 2)
    n_dot_l = L[2]
    R = 2 * np.array([0, 0, 1.0]) * n_dot_l - L
    assert np.isclose(probe.lights[0].terms["r_dot_v"], R @ L)
    assert np.allclose(probe.lights[0].terms["specular"], 0.8 * max(R @ L, 0) ** 20.0)


def test_background_pixel_probes_nothing():
    mesh = load_mesh("builtin:plane", normalize=False)
    assert probe_pixel(PLANE.with_(camera=Camera(eye=(0.0, 0.0, 3.0), target=(0.0, 5.0, 0.0))),
                       mesh, 31, 31, 15, 0) is None


def test_back_face_flips_the_normal_when_two_sided():
    mesh = load_mesh("builtin:plane", normalize=False)
    behind = PLANE.with_(camera=Camera(eye=(0.0, 0.0, -3.0)))
    probe = probe_pixel(behind, mesh, 51, 51, 25, 25)
    assert not probe.front and np.allclose(probe.normal, [0, 0, 1])   # eye space: towards the eye
    assert np.allclose(probe.world_normal, [0, 0, -1])
    one_sided = probe_pixel(behind.with_(two_sided=False), mesh, 51, 51, 25, 25)
    assert np.allclose(one_sided.world_normal, [0, 0, 1])


def test_emission_and_global_ambient_are_in_the_total():
    """I = emission + ka⊙global_ambient + Σ I_light: at the centre the light's
    part is the one worked out above."""
    scene = PLANE.with_(material=replace(MATERIAL, emission=(0.05, 0.0, 0.1)),
                        lighting=Lighting(global_ambient=(0.5, 0.5, 0.5)))
    probe = probe_pixel(scene, load_mesh("builtin:plane", normalize=False), 101, 101, 50, 50)
    att = 1.0 / (1.0 + 0.1 * 3.0 + 0.01 * 9.0)
    light = np.array([0.02, 0.04, 0.06]) + att * (np.array([0.5, 0.6, 0.7]) + 0.8)
    assert np.allclose(probe.unclamped, light + [0.05, 0.0, 0.1] + np.array([0.05, 0.1, 0.15]))


def test_arrows_are_n_v_and_each_lights_l_and_its_reflection():
    """R = 2(N·L)N − L, worked out here from the probe's own N and L."""
    probe = probe_pixel(PLANE, load_mesh("builtin:plane", normalize=False), 101, 101, 70, 40)
    arrows = {a.label: a for a in probe_arrows(probe)}
    assert set(arrows) == {"N", "V", "L", "R"}
    N, L = np.array([0.0, 0.0, 1.0]), -probe.position / np.linalg.norm(probe.position)
    assert np.allclose(arrows["N"].direction, N) and np.allclose(arrows["L"].direction, L)
    assert np.allclose(arrows["V"].direction, L)  # the light sits at the eye
    assert np.allclose(arrows["R"].direction, 2.0 * (N @ L) * N - L)
    assert all(np.array_equal(a.origin, probe.position) for a in arrows.values())
