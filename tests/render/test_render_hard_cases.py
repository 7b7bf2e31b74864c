"""Numerical hard cases, each with an expected result, and never a NaN or Inf
in a float32 framebuffer (an 8-bit one would hide them)."""
from __future__ import annotations

import warnings
from dataclasses import replace

import numpy as np
import pytest

from app.scene.model import Camera, Light, Material, MeshSpec, Scene, Transform
from render_checks import assert_matches_reference, compare

W, H = 64, 48
GREY = Material(ambient=(0.2, 0.2, 0.2), diffuse=(0.6, 0.6, 0.6), specular=(0.5, 0.5, 0.5), shininess=30.0, name=None)
PLANE = Scene(mesh=MeshSpec("builtin:plane"), camera=Camera(eye=(0.0, 0.0, 2.2)), material=GREY,
              background=(0.0, 0.0, 0.0))
SPHERE = PLANE.with_(mesh=MeshSpec("builtin:icosphere:3"), camera=Camera(eye=(0.0, 0.0, 3.0)))
POINT = Light(type="point", position=(0.5, 0.6, 1.5))
AMBIENT = 0.2 * 0.2  # ka · La


def finite_render(pool, scene):
    image = pool.render(scene, W, H)
    assert np.isfinite(image).all()
    return image


def covered(image, background=0.0):
    return np.any(image != background, axis=-1)


@pytest.mark.parametrize("alpha", [0.0, 1e-4, 1.0, 128.0, 5000.0])
@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_shininess_extremes_match_reference(pool, alpha, shading):
    assert_matches_reference(pool, SPHERE.with_(shading=shading, lights=(POINT,),
                                                material=replace(GREY, shininess=alpha)))


def test_alpha_zero_is_a_constant_specular_on_the_lit_side(pool):
    only_specular = Material((0, 0, 0), (0, 0, 0), (0.5, 0.5, 0.5), 0.0, None)
    sun = Light(type="directional", direction=(0.0, 0.0, -1.0), ambient=(0, 0, 0))
    image = finite_render(pool, SPHERE.with_(material=only_specular, lights=(sun,)))
    on_sphere = image[covered(image)]
    assert np.allclose(on_sphere, 0.5, atol=1e-6)  # every visible point faces this light


def test_n_dot_l_exactly_zero_gives_ambient(pool):
    """A directional light travelling along the plane: N·L = 0, ambient only."""
    along = Light(type="directional", direction=(1.0, 0.0, 0.0))
    image = finite_render(pool, PLANE.with_(lights=(along,)))
    assert np.allclose(image[covered(image)], AMBIENT, atol=1e-6)


def test_grazing_light_matches_reference(pool):
    grazing = Light(type="directional", direction=(1.0, 0.0, -1e-3))
    gpu, ref, mask = assert_matches_reference(pool, PLANE.with_(lights=(grazing,)), min_pixels=400)
    assert gpu[mask].max() < AMBIENT + 0.01  # barely lit


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_light_on_the_surface(pool, shading):
    """A point light lying in the plane: N·L = 0 everywhere but at its foot."""
    on_plane = Light(type="point", position=(0.2, 0.1, 0.0))
    image = finite_render(pool, PLANE.with_(shading=shading, lights=(on_plane,)))
    assert np.allclose(image[covered(image)], AMBIENT, atol=2.0 / 255)


def test_light_on_the_sphere_surface_matches_reference(pool):
    on_sphere = Light(type="point", position=(0.0, 0.0, 1.0), attenuation=(0.0, 0.0, 1.0))
    assert_matches_reference(pool, SPHERE.with_(lights=(on_sphere,)))


def test_attenuation_without_constant_term_saturates(pool):
    """a = 0 with the light just above the plane: near it the light saturates to 1."""
    close = Light(type="point", position=(0.0, 0.0, 0.01), attenuation=(0.0, 0.0, 1.0))
    gpu, ref, mask = assert_matches_reference(pool, PLANE.with_(lights=(close,)), min_pixels=400)
    h, w = gpu.shape[:2]
    assert gpu[h // 2, w // 2].min() == 1.0


def test_huge_quadratic_attenuation_leaves_ambient(pool):
    dark = Light(type="point", position=(0.5, 0.6, 1.5), attenuation=(1.0, 0.0, 1e30))
    image = finite_render(pool, SPHERE.with_(lights=(dark,)))
    assert np.allclose(image[covered(image)], AMBIENT, atol=1e-6)


def test_attenuation_beyond_float32_stays_finite(pool):
    dark = Light(type="point", position=(0.5, 0.6, 1.5), attenuation=(1e300, 1e300, 1e300))
    image = finite_render(pool, SPHERE.with_(lights=(dark,)))
    assert np.allclose(image[covered(image)], AMBIENT, atol=1e-6)


def spot(**changes) -> Light:
    return replace(Light(type="spot", position=(0.0, 0.0, 1.0), direction=(0.0, 0.0, -1.0)), **changes)


@pytest.mark.parametrize("cutoff, exponent", [(90.0, 0.0), (90.0, 3.0), (30.0, 0.0), (30.0, 2000.0),
                                              (180.0, 0.0), (180.0, 50.0), (5.0, 1.0)])
def test_spot_cone_and_exponent_match_reference(pool, cutoff, exponent):
    assert_matches_reference(pool, PLANE.with_(lights=(spot(cutoff_deg=cutoff, exponent=exponent),)),
                             min_pixels=400)


def test_no_cone_is_a_point_light(pool):
    """cutoff 180 means spot factor 1 everywhere, whatever the exponent."""
    as_spot = finite_render(pool, PLANE.with_(lights=(spot(cutoff_deg=180.0, exponent=50.0),)))
    as_point = finite_render(pool, PLANE.with_(lights=(Light(type="point", position=(0.0, 0.0, 1.0)),)))
    assert np.array_equal(as_spot, as_point)


def test_cone_of_90_degrees_lights_the_whole_half_space(pool):
    image = finite_render(pool, PLANE.with_(lights=(spot(cutoff_deg=90.0, exponent=0.0),)))
    assert image[covered(image)].min() > AMBIENT + 0.05


def test_spot_exponent_2000_is_a_pinpoint(pool):
    image = finite_render(pool, PLANE.with_(lights=(spot(cutoff_deg=30.0, exponent=2000.0),)))
    lit = image[..., 1] > AMBIENT + 0.02
    assert lit[H // 2, W // 2] and 0 < lit.sum() < 60


def test_outside_the_cone_is_ambient(pool):
    narrow = spot(cutoff_deg=5.0, exponent=0.0, position=(0.0, 0.0, 1.0), direction=(0.0, 1.0, -1.0))
    image = finite_render(pool, PLANE.with_(lights=(narrow,)))
    assert np.allclose(image[H // 2, W // 2], AMBIENT, atol=1e-6)


def test_zero_exponent_at_the_cone_edge(pool):
    """0^0 = 1 in the spot factor: a 90° cone with exponent 0 lights grazing points too."""
    low = spot(cutoff_deg=90.0, exponent=0.0, position=(0.0, 0.0, 0.5))
    assert_matches_reference(pool, SPHERE.with_(lights=(low,)))


def write_obj(path, vertices, faces, normals=None):
    lines = ["v %.17g %.17g %.17g" % tuple(v) for v in vertices]
    if normals is not None:
        lines += ["vn %.17g %.17g %.17g" % tuple(n) for n in normals]
        lines += ["f " + " ".join(f"{i + 1}//{i + 1}" for i in face) for face in faces]
    else:
        lines += ["f " + " ".join(str(i + 1) for i in face) for face in faces]
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def sphere_arrays(level=3):
    from app.mesh.load import load_mesh
    mesh = load_mesh(f"builtin:icosphere:{level}")
    return mesh.positions, mesh.faces, mesh.normals


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_mesh_far_from_the_origin_renders_as_at_the_origin(pool, tmp_path, shading):
    """1e5 from the origin, not normalised: re-centring in float64 keeps float32 exact."""
    v, f, n = sphere_arrays()
    offset = np.array([1e5, -2e5, 1e5])
    far = write_obj(tmp_path / "far.obj", v + offset, f, n)
    near = write_obj(tmp_path / "near.obj", v, f, n)
    light = Light(type="point", position=(1.5, 1.2, 2.0))
    at_origin = SPHERE.with_(shading=shading, mesh=MeshSpec(near, normalize=False), lights=(light,))
    moved = at_origin.with_(mesh=MeshSpec(far, normalize=False),
                            camera=Camera(eye=tuple(offset + (0, 0, 3)), target=tuple(offset)),
                            lights=(replace(light, position=tuple(offset + light.position)),))
    a, b = finite_render(pool, at_origin), finite_render(pool, moved)
    assert np.abs(a - b).max() <= 1.0 / 255
    assert covered(a).mean() > 0.2


@pytest.mark.parametrize("normalize", [True, False])
def test_tiny_mesh_renders_as_a_unit_one(pool, tmp_path, normalize):
    """A mesh at 1e-6 scale, normalised, or scaled back up by its transform."""
    v, f, n = sphere_arrays()
    tiny = write_obj(tmp_path / "tiny.obj", v * 1e-6, f)  # no normals: computed at that scale
    unit = write_obj(tmp_path / "unit.obj", v, f)
    scale = (1.0, 1.0, 1.0) if normalize else (1e6, 1e6, 1e6)
    big = SPHERE.with_(mesh=MeshSpec(unit, normalize=normalize), lights=(POINT,))
    small = big.with_(mesh=MeshSpec(tiny, normalize=normalize), transform=Transform(scale=scale))
    a, b = finite_render(pool, big), finite_render(pool, small)
    assert np.abs(a - b).max() <= 1.0 / 255
    assert covered(a).mean() > 0.2


def test_a_denormal_triangle_is_lit_as_a_small_one(pool, tmp_path):
    """Coordinates of 1e-320 (denormal) once gave NaN normals and RuntimeWarnings:
    the triangle was drawn ambient only, where one at 1e-30 is lit."""
    triangle = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], float)
    pictures = []
    for size in (1e-30, 1e-320):
        path = write_obj(tmp_path / f"{size:g}.obj", triangle * size, np.array([[0, 1, 2]]))
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            pictures.append(finite_render(pool, PLANE.with_(mesh=MeshSpec(path), lights=(POINT,))))
    lit, denormal = pictures
    assert covered(lit).mean() > 0.1 and lit.max() > 2 * AMBIENT
    # The same picture, but for the few bits a denormal coordinate has.
    assert np.abs(denormal - lit).max() <= 1.0 / 255


def test_zero_and_unnormalised_normals_in_a_file(pool, tmp_path):
    """Unnormalised normals light as their unit version; a zero normal makes its
    corner ambient-only, and nothing becomes NaN."""
    v = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
    f = [[0, 1, 2], [0, 2, 3]]
    unit = write_obj(tmp_path / "unit.obj", v, f, np.tile([0.0, 0.0, 1.0], (4, 1)))
    long = write_obj(tmp_path / "long.obj", v, f, np.tile([0.0, 0.0, 7.5], (4, 1)))
    zero_corner = write_obj(tmp_path / "zero.obj", v, f, [[0, 0, 0], [0, 0, 1], [0, 0, 1], [0, 0, 1]])
    light = Light(type="point", position=(0.0, 0.0, 1.0))
    scene = PLANE.with_(lights=(light,), mesh=MeshSpec(unit), shading="gouraud")
    a = finite_render(pool, scene)
    b = finite_render(pool, scene.with_(mesh=MeshSpec(long)))
    assert np.array_equal(a, b)
    for shading in ("gouraud", "phong"):
        gpu, ref, mask = assert_matches_reference(pool, scene.with_(mesh=MeshSpec(zero_corner), shading=shading),
                                                  min_pixels=400)
    # Gouraud: towards the zero corner (bottom left) the colour falls to ambient.
    image = finite_render(pool, scene.with_(mesh=MeshSpec(zero_corner), shading="gouraud"))
    h, w = image.shape[:2]
    rows, cols = np.nonzero(covered(image))
    corner = image[rows.max(), cols.min()]
    assert corner.max() < image[h // 2, w // 2].max() * 0.5


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_a_point_without_a_normal_is_clamped_too(pool, tmp_path, shading):
    """Zero normals everywhere: only the ambient ka·La = 1 · 3 is left, and the
    final colour clamps it to 1 (the float target would show 3)."""
    v = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
    flat_out = write_obj(tmp_path / "none.obj", v, [[0, 1, 2], [0, 2, 3]], np.zeros((4, 3)))
    scene = PLANE.with_(mesh=MeshSpec(flat_out), shading=shading, material=replace(GREY, ambient=(1.0, 1.0, 1.0)),
                        lights=(replace(POINT, ambient=(3.0, 3.0, 3.0)),))
    image = finite_render(pool, scene)
    lit = covered(image)
    assert lit.sum() > 400 and np.all(image[lit] == 1.0)


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_thin_sheet_whose_normal_passes_through_zero(pool, tmp_path, shading):
    """A double-sided strip with normals +z on the left edge and −z on the right:
    the interpolated normal passes through zero along the middle. Left lit, right
    dark (seen from the front with its normal pointing away), finite everywhere."""
    v = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
    n = np.array([[0, 0, 1], [0, 0, -1], [0, 0, -1], [0, 0, 1]], float)
    sheet = write_obj(tmp_path / "sheet.obj", v, [[0, 1, 2], [0, 2, 3]], n)
    scene = PLANE.with_(mesh=MeshSpec(sheet), shading=shading,
                        lights=(Light(type="directional", direction=(0.0, 0.0, -1.0)),))
    gpu, ref, mask = compare(pool, scene)
    assert np.isfinite(gpu).all()
    h, w = gpu.shape[:2]
    cols = np.arange(w)
    away_from_middle = np.abs(cols - (w - 1) / 2.0) > 2
    check = mask & away_from_middle[None, :]
    assert np.abs(gpu - ref.colour)[check].max() <= 2.0 / 255
    row = gpu[h // 2, covered(gpu)[h // 2]]
    assert row[len(row) // 4].max() > 0.3          # normal towards the light
    if shading == "phong":   # normal away from the light: ambient only
        assert np.allclose(row[3 * len(row) // 4], AMBIENT, atol=1e-6)
    else:                    # vertex colours lit | ambient, interpolated across
        assert (np.diff(row[:, 1]) <= 1e-6).all() and row[-1, 1] < row[0, 1] - 0.3
