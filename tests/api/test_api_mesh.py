"""The scripting API with a mesh held in memory: drawn exactly as the same
mesh written to an OBJ file; bad arrays refused in one line; PNGs that carry
their scene; a closed renderer that says so."""
from __future__ import annotations

import numpy as np
import pytest
import trimesh

import app
from app.mesh.errors import MeshError
from app.render.context import ContextError

SIZE = (96, 72)
SCENE = app.Scene(image=app.ImageSize(*SIZE), shading="gouraud",
                  lights=(app.Light(type="spot", position=(1.5, 2.0, 2.5), direction=(-0.5, -0.7, -1.0),
                                    cutoff_deg=40.0, exponent=4.0),),
                  camera=app.Camera(eye=(0.4, 0.9, 2.6)))


def bumpy_sphere(rings=10, segments=16):
    """A UV sphere with a wobbly radius (so computed and given normals differ),
    built here by hand: poles plus rings, counter-clockwise outside."""
    theta = np.linspace(0, np.pi, rings + 1)[1:-1]
    phi = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    radius = 1 + 0.15 * np.sin(3 * p) * np.sin(2 * t)
    ring = np.stack([radius * np.sin(t) * np.cos(p), radius * np.cos(t), radius * np.sin(t) * np.sin(p)], -1)
    positions = np.vstack([[0, 1, 0], ring.reshape(-1, 3), [0, -1, 0]])
    at = lambda r, s: 1 + r * segments + s % segments  # noqa: E731
    faces = [[0, at(0, s + 1), at(0, s)] for s in range(segments)]
    for r in range(rings - 2):
        for s in range(segments):
            faces += [[at(r, s), at(r, s + 1), at(r + 1, s)], [at(r, s + 1), at(r + 1, s + 1), at(r + 1, s)]]
    last = len(positions) - 1
    faces += [[last, at(rings - 2, s), at(rings - 2, s + 1)] for s in range(segments)]
    return positions, np.array(faces)


def write_obj(path, positions, faces, normals=None):
    lines = ["v %r %r %r" % tuple(map(float, p)) for p in positions]
    if normals is None:
        lines += ["f %d %d %d" % tuple(f + 1) for f in faces]
    else:
        lines += ["vn %r %r %r" % tuple(map(float, n)) for n in normals]
        lines += ["f " + " ".join(f"{i + 1}//{i + 1}" for i in f) for f in faces]
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def from_obj(scene, path):
    return app.render_image(scene.with_(mesh=app.MeshSpec(path, scene.mesh.normalize,
                                                          scene.mesh.crease_angle_deg)))


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_arrays_draw_the_pixels_of_their_obj(tmp_path, shading):
    positions, faces = bumpy_sphere()
    scene = SCENE.with_(shading=shading)
    image = app.render_image(scene, mesh=(positions, faces))
    assert np.any(image != image[0, 0], axis=2).mean() > 0.1
    assert np.array_equal(image, from_obj(scene, write_obj(tmp_path / "m.obj", positions, faces)))


def test_arrays_with_normals_draw_the_pixels_of_their_obj(tmp_path):
    positions, faces = bumpy_sphere()
    normals = positions * np.array([1.0, 0.5, 1.0])  # not the surface's: lit by them, not computed
    image = app.render_image(SCENE, mesh=(positions, faces, normals))
    assert np.array_equal(image, from_obj(SCENE, write_obj(tmp_path / "n.obj", positions, faces, normals)))
    assert not np.array_equal(image, app.render_image(SCENE, mesh=(positions, faces)))


def test_trimesh_draws_like_its_obj(tmp_path):
    """A trimesh draws the pixels of its obj with the scenes crease angle."""
    positions, faces = bumpy_sphere(8, 12)
    mesh = trimesh.Trimesh(positions, faces, process=False)
    scene = SCENE.with_(mesh=app.MeshSpec(crease_angle_deg=20.0, normalize=False))
    image = app.render_image(scene, mesh=mesh)
    assert np.array_equal(image, from_obj(scene, write_obj(tmp_path / "t.obj", positions, faces)))


def test_one_renderer_keeps_one_upload_per_mesh_content():
    positions, faces = bumpy_sphere()
    with app.HeadlessRenderer(*SIZE) as renderer:
        first = renderer.render(SCENE, mesh=(positions, faces))
        again = renderer.render(SCENE, mesh=(positions.copy(), faces.copy()))  # equal arrays: no upload
        assert renderer.renderer.upload_count == 1
        other = renderer.render(SCENE, mesh=(positions * 0.5, faces))
        assert renderer.renderer.upload_count == 2
        assert renderer.renderer.holds_mesh(SCENE.mesh) is False  # the scene's own mesh was never loaded
    assert np.array_equal(first, again)
    assert np.array_equal(other, first)  # normalised: half the size draws the same


SPHERE = bumpy_sphere(4, 6)  # 20 positions: pole 0, rings from 1, 7 and 13 (six each), pole 19


@pytest.mark.parametrize("mesh, message", [
    ((SPHERE[0][:, :2], SPHERE[1]), "mesh: positions: expected an (N, 3) array with N >= 1, got shape (20, 2)"),
    # faces[30] is the bottom cap's first, (19, 13, 14): the first to reach 20 when shifted by one.
    ((SPHERE[0], SPHERE[1] + 1), "mesh: faces[30] = [20, 14, 15]: an index out of range "
                                 "(there are 20 positions, indices 0 to 19)"),
    ((SPHERE[0], -SPHERE[1]), "mesh: faces[0] = [0, -2, -1]: an index out of range"),
    ((np.where(np.arange(20)[:, None] == 3, np.nan, SPHERE[0]), SPHERE[1]), "mesh: positions[3] is not finite"),
    ((SPHERE[0], SPHERE[1] * 1.0), "mesh: faces: expected whole-number indices, got float64"),
    ((SPHERE[0], SPHERE[1], SPHERE[0][:5]), "mesh: expected one normal per position (20), got 5"),
    ((SPHERE[0], np.zeros((0, 3), int)), "mesh: faces: expected an (N, 3) array with N >= 1, got shape (0, 3)"),
    ("sphere.obj", "mesh: expected a trimesh.Trimesh or a (positions, faces) or (positions, faces, normals) "
                   "tuple of arrays, got str"),
    ((np.zeros((3, 3)), np.array([[0, 1, 2]])), "mesh: no face has any area"),
])
def test_bad_arrays_get_one_line(mesh, message):
    with pytest.raises(MeshError) as error:
        app.render_image(SCENE, mesh=mesh)
    assert str(error.value).startswith(message) and "\n" not in str(error.value), str(error.value)


def test_save_png_carries_the_scene_back(tmp_path):
    image = app.render_image(SCENE, 80, 60)
    path = tmp_path / "out.png"
    app.save_png(path, image, SCENE)
    back = app.load_scene(path)
    assert back == SCENE.with_(image=app.ImageSize(80, 60))  # the image's own size
    assert np.array_equal(app.render_image(back), image)
    with pytest.raises(app.SceneError, match="image: expected an H×W×3 uint8 array"):
        app.save_png(tmp_path / "bad.png", image.astype(np.float32), SCENE)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.png"]


def test_a_closed_renderer_says_so():
    renderer = app.HeadlessRenderer(*SIZE)
    renderer.render(SCENE)
    renderer.close()
    for call in (lambda: renderer.render(SCENE), renderer.read, lambda: renderer.prepare(SCENE)):
        with pytest.raises(ContextError, match="this HeadlessRenderer is closed"):
            call()
    renderer.close()  # closing twice is harmless
