"""export-glsl: the exported files compile alone in a bare moderngl program and,
drawn with the scene's matrices, give render's pixels exactly."""
from __future__ import annotations

import errno
import json
import os
import re
import stat

import moderngl
import numpy as np
import pytest

from app.api import load_scene
from app.cli import main
from app.export.constants import float_literal
from app.export.glsl import export_glsl, load_scene_mesh
from app.render.frame import FrameMatrices, clear_colour, cull_mode
from app.render.uniforms import column_major

W, H = 64, 48
LIGHTS = {
    "point": {"type": "point", "position": [1.5, 2, 2], "attenuation": [1, 0.1, 0.02]},
    "directional": {"type": "directional", "direction": [-1, -0.5, -1], "space": "camera"},
    "spot": {"type": "spot", "position": [0, 0.5, 3], "direction": [0, -0.2, -1],
             "cutoff_deg": 20, "exponent": 3.5},
}


def scene_for(shading, light, **extra):
    return load_scene({"mesh": {"source": "builtin:torus"}, "shading": shading,
                       "transform": {"rotate_deg": [40, 20, 0]}, "lights": [LIGHTS[light]],
                       "material": "gold", "image": {"width": W, "height": H}, **extra})


def draw_exported(ctx, folder, scene):
    """A program of our own, as README.txt tells a host: the exported files, the
    mesh, the matrix uniforms the program declares, the clear colour it gives
    and, for a dithered scene, the background pass drawn first."""
    stages = {"vertex_shader": "mesh.vert", "fragment_shader": "mesh.frag", "geometry_shader": "mesh.geom"}
    sources = {arg: (folder / name).read_text() for arg, name in stages.items() if (folder / name).exists()}
    program = ctx.program(**sources)
    mesh = load_scene_mesh(scene)
    matrices = FrameMatrices.of(scene, mesh, W, H)
    for name, matrix in (("u_model_view", matrices.model_view), ("u_projection", matrices.projection),
                         ("u_normal_matrix", matrices.normal)):
        if name in program:  # flat shading and model_view_normals have no normal matrix
            program[name].write(column_major(matrix).astype("f4").tobytes())
    content = [(ctx.buffer(mesh.positions.astype("f4")), "3f", "in_position")]
    if "in_normal" in program:
        content.append((ctx.buffer(mesh.normals.astype("f4")), "3f", "in_normal"))
    vao = ctx.vertex_array(program, content, ctx.buffer(mesh.faces.astype("u4")), index_element_size=4)
    fbo = ctx.framebuffer(ctx.renderbuffer((W, H), 4), ctx.depth_renderbuffer((W, H)))
    fbo.use()
    fbo.clear(*clear_colour(scene), 1.0, depth=1.0)
    released = _draw_background(ctx, folder)
    cull = cull_mode(scene, mesh, matrices)
    ctx.enable_only(moderngl.DEPTH_TEST | (moderngl.CULL_FACE if cull else 0))
    if cull:
        ctx.cull_face = cull
    ctx.front_face, ctx.depth_func = "ccw", "<"
    vao.render(moderngl.TRIANGLES)
    image = np.frombuffer(fbo.read(components=3), np.uint8).reshape(H, W, 3)[::-1]
    ctx.detect_framebuffer(0).use()  # never leave a released framebuffer bound
    for thing in (vao, program, fbo, *fbo.color_attachments, fbo.depth_attachment, *[c[0] for c in content],
                  *released):
        thing.release()
    return image


def _draw_background(ctx, folder):
    """background.vert + background.frag, if exported: 3 vertices, no attributes,
    no uniforms, depth test off. The GL objects to release."""
    if not (folder / "background.frag").exists():
        return []
    program = ctx.program(vertex_shader=(folder / "background.vert").read_text(),
                          fragment_shader=(folder / "background.frag").read_text())
    vao = ctx.vertex_array(program, [])
    ctx.enable_only(moderngl.NOTHING)
    vao.render(moderngl.TRIANGLES, vertices=3)
    return [vao, program]


CASES = [(s, l) for s in ("flat", "gouraud", "phong") for l in LIGHTS]


@pytest.mark.parametrize("shading, light", CASES)
def test_exported_program_draws_renders_pixels(gl_context, pool, tmp_path, shading, light):
    scene = scene_for(shading, light)
    export_glsl(scene, tmp_path)
    exported = draw_exported(gl_context, tmp_path, scene)
    rendered = pool.render(scene, float_target=False)
    assert (exported != scene.background).any()  # the mesh is in the picture
    assert np.array_equal(exported, rendered), np.abs(exported.astype(int) - rendered).max()


def test_mirrored_one_sided_scene_matches_too(gl_context, pool, tmp_path):
    scene = scene_for("flat", "point", two_sided=False, transform={"scale": [-1, 1, 1]})
    export_glsl(scene, tmp_path)
    assert "const float u_front_sign = -1.0;" in (tmp_path / "mesh.geom").read_text()
    assert np.array_equal(draw_exported(gl_context, tmp_path, scene), pool.render(scene, float_target=False))


@pytest.mark.parametrize("shading", ["flat", "phong"])
def test_export_is_standalone_but_matrices(tmp_path, shading):
    """Files are standalone with only the matrices left as uniforms."""
    export_glsl(scene_for(shading, "spot"), tmp_path)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == (["README.txt", "mesh.frag", "mesh.geom", "mesh.vert"] if shading == "flat"
                     else ["README.txt", "mesh.frag", "mesh.vert"])
    glsl = "".join((tmp_path / n).read_text() for n in names if n.startswith("mesh."))
    assert "#include" not in glsl and "#line" not in glsl and "#if" not in glsl
    uniforms = set(re.findall(r"^\s*uniform\s+\w+\s+(\w+)", glsl, re.M))
    assert uniforms == ({"u_model_view", "u_projection"} if shading == "flat"
                        else {"u_model_view", "u_projection", "u_normal_matrix"})
    attributes = set(re.findall(r"^\s*in\s+vec3\s+(\w+);", (tmp_path / "mesh.vert").read_text(), re.M))
    assert attributes == ({"in_position"} if shading == "flat" else {"in_position", "in_normal"})
    readme = (tmp_path / "README.txt").read_text()
    assert all(word in readme for word in ("u_model_view", "u_normal_matrix", "in_position", "330 core"))


def test_float_literals_read_back_as_the_same_float32():
    values = np.array([0.1, 1 / 3, 76.8, 1e-30, 3.4e38, -2.0, 0.633 * 0.2, 1.0], dtype=np.float32)
    literals = [float_literal(v) for v in values]
    assert np.array_equal(np.array([float(t) for t in literals], dtype=np.float32), values)
    assert all(("." in t or "e" in t) for t in literals)  # never a bare int in a float context


def test_cli_writes_the_folder_and_refuses_bad_input(tmp_path, capsys):
    scene_file = tmp_path / "s.json"
    scene_file.write_text(json.dumps({"shading": "gouraud", "mesh": {"source": "builtin:cube"}}))
    assert main(["export-glsl", str(scene_file), "--out", str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "mesh.vert").is_file() and not (tmp_path / "out" / "mesh.geom").exists()
    scene_file.write_text(json.dumps({"shading": "gouraud", "mesh": {"source": "missing.obj"}}))
    assert main(["export-glsl", str(scene_file), "--out", str(tmp_path / "bad")]) == 2
    err = capsys.readouterr().err
    assert "missing.obj" in err and err.count("\n") == 1
    assert not (tmp_path / "bad").exists()


@pytest.mark.parametrize("shading, alpha, exponent", [("gouraud", 0.5, 2.0), ("phong", 128.0, 1.0)])
def test_exponents_a_compiler_may_simplify_stay_within_one_level(gl_context, pool, tmp_path,
                                                                 shading, alpha, exponent):
    """Once an exponent is a constant, Mesa turns pow(x, 1.0) into x and pow(x, 2.0)
    into x*x, where the renderer's uniform runs the general pow: a pixel may then
    round to the next 8-bit level (the renderer's own tests allow 1/255)."""
    material = {"ambient": [0.1, 0.1, 0.1], "diffuse": [0.5, 0.4, 0.3], "specular": [0.9, 0.9, 0.9],
                "shininess": alpha}
    light = {**LIGHTS["spot"], "exponent": exponent, "cutoff_deg": 25}
    scene = load_scene({"mesh": {"source": "builtin:torus"}, "shading": shading, "lights": [light],
                        "material": material, "image": {"width": W, "height": H}})
    export_glsl(scene, tmp_path)
    difference = np.abs(draw_exported(gl_context, tmp_path, scene).astype(int)
                        - pool.render(scene, float_target=False))
    assert difference.max() <= 1 and (difference.max(axis=2) > 0).mean() < 0.01


# --- dither, sRGB output and the model_view_normals mistake ------------------------------

@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
@pytest.mark.parametrize("output", ["linear", "srgb"])
def test_a_dithered_scene_exports_and_draws_renders_pixels(gl_context, pool, tmp_path, shading, output):
    """The dither's pixel origin and image height are baked for the scene's
    viewport, and the dithered background is exported as a pass of its own."""
    scene = scene_for(shading, "point", lighting={"dither": True, "output": output})
    export_glsl(scene, tmp_path)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == sorted(["README.txt", "background.frag", "background.vert", "mesh.frag", "mesh.vert",
                            *(["mesh.geom"] if shading == "flat" else [])])
    glsl = "".join((tmp_path / n).read_text() for n in names if n.endswith((".vert", ".frag", ".geom")))
    assert f"const float u_image_height = {float(H)};" in glsl
    assert "const vec2 u_pixel_origin = vec2(0.0, 0.0);" in glsl
    rendered = pool.render(scene, float_target=False)
    exported = draw_exported(gl_context, tmp_path, scene)
    assert len(np.unique(rendered[0:8, 0:8].reshape(-1, 3), axis=0)) > 1  # the background is dithered
    assert np.array_equal(exported, rendered), np.abs(exported.astype(int) - rendered).max()
    readme = (tmp_path / "README.txt").read_text()
    assert f"baked for a {W}x{H} viewport" in readme and "background.vert and background.frag" in readme


def test_the_cli_exports_a_dithered_scene(tmp_path, capsys):
    scene_file = tmp_path / "s.json"
    scene_file.write_text(json.dumps({"mesh": {"source": "builtin:cube"}, "lighting": {"dither": True}}))
    assert main(["export-glsl", str(scene_file), "--out", str(tmp_path / "out")]) == 0
    assert capsys.readouterr().err == "" and (tmp_path / "out" / "background.frag").is_file()


def test_srgb_output_gives_the_encoded_clear_colour(gl_context, pool, tmp_path):
    """render clears to the background as written (sRGB-encoded); the README
    said the linear value, and a host following it drew 26 where render has 89."""
    scene = scene_for("phong", "point", lighting={"output": "srgb"})
    export_glsl(scene, tmp_path)
    readme = (tmp_path / "README.txt").read_text()
    assert "the background as written, sRGB-encoded: [0.349190" in readme
    assert np.array_equal(draw_exported(gl_context, tmp_path, scene), pool.render(scene, float_target=False))


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_model_view_normals_has_no_normal_matrix_to_set(gl_context, pool, tmp_path, shading):
    scene = scene_for(shading, "point", lighting={"mistakes": ["model_view_normals"]})
    export_glsl(scene, tmp_path)
    glsl = (tmp_path / "mesh.vert").read_text()
    assert "u_normal_matrix" not in glsl and "in vec3 in_normal;" in glsl
    readme = (tmp_path / "README.txt").read_text()
    assert "- u_normal_matrix" not in readme
    assert "This program has no u_normal_matrix: do not set it" in readme
    assert "Why: the model_view_normals mistake transforms normals by u_model_view's 3x3." in readme
    program = gl_context.program(vertex_shader=glsl, fragment_shader=(tmp_path / "mesh.frag").read_text())
    assert "u_normal_matrix" not in program and "u_model_view" in program
    program.release()
    assert np.array_equal(draw_exported(gl_context, tmp_path, scene), pool.render(scene, float_target=False))


def test_flat_readme_says_there_is_no_normal_matrix_or_normal(tmp_path):
    export_glsl(scene_for("flat", "point"), tmp_path)
    readme = (tmp_path / "README.txt").read_text()
    assert "- u_normal_matrix" not in readme and "- in_normal" not in readme
    assert "This program has no u_normal_matrix: do not set it" in readme
    assert "Why: flat shading lights each triangle with its own face normal." in readme
    assert "This program has no in_normal (flat shading): bind only in_position." in readme


# --- the folder: whole or not at all, no stale stage -------------------------------------

def folder_state(folder):
    """{name: text} of every file in `folder`, and the folders in it by name."""
    return {p.name: (p.read_text() if p.is_file() else "<folder>") for p in folder.iterdir()}


def test_folder_in_a_files_place_refused(tmp_path, capsys):
    """A folder where a file goes is refused before anything is written."""
    scene_file = tmp_path / "plain.json"
    scene_file.write_text(json.dumps({"mesh": {"source": "builtin:cube"}}))
    (tmp_path / "g2" / "mesh.frag").mkdir(parents=True)
    assert main(["export-glsl", str(scene_file), "--out", str(tmp_path / "g2")]) == 2
    assert capsys.readouterr().err == (f"lighting-explorer: {tmp_path / 'g2' / 'mesh.frag'}: cannot write the "
                                       "GLSL files: it is a folder, not a regular file; refusing to replace it\n")
    assert folder_state(tmp_path / "g2") == {"mesh.frag": "<folder>"}  # no mesh.vert left behind
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g2", "plain.json"]  # no staging folder either


def test_out_naming_a_file_is_refused(tmp_path, capsys):
    scene_file = tmp_path / "plain.json"
    scene_file.write_text(json.dumps({"mesh": {"source": "builtin:cube"}}))
    assert main(["export-glsl", str(scene_file), "--out", str(scene_file)]) == 2
    assert capsys.readouterr().err == (f"lighting-explorer: {scene_file}: cannot write the GLSL files: "
                                       "it is a file, not a folder\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plain.json"]


@pytest.mark.parametrize("existing", [False, True])
def test_a_full_disk_leaves_the_folder_as_it_was(tmp_path, monkeypatch, existing):
    """The second file fails (ENOSPC): nothing has been moved in yet."""
    from app.export import folder as export_folder

    out = tmp_path / "out"
    if existing:
        export_glsl(scene_for("flat", "point"), out)
        (out / "notes.txt").write_text("mine")
    before = folder_state(out) if existing else None
    real_write, written = export_folder.write_new_file, []

    def disk_full_on_the_second(path, text, mode):
        if written:
            raise OSError(errno.ENOSPC, "No space left on device", str(path))
        written.append(path)
        real_write(path, text, mode)
    monkeypatch.setattr(export_folder, "write_new_file", disk_full_on_the_second)
    with pytest.raises(OSError, match="No space left on device"):
        export_glsl(scene_for("phong", "spot"), out)
    # The first file was written, in a staging folder: inside an existing
    # folder (sure to be writable, on its file system), beside a new one.
    assert written and written[0].parent.parent == (out if existing else tmp_path)
    assert (folder_state(out) == before) if existing else not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == (["out"] if existing else [])


def test_old_export_stage_removed_others_kept(tmp_path):
    """An earlier exports stage is removed and other files kept."""
    out = tmp_path / "out"
    export_glsl(scene_for("flat", "point"), out)
    (out / "notes.txt").write_text("mine")
    (out / "mesh.geom.bak").write_text("also mine")
    export_glsl(scene_for("phong", "point"), out)
    assert sorted(folder_state(out)) == ["README.txt", "mesh.frag", "mesh.geom.bak", "mesh.vert", "notes.txt"]
    assert "mesh.geom" not in (out / "README.txt").read_text()
    assert (out / "notes.txt").read_text() == "mine" and (out / "mesh.geom.bak").read_text() == "also mine"
    export_glsl(scene_for("phong", "point", lighting={"dither": True}), out)
    export_glsl(scene_for("gouraud", "point"), out)  # and the dither's background pass goes too
    assert sorted(folder_state(out)) == ["README.txt", "mesh.frag", "mesh.geom.bak", "mesh.vert", "notes.txt"]


def test_a_new_folder_gets_the_umasks_mode_and_files_keep_theirs(tmp_path):
    out = tmp_path / "deeper" / "out"
    old_umask = os.umask(0o022)
    try:
        export_glsl(scene_for("phong", "point"), out)
    finally:
        os.umask(old_umask)
    assert stat.S_IMODE(out.stat().st_mode) == 0o755  # not the 700 of a temporary folder
    (out / "mesh.frag").chmod(0o600)
    export_glsl(scene_for("gouraud", "point"), out)
    assert stat.S_IMODE((out / "mesh.frag").stat().st_mode) == 0o600
    assert "gouraud" in (out / "mesh.frag").read_text()


def test_out_may_be_a_link_to_a_folder(tmp_path):
    (tmp_path / "real").mkdir()
    (tmp_path / "link").symlink_to("real")
    export_glsl(scene_for("phong", "point"), tmp_path / "link")
    assert (tmp_path / "link").is_symlink() and sorted(folder_state(tmp_path / "real")) == PHONG_FILES
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link", "real"]


PHONG_FILES = ["README.txt", "mesh.frag", "mesh.vert"]
