"""Property checks on small images: where the highlight is, what ks does,
what each shading mode does to a highlight."""
from __future__ import annotations

import numpy as np

from app.model.sphere import render_sphere_truth, sphere_hits
from app.model.lighting import lights_in_eye_space
from app.model.transforms import view_matrix
from app.scene.model import Camera, Light, Material, MeshSpec, Scene
from render_checks import compare, same_triangle_neighbourhood

SPECULAR_ONLY = Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(1, 1, 1), shininess=60.0, name=None)
TIGHT = Material(ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(1, 1, 1), shininess=200.0, name=None)
SUN = Light(type="directional", direction=(-0.3, -0.5, -1.0), ambient=(0, 0, 0))
W, H = 80, 60


def sphere(level: int, **changes) -> Scene:
    base = Scene(mesh=MeshSpec(f"builtin:icosphere:{level}"), camera=Camera(eye=(0.0, 0.0, 3.0)),
                 material=SPECULAR_ONLY, lights=(SUN,), background=(0.0, 0.0, 0.0))
    return base.with_(**changes)


def r_dot_v_image(scene: Scene) -> np.ndarray:
    """R·V on the exact sphere per pixel (−inf off the sphere)."""
    hit, points, _, _ = sphere_hits(scene, W, H)
    light = lights_in_eye_space(scene.lights, view_matrix(scene.camera))[0]
    L = -light.direction
    out = np.full(W * H, -np.inf)
    centre = view_matrix(scene.camera)[:3, 3]  # the sphere's centre (the origin) in eye space
    N = (points[hit] - centre) / np.linalg.norm(points[hit] - centre, axis=1, keepdims=True)
    V = -points[hit] / np.linalg.norm(points[hit], axis=1, keepdims=True)
    R = 2.0 * N * (N @ L)[:, None] - L
    out[hit] = np.einsum("ij,ij->i", R, V)
    return out.reshape(H, W)


def test_highlight_sits_where_r_dot_v_is_one(pool):
    scene = sphere(4)
    image = pool.render(scene, W, H)[..., 0]
    brightest = np.unravel_index(np.argmax(image), image.shape)
    expected = np.unravel_index(np.argmax(r_dot_v_image(scene)), image.shape)
    assert r_dot_v_image(scene)[expected] > 0.999
    assert abs(brightest[0] - expected[0]) <= 1 and abs(brightest[1] - expected[1]) <= 1
    assert image[brightest] > 0.95


def test_raising_ks_raises_the_highlight(pool):
    dim = sphere(3, material=Material((0.1, 0.1, 0.1), (0.3, 0.3, 0.3), (0.2, 0.2, 0.2), 40.0))
    bright = dim.with_(material=Material((0.1, 0.1, 0.1), (0.3, 0.3, 0.3), (0.5, 0.5, 0.5), 40.0))
    a, b = pool.render(dim, W, H), pool.render(bright, W, H)
    peak = np.unravel_index(np.argmax(a[..., 1]), a.shape[:2])
    assert a[peak].max() < 0.9                       # not saturated: the rise can show
    assert b[peak].min() > a[peak].min() + 0.25      # 0.3 more ks at a highlight near R·V = 1
    assert (b >= a - 1e-6).all()  # nowhere darker


def test_flat_gives_one_colour_per_triangle(pool):
    scene = sphere(1, shading="flat", material=Material((0.1, 0.1, 0.1), (0.6, 0.5, 0.4), (0.5, 0.5, 0.5), 20.0))
    gpu, ref, mask = compare(pool, scene, W, H)
    inner = same_triangle_neighbourhood(ref.triangle)
    triangles = np.unique(ref.triangle[inner])
    assert len(triangles) > 20
    for t in triangles:
        colours = gpu[inner & (ref.triangle == t)]
        assert np.ptp(colours, axis=0).max() == 0.0
    # ...and neighbouring triangles differ: it is not one colour for the mesh.
    assert len({tuple(gpu[inner & (ref.triangle == t)][0]) for t in triangles}) > 10


def test_gouraud_loses_a_highlight_between_vertices(pool):
    """Aim the highlight at a face centre of a coarse sphere: Phong shows it,
    Gouraud (lit only at the far-away vertices) does not."""
    level = 1
    from app.mesh.load import load_mesh
    mesh = load_mesh(f"builtin:icosphere:{level}")
    view_dir = np.array([0.0, 0.0, 1.0])
    # The face whose centre is most towards the camera; light from the camera's side
    # mirrored about that face's normal so R·V = 1 exactly at its centre.
    centres = mesh.positions[mesh.faces].mean(axis=1)
    n = centres[np.argmax(centres @ view_dir)]
    n /= np.linalg.norm(n)
    eye = np.array([0.0, 0.0, 3.0])
    v = (eye - n) / np.linalg.norm(eye - n)
    l_dir = 2.0 * n * (n @ v) - v
    sun = Light(type="directional", direction=tuple(-l_dir), ambient=(0, 0, 0))
    phong = pool.render(sphere(level, lights=(sun,), shading="phong",
                               material=TIGHT), W, H)
    gouraud = pool.render(sphere(level, lights=(sun,), shading="gouraud",
                                 material=TIGHT), W, H)
    assert phong.max() > 0.9
    assert gouraud.max() < 0.2


def test_phong_converges_to_the_analytic_sphere(pool):
    scene = sphere(0, material=Material((0.1, 0.1, 0.1), (0.6, 0.5, 0.4), (0.8, 0.8, 0.8), 30.0))
    truth, covered = render_sphere_truth(scene, W, H)
    errors = []
    for level in range(1, 6):
        image = pool.render(scene.with_(mesh=MeshSpec(f"builtin:icosphere:{level}")), W, H)
        both = covered & (image.sum(axis=-1) > 0) & np.all(np.isfinite(image), axis=-1)
        both = both & _erode(covered)
        errors.append(np.sqrt(np.mean((image[both] - truth[both]) ** 2)))
    assert all(b < a for a, b in zip(errors, errors[1:])), errors
    assert errors[-1] < 1.0 / 255.0


def _erode(mask):
    out = mask.copy()
    for axis in (0, 1):
        for shift in (-1, 1):
            out &= np.roll(mask, shift, axis)
    return out
