"""GPU renders against the independent float64 evaluation of the spec, pixel by
pixel on interior pixels, within 2/255."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.scene.model import Camera, Light, MeshSpec, Scene, Transform
from render_checks import assert_matches_reference

SHADINGS = ("flat", "gouraud", "phong")

POINT = Light(type="point", position=(1.5, 1.2, 2.0), attenuation=(1.0, 0.05, 0.02))
DIRECTIONAL = Light(type="directional", direction=(-0.5, -0.4, -1.0), diffuse=(0.9, 0.8, 0.7))
SPOT = Light(type="spot", position=(0.3, 0.8, 2.5), direction=(-0.1, -0.3, -1.0), cutoff_deg=22.0,
             exponent=6.0, attenuation=(0.8, 0.1, 0.0))
LIGHTS = {"point": POINT, "directional": DIRECTIONAL, "spot": SPOT}
# The shiny default (emerald, α = 76.8) makes a highlight that flat/Gouraud get
# very wrong against Phong but that each mode must still compute exactly.
SPHERE = Scene(mesh=MeshSpec("builtin:icosphere:2"), camera=Camera(eye=(0.0, 0.0, 3.2)))
PLANE = Scene(mesh=MeshSpec("builtin:plane"), camera=Camera(eye=(0.0, 0.0, 2.2)))


@pytest.mark.parametrize("shading", SHADINGS)
@pytest.mark.parametrize("kind", LIGHTS)
def test_sphere_one_light(pool, shading, kind):
    assert_matches_reference(pool, SPHERE.with_(shading=shading, lights=(LIGHTS[kind],)))


@pytest.mark.parametrize("shading", SHADINGS)
def test_sphere_several_lights(pool, shading):
    red = Light(type="point", position=(-2.0, 0.5, 1.0), diffuse=(1.0, 0.2, 0.2), ambient=(0.05, 0.0, 0.0))
    scene = SPHERE.with_(shading=shading, lights=(POINT, DIRECTIONAL, SPOT, red))
    assert_matches_reference(pool, scene)


@pytest.mark.parametrize("shading", SHADINGS)
@pytest.mark.parametrize("kind", LIGHTS)
@pytest.mark.parametrize("side", ("front", "back"))
@pytest.mark.parametrize("two_sided", (True, False))
def test_plane_sides(pool, tmp_path, shading, kind, side, two_sided):
    """Front and back of a plane; lights on the side the camera looks from.
    Flat shading uses a two-triangle square (the built-in plane is a fine grid
    whose triangles are too small to have interior pixels at this size)."""
    z = 1.0 if side == "front" else -1.0
    plane = PLANE
    if shading == "flat":
        quad = tmp_path / "quad.obj"
        quad.write_text("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n")
        plane = PLANE.with_(mesh=MeshSpec(str(quad)))
    light = LIGHTS[kind]
    light = replace(light, position=(*light.position[:2], z * light.position[2]),
                    direction=(*light.direction[:2], z * light.direction[2]))
    scene = plane.with_(shading=shading, two_sided=two_sided, lights=(light,),
                        camera=Camera(eye=(0.3, 0.2, 2.2 * z)))
    gpu, ref, mask = assert_matches_reference(pool, scene, min_pixels=400)
    lit = ref.colour[mask].max()
    if side == "back" and not two_sided:
        # Lit with the normal as given (+z) from behind: ambient only.
        assert lit < 0.06
    else:
        assert lit > 0.3


@pytest.mark.parametrize("shading", SHADINGS)
def test_scaled_rotated_model(pool, shading):
    """Non-uniform scale with rotation: the normal matrix must be the inverse transpose."""
    scene = SPHERE.with_(shading=shading, lights=(POINT, DIRECTIONAL),
                         transform=Transform(translate=(0.1, -0.1, 0.0), rotate_deg=(25.0, 40.0, 10.0),
                                             scale=(1.3, 0.6, 0.9)))
    assert_matches_reference(pool, scene)


@pytest.mark.parametrize("shading", SHADINGS)
def test_mirroring_transform(pool, shading):
    """A mirroring scale swaps which side is the front (scene-format.md), the
    same way in every mode: the sphere's outside, now wound clockwise on screen,
    is a back face. Two-sided lighting flips its normal inwards, so the side
    facing the light shows ambient only; one-sided lighting lights it with the
    normal as given, as if unmirrored (the icosphere is symmetric in x)."""
    plain = SPHERE.with_(shading=shading, lights=(POINT,))
    mirrored = plain.with_(transform=Transform(scale=(-1.0, 1.0, 1.0)))
    lit, _, mask = assert_matches_reference(pool, plain)
    inside_out, _, _ = assert_matches_reference(pool, mirrored)
    ambient = np.multiply(SPHERE.material.ambient, POINT.ambient)
    facing_light = mask & (lit[..., 1] > 0.3)
    assert facing_light.sum() > 100
    assert np.allclose(inside_out[facing_light], ambient, atol=1.0 / 255)
    one_sided, _, _ = assert_matches_reference(pool, mirrored.with_(two_sided=False))
    plain_one_sided = pool.render(plain.with_(two_sided=False), 96, 72)
    assert np.abs(one_sided - plain_one_sided)[mask].max() <= 2.0 / 255


@pytest.mark.parametrize("shading", SHADINGS)
def test_headlight(pool, shading):
    """A camera-space spot follows the camera: moving the eye keeps the image centred lit."""
    headlight = Light(type="spot", space="camera", position=(0.0, 0.0, 0.0), direction=(0.0, 0.0, -1.0),
                      cutoff_deg=15.0, exponent=2.0)
    for eye in ((0.0, 0.0, 3.2), (2.0, 1.0, 2.2)):
        scene = SPHERE.with_(shading=shading, lights=(headlight,), camera=Camera(eye=eye))
        gpu, ref, mask = assert_matches_reference(pool, scene)
        assert gpu[36, 48].max() > 0.3  # the centre of the view is always lit


@pytest.mark.parametrize("shading", SHADINGS)
def test_8bit_output_is_the_rounded_reference(pool, shading):
    """The saved picture: round(255·I) per channel, within 2 levels inside."""
    from render_checks import compare
    scene = SPHERE.with_(shading=shading, lights=(POINT, SPOT))
    _, ref, mask = compare(pool, scene)
    image = pool.render(scene, 96, 72, float_target=False)
    assert image.dtype == np.uint8
    expected = np.round(255.0 * ref.colour)
    assert np.abs(image.astype(float) - expected)[mask].max() <= 2


def test_reference_detects_a_wrong_render(pool):
    """The comparison can fail: a scene rendered with another light does not match."""
    scene = SPHERE.with_(lights=(POINT,))
    other = SPHERE.with_(lights=(Light(type="point", position=(1.6, 1.2, 2.0)),))
    from render_checks import compare
    gpu, _, _ = compare(pool, other)
    _, ref, mask = compare(pool, scene)
    assert np.abs(gpu - ref.colour)[mask].max() > 2.0 / 255.0
