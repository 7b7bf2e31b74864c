"""`lighting: "opengl1"` with Gouraud shading against a real OpenGL 1.x:
Mesa's fixed-function lighting (glLight/glMaterial/glLightModel, GL 1.5
§2.14.1) drawing the same mesh with the same matrices, in a compatibility
context in its own process (tests/fixed_function_gl.py). Pixels away from
silhouettes and cone edges agree within 2/255: both are float32 Gouraud
colours rounded to 8 bits, by different code."""
from __future__ import annotations

import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from app.model.transforms import model_matrix, projection_matrix
from app.scene.lighting import switch_to_opengl1
from app.scene.materials import load_preset
from app.scene.model import OPENGL1, Camera, Light, Material, MeshSpec, Scene, Transform
from eye_space import view_of
from render_checks import interior_mask, prepared, reference
from repo_paths import TESTS

W, H = 96, 72
TOLERANCE_LEVELS = 2
SCRIPT = TESTS / "fixed_function_gl.py"

POINT = Light(type="point", position=(1.5, 1.2, 2.0), attenuation=(1.0, 0.05, 0.02), ambient=(0.1, 0.05, 0.0))
DIRECTIONAL = Light(type="directional", direction=(-0.5, -0.4, -1.0), diffuse=(0.9, 0.8, 0.7))
SPOT = Light(type="spot", position=(0.3, 0.8, 2.5), direction=(-0.1, -0.3, -1.0), cutoff_deg=22.0,
             exponent=6.0, attenuation=(0.8, 0.1, 0.0), ambient=(0.3, 0.3, 0.3))
GLOWING = Material(ambient=(0.2, 0.1, 0.05), diffuse=(0.5, 0.4, 0.3), specular=(0.7, 0.7, 0.7),
                   shininess=20.0, emission=(0.05, 0.0, 0.1), name=None)
SPHERE = Scene(mesh=MeshSpec("builtin:icosphere:2"), shading="gouraud", lighting=OPENGL1,
               camera=Camera(eye=(0.0, 0.0, 3.2)), material=GLOWING)


def fixed_function_inputs(scene: Scene, mesh) -> dict:
    """What glLight is handed: each light's position and direction as the scene
    gives them, with GL_MODELVIEW the view matrix (built by the test, from eye,
    target and up) for a world light and the identity for a camera light, so
    OpenGL itself moves world lights to eye space."""
    view = view_of(scene.camera)
    lights, m = scene.lights, scene.material
    return {
        "positions": mesh.positions, "normals": mesh.normals, "faces": mesh.faces,
        "model_view": view @ model_matrix(scene.transform) @ mesh.to_object, "view": view,
        "projection": projection_matrix(scene.camera, W, H), "width": W, "height": H,
        "background": scene.background, "two_sided": scene.two_sided,
        "ambient": m.ambient, "diffuse": m.diffuse, "specular": m.specular, "emission": m.emission,
        "shininess": m.shininess, "global_ambient": scene.lighting.global_ambient,
        "light_in_world": [light.space == "world" for light in lights],
        "light_position": [(*np.negative(l.direction), 0.0) if l.type == "directional" else (*l.position, 1.0)
                           for l in lights],
        "spot_direction": [l.direction if l.type == "spot" else (0.0, 0.0, -1.0) for l in lights],
        "spot_cutoff": [l.cutoff_deg if l.type == "spot" else 180.0 for l in lights],
        "spot_exponent": [l.exponent if l.type == "spot" else 0.0 for l in lights],
        "attenuation": [l.attenuation for l in lights],
        "light_ambient": [l.ambient for l in lights],
        "light_diffuse": [l.diffuse for l in lights],
        "light_specular": [l.specular for l in lights],
    }


def mesa_fixed_function(scene: Scene, mesh, tmp_path: Path) -> np.ndarray:
    source, out = tmp_path / "scene.npz", tmp_path / "fixed.npy"
    np.savez(source, **{k: np.asarray(v) for k, v in fixed_function_inputs(scene, mesh).items()})
    done = subprocess.run([sys.executable, str(SCRIPT), str(source), str(out)], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "Mesa" in done.stdout, done.stdout  # a real Mesa compatibility context drew it
    return np.load(out)


def assert_equals_fixed_function(pool, scene: Scene, tmp_path: Path, min_pixels: int = 300):
    mesh = prepared(scene)
    ours = pool.render(scene, W, H, float_target=False).astype(int)
    theirs = mesa_fixed_function(scene, mesh, tmp_path).astype(int)
    mask = interior_mask(scene, reference(scene, mesh, W, H), mesh)
    assert mask.sum() >= min_pixels
    worst = np.abs(ours - theirs)[mask].max()
    assert worst <= TOLERANCE_LEVELS, f"{worst} levels from Mesa's fixed-function lighting"
    return ours, theirs, mask


@pytest.mark.parametrize("lights", [(POINT,), (DIRECTIONAL,), (SPOT,), (POINT, DIRECTIONAL, SPOT)],
                         ids=["point", "directional", "spot", "three"])
def test_opengl1_gouraud_equals_mesa(pool, tmp_path, lights):
    scene = SPHERE.with_(lights=lights, transform=Transform(rotate_deg=(20.0, 30.0, 0.0), scale=(1.2, 0.8, 1.0)))
    ours, theirs, mask = assert_equals_fixed_function(pool, scene, tmp_path)
    assert ours[mask].max() > 100  # lit, not just ambient


def test_turned_camera_world_and_camera_lights_equal_mesa(pool, tmp_path):
    """A translated, rolled camera looking in from the side: OpenGL moves the
    world lights with its own GL_MODELVIEW; a camera light stays put."""
    headlight = Light(type="spot", space="camera", position=(0.2, 0.0, 0.0), direction=(0.0, 0.1, -1.0),
                      cutoff_deg=25.0, exponent=3.0)
    camera = Camera(eye=(1.9, 1.1, 2.3), target=(0.1, -0.1, 0.0), up=(0.3, 1.0, 0.1))
    scene = SPHERE.with_(lights=(POINT, DIRECTIONAL, SPOT, headlight), camera=camera)
    ours, _, mask = assert_equals_fixed_function(pool, scene, tmp_path)
    assert ours[mask].max() > 100


@pytest.mark.parametrize("two_sided", (True, False))
def test_back_faces_equal_mesa(pool, tmp_path, two_sided):
    """The back of a plane: GL_LIGHT_MODEL_TWO_SIDE flips the normal as two_sided does."""
    light = replace(POINT, position=(0.5, 0.4, -2.0))
    scene = SPHERE.with_(mesh=MeshSpec("builtin:plane"), lights=(light,), two_sided=two_sided,
                         camera=Camera(eye=(0.3, 0.2, -2.2)))
    assert_equals_fixed_function(pool, scene, tmp_path, min_pixels=1000)


def test_classic_preset_switched_to_opengl1_equals_mesa(pool, tmp_path):
    """A classic material as teapots.c shows it: global ambient 0.2, lights' ambient 0."""
    scene, note = switch_to_opengl1(Scene(mesh=MeshSpec("builtin:icosphere:2"), shading="gouraud",
                                          material=load_preset("gold"), camera=Camera(eye=(0.0, 0.0, 3.2))))
    assert "ambient" in note
    assert_equals_fixed_function(pool, scene, tmp_path)


def test_comparison_can_fail(pool, tmp_path):
    """The lecture's model is not OpenGL 1.x: the same check on it finds a difference."""
    scene = SPHERE.with_(lights=(POINT,))
    mesh = prepared(scene)
    theirs = mesa_fixed_function(scene, mesh, tmp_path).astype(int)
    lecture = pool.render(scene.with_(lighting=replace(OPENGL1, specular="phong")), W, H, float_target=False)
    assert np.abs(lecture.astype(int) - theirs).max() > 10
