"""The probe's new terms: H and N·H, the edge factor, emission, global ambient,
and the value before and after sRGB, at a point where each is known by hand."""
from __future__ import annotations

import numpy as np

from app.mesh.load import load_mesh
from app.model.output import srgb_encode
from app.model.probe import probe_pixel
from app.scene.model import Camera, Light, Lighting, Material, MeshSpec, Scene

MATERIAL = Material((0.1, 0.2, 0.3), (0.3, 0.3, 0.3), (0.4, 0.4, 0.4), 8.0, emission=(0.05, 0.0, 0.02))
LIGHT = Light(type="point", position=(1.0, 0.0, 3.0), ambient=(0.1, 0.1, 0.1))
PLANE = Scene(mesh=MeshSpec("builtin:plane", normalize=False), camera=Camera(eye=(0.0, 0.0, 3.0)),
              material=MATERIAL, lights=(LIGHT,),
              lighting=Lighting(specular="blinn", global_ambient=(0.2, 0.4, 0.0), output="srgb"))
MESH = load_mesh("builtin:plane", normalize=False)


def test_blinn_halfway_vector_emission_global_ambient_and_srgb():
    probe = probe_pixel(PLANE, MESH, 101, 101, 50, 50)   # the centre: P = (0, 0, -3), N = V = +z
    light = probe.lights[0]
    L = np.array([1.0, 0.0, 3.0]) / np.sqrt(10.0)
    H = (L + [0, 0, 1]) / np.linalg.norm(L + [0, 0, 1])
    assert np.allclose(light.L, L) and np.allclose(light.H, H)
    assert np.isclose(light.terms["n_dot_h"], H[2])
    assert np.allclose(light.terms["specular"], 0.4 * H[2] ** 8.0)
    assert np.isclose(light.terms["edge"], 1.0)
    assert np.allclose(probe.emission, (0.05, 0.0, 0.02))
    assert np.allclose(probe.global_ambient, (0.02, 0.08, 0.0))
    expected = (np.array([0.05, 0.0, 0.02]) + [0.02, 0.08, 0.0] + [0.01, 0.02, 0.03]
                + 0.3 * L[2] + 0.4 * H[2] ** 8.0)
    assert np.allclose(probe.unclamped, expected)
    assert np.allclose(probe.colour, np.clip(expected, 0, 1))
    assert np.allclose(probe.written, srgb_encode(np.clip(expected, 0, 1)))
    assert not np.allclose(probe.written, probe.colour)


def test_soft_edge_factor_is_the_smoothstep():
    """A spot straight down at the plane; the probed point sits at θ between
    γ = cutoff − edge and δ = cutoff, where the edge factor is t²(3 − 2t)."""
    spot = Light(type="spot", position=(0.0, 0.0, 1.0), direction=(0.0, 0.0, -1.0), cutoff_deg=40.0,
                 edge_deg=20.0)
    scene = PLANE.with_(lights=(spot,), lighting=Lighting())
    probe = probe_pixel(scene, MESH, 101, 101, 70, 50)
    to_point = probe.position - np.array([0.0, 0.0, -2.0])      # the light in eye space is at z = -2
    cos_theta = to_point[2] / -np.linalg.norm(to_point)
    cos_delta, cos_gamma = np.cos(np.radians(40.0)), np.cos(np.radians(20.0))
    assert cos_delta < cos_theta < cos_gamma
    t = (cos_theta - cos_delta) / (cos_gamma - cos_delta)
    edge = probe.lights[0].terms["edge"]
    assert np.isclose(edge, t * t * (3 - 2 * t)) and 0.0 < edge < 1.0
    assert np.isclose(probe.lights[0].terms["spot"], edge)       # exponent 0
    assert np.allclose(probe.written, probe.colour)              # linear output
