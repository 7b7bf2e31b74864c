"""Each scene runs a program holding only what it uses; sliders only set uniforms."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.render.frame import FrameMatrices, cull_mode
from app.render.variant import Variant
from app.scene.model import Camera, ImageSize, Light, MeshSpec, Scene, Transform
from render_checks import prepared

SPHERE = Scene(mesh=MeshSpec("builtin:icosphere:2"), image=ImageSize(64, 48))


def uniforms_of(pool, scene):
    program = pool.get(64, 48).renderer.program(Variant.of(scene))
    return {name for name in program}


def test_point_light_program_has_no_spot_or_direction_code(pool):
    names = uniforms_of(pool, SPHERE.with_(lights=(Light(type="point"),)))
    assert "u_light_attenuation" in names and "u_light_position" in names
    assert not {"u_spot_cos_cutoff", "u_spot_exponent", "u_light_direction"} & names


def test_directional_program_has_no_attenuation_code(pool):
    names = uniforms_of(pool, SPHERE.with_(lights=(Light(type="directional"),)))
    assert "u_light_direction" in names
    assert not {"u_light_attenuation", "u_light_position", "u_spot_cos_cutoff"} & names


def test_spot_program_has_cone_code(pool):
    names = uniforms_of(pool, SPHERE.with_(lights=(Light(type="spot"),)))
    assert {"u_spot_cos_cutoff", "u_spot_exponent", "u_light_attenuation", "u_light_direction"} <= names


def test_flat_program_reads_no_normals(pool):
    names = uniforms_of(pool, SPHERE.with_(shading="flat"))
    assert "in_normal" not in names and "u_normal_matrix" not in names and "in_position" in names


def test_variant_defines_name_each_light():
    v = Variant.of(SPHERE.with_(lights=(Light(type="spot"), Light(type="point"), Light(type="spot"))))
    d = v.defines()
    assert d["NUM_LIGHTS"] == "3"
    assert d["LIGHT_SUM(P, N, V)"] == "(spot_light(0, P, N, V) + point_light(1, P, N, V) + spot_light(2, P, N, V))"
    assert "HAS_DIRECTIONAL" not in d and d["SHADING_PHONG"] == "1" and d["TWO_SIDED"] == "1"


def test_sliders_never_recompile_or_reupload(pool):
    r = pool.get(64, 48)
    scene = SPHERE.with_(lights=(Light(type="spot"),))
    r.render(scene)
    compiled = r.renderer.programs.compile_count
    mesh = r.renderer.gpu_mesh(scene.mesh)
    uploads = r.renderer.upload_count
    images = []
    for k in range(6):
        light = replace(scene.lights[0], position=(1.0 + k * 0.1, 2.0, 2.0), cutoff_deg=20.0 + k,
                        exponent=float(k), attenuation=(1.0, 0.1 * k, 0.0), diffuse=(1.0, 0.5, 0.1 * k))
        material = replace(scene.material, shininess=10.0 + 20 * k, specular=(0.1 * k,) * 3)
        images.append(r.render(scene.with_(lights=(light,), material=material,
                                           transform=Transform(rotate_deg=(0.0, 10.0 * k, 0.0)))))
    assert r.renderer.programs.compile_count == compiled
    assert r.renderer.gpu_mesh(scene.mesh) is mesh and r.renderer.upload_count == uploads
    assert not np.array_equal(images[0], images[-1])  # the uniforms did change the picture


def test_a_new_light_type_compiles_once(pool):
    r = pool.get(64, 48)
    scene = SPHERE.with_(lights=(Light(type="directional"), Light(type="point")))
    r.render(scene)
    count = r.renderer.programs.compile_count
    r.render(scene.with_(shading="gouraud"))
    r.render(scene.with_(shading="gouraud"))
    r.render(scene)
    assert r.renderer.programs.compile_count == count + 1


@pytest.mark.parametrize("eye, scale, source, expected", [
    ((0, 0, 3), (1, 1, 1), "builtin:icosphere:2", "back"),     # closed, eye outside
    ((0, 0, 0.5), (1, 1, 1), "builtin:icosphere:2", None),     # eye inside the sphere
    ((0, 0, 3), (-1, 1, 1), "builtin:icosphere:2", "front"),   # mirrored: the outside is the back
    ((0, 0, 3), (1, 1, 1), "builtin:plane", None),             # open mesh: its back can be seen
    ((0, 0, 0.5874), (1, 1, 1), "builtin:cube", None),         # near plane reaches into the cube (half side 0.5774)
    ((0, 0, 0.6), (1, 1, 1), "builtin:cube", "back"),          # ...and now it does not
])
def test_back_faces_culled_only_where_none_can_be_seen(eye, scale, source, expected):
    scene = SPHERE.with_(mesh=MeshSpec(source), camera=Camera(eye=eye), transform=Transform(scale=scale))
    mesh = prepared(scene)
    assert cull_mode(scene, mesh, FrameMatrices.of(scene, mesh, 64, 48)) == expected


def test_culling_does_not_change_the_picture(gl_context, monkeypatch):
    from app.render.headless import HeadlessRenderer
    import app.render.renderer as renderer_module
    scene = SPHERE.with_(camera=Camera(eye=(0.5, 0.4, 2.5)))
    decided = []
    monkeypatch.setattr(renderer_module, "cull_mode",
                        lambda *a, cull=renderer_module.cull_mode: decided.append(cull(*a)) or decided[-1])
    with HeadlessRenderer(64, 48, ctx=gl_context) as culling:
        culled = culling.render(scene)
    assert decided == ["back"]  # this frame did cull
    monkeypatch.setattr(renderer_module, "cull_mode", lambda *a: None)
    with HeadlessRenderer(64, 48, ctx=gl_context) as drawing_all:
        assert np.array_equal(drawing_all.render(scene), culled)


def test_an_unchanged_frame_writes_no_uniforms(pool, monkeypatch):
    import app.render.renderer as renderer_module
    r = pool.get(64, 48)
    scene = SPHERE.with_(camera=Camera(eye=(0.2, 0.4, 2.5)))
    first = r.render(scene)
    calls = []
    monkeypatch.setattr(renderer_module, "frame_uniforms", lambda *a: calls.append(a) or {})
    assert np.array_equal(r.render(scene), first) and calls == []
    r.render(scene.with_(camera=Camera(eye=(0.3, 0.4, 2.5))))
    assert len(calls) == 1


def test_the_uniform_writer_runs_only_when_the_frame_changes(pool):
    """Renderer.draw_with's writer is the hook: an unchanged frame calls it
    not at all, a changed camera or viewport once."""
    from app.render.uniforms import set_uniforms
    from app.render.variant import Variant
    r = pool.get(64, 48)
    scene = SPHERE.with_(camera=Camera(eye=(0.1, 0.4, 2.5)))
    program = r.renderer.program(Variant.of(scene))
    writes = []

    def counting(program, values):
        writes.append(sorted(values))
        set_uniforms(program, values)

    def frame(scene, viewport=r.target.viewport):
        r.renderer.draw_with(program, counting, scene, r.target.framebuffer, viewport)
        return r.read()

    first = frame(scene)
    assert len(writes) == 1 and "u_model_view" in writes[0]
    for _ in range(3):
        np.testing.assert_array_equal(frame(scene), first)
    assert len(writes) == 1
    frame(scene.with_(camera=Camera(eye=(0.3, 0.4, 2.5))))
    frame(scene, viewport=(0, 0, 32, 24))
    assert len(writes) == 3
    np.testing.assert_array_equal(frame(scene), first)   # back to the first frame: written again
    assert len(writes) == 4


def test_frame_matrices_are_the_last_draws(pool, monkeypatch):
    """What the window draws over the scene (the light markers) asks for the
    frame's matrices every frame: after a draw of the same scene and
    viewport they are that draw's, not worked out again; otherwise they are."""
    from app.render import renderer as renderer_module
    from app.render.frame import FrameMatrices
    r = pool.get(64, 48)
    scene = SPHERE.with_(camera=Camera(eye=(0.15, 0.4, 2.5)))
    r.render(scene)
    worked_out = []
    real_of = FrameMatrices.of
    monkeypatch.setattr(renderer_module.FrameMatrices, "of",
                        classmethod(lambda cls, *a: worked_out.append(a) or real_of(*a)))
    kept = r.renderer.frame_matrices(scene, r.target.viewport)
    assert worked_out == []
    mesh = r.renderer.prepared_mesh(scene.mesh)
    fresh = real_of(scene, mesh, 64, 48)
    for name in ("view", "model_view", "projection", "normal"):
        np.testing.assert_array_equal(getattr(kept, name), getattr(fresh, name))
    other = scene.with_(camera=Camera(eye=(0.5, 0.4, 2.5)))
    moved = r.renderer.frame_matrices(other, r.target.viewport)
    assert len(worked_out) == 1 and not np.array_equal(moved.view, kept.view)
    r.renderer.frame_matrices(scene, (0, 0, 32, 24))  # another viewport: another projection
    assert len(worked_out) == 2


def test_edited_mesh_file_reloads(gl_context, tmp_path):
    """The window shows a file being edited elsewhere: a rewrite reloads it
    (the old upload released), a half-written or removed file keeps what was shown."""
    import os
    from app.render.headless import HeadlessRenderer
    obj = tmp_path / "m.obj"
    obj.write_text("v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n")
    scene = SPHERE.with_(mesh=MeshSpec(str(obj)), lights=(Light(type="directional", direction=(0, 0, -1)),))
    with HeadlessRenderer(64, 48, ctx=gl_context) as r:
        triangle = r.render(scene)
        obj.write_text("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n")
        os.utime(obj, ns=(1, 10**18))  # a new mtime, whatever the clock's resolution
        square = r.render(scene)
        assert r.renderer.upload_count == 2 and covered(square) > covered(triangle)
        obj.write_text("v -1 -1 0\nv 1 -1 0\nf 1 2 3\n")  # a broken edit
        os.utime(obj, ns=(1, 2 * 10**18))
        assert np.array_equal(r.render(scene), square) and r.renderer.upload_count == 2
        obj.unlink()
        assert np.array_equal(r.render(scene), square)


def covered(image) -> int:
    return int(np.any(image != image[0, 0], axis=-1).sum())


def test_no_culling_where_a_wide_near_plane_reaches_the_mesh():
    """Beside the cube (half side 0.5774), looking past it along −z, with a 90°
    fov, a 4:1 view and near = 0.5: the near plane's corners sit 0.5 · 4 = 2 to
    the side, so one is inside the cube though the eye is 1.5 from it."""
    scene = SPHERE.with_(mesh=MeshSpec("builtin:cube"),
                         camera=Camera(eye=(2.0774, 0.0, 0.0), target=(2.0774, 0.0, -1.0), fov_y_deg=90.0,
                                       near=0.5))
    mesh = prepared(scene)
    assert cull_mode(scene, mesh, FrameMatrices.of(scene, mesh, 400, 100)) is None
    # From twice as far to the side no near-plane corner can reach it.
    far_side = scene.with_(camera=Camera(eye=(6.0, 0.0, 0.0), target=(6.0, 0.0, -1.0), fov_y_deg=90.0, near=0.5))
    assert cull_mode(far_side, mesh, FrameMatrices.of(far_side, mesh, 400, 100)) == "back"
