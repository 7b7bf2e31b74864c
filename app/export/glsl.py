"""The scene's current program as standalone GLSL 330 core: mesh.vert, mesh.frag
and, for flat shading, mesh.geom; for a dithered scene also the background
pass, background.vert and background.frag.

Built from the very source the renderer compiles (`Variant.defines`,
`stage_source`, `shader_source`), then made standalone: includes inlined, the
blocks this variant does not take removed, and every uniform but the three
matrices baked in as a constant holding the value the renderer would upload
(for the dither: a viewport at the framebuffer's corner, at the scene's size).

    export_glsl(scene, out_dir) -> list of the files written
    stage_sources(scene, mesh) -> {file name: GLSL text}
"""
from __future__ import annotations

import os
from pathlib import Path

from app.export.constants import bake_uniforms
from app.export.folder import replace_files
from app.export.preprocess import inline_includes, resolve_conditionals
from app.export.readme import readme_text
from app.mesh.load import load_mesh
from app.mesh.model import PreparedMesh
from app.render.frame import FrameMatrices, background_defines, frame_uniforms
from app.render.programs import shader_source, stage_source
from app.render.variant import Variant
from app.scene.model import Scene

PROGRAM = "mesh"  # app/shaders/mesh.glsl, the program Renderer.program compiles
BACKGROUND = "background"  # app/shaders/background.glsl, the renderer's dithered background pass
# What a user's program sets; everything else is a constant.
KEPT_UNIFORMS = frozenset({"u_model_view", "u_projection", "u_normal_matrix"})
# The stage macros of programs.py, each with the file it is written to.
STAGE_FILES = {"VERTEX_SHADER": "mesh.vert", "GEOMETRY_SHADER": "mesh.geom", "FRAGMENT_SHADER": "mesh.frag"}
BACKGROUND_FILES = {"VERTEX_SHADER": "background.vert", "FRAGMENT_SHADER": "background.frag"}
README = "README.txt"
# Every name an export may write: one of them an earlier export left and
# this one does not write is removed (never any other file in the folder).
EXPORT_FILES = (*STAGE_FILES.values(), *BACKGROUND_FILES.values(), README)


def _header(scene: Scene) -> str:
    lights = ", ".join(light.type for light in scene.lights)
    return (f"// Lighting Explorer, exported: {scene.shading} shading, lights: {lights}.\n"
            "// Standalone GLSL 330 core. Every scene value is a constant; set the matrix\n"
            "// uniforms this file declares (see README.txt).\n")


def _background_header() -> str:
    return ("// Lighting Explorer, exported: the dithered background. Draw it first, as one\n"
            "// triangle of 3 vertices with no attributes and the depth test off; it has no\n"
            "// uniforms. See README.txt.\n")


def _tidy(source: str) -> str:
    """No #line (the numbers belonged to the unexpanded file), no runs of blank lines."""
    lines = [line.rstrip() for line in source.split("\n") if not line.lstrip().startswith("#line")]
    out: list[str] = []
    for line in lines:
        if line or (out and out[-1]):
            out.append(line)
    return "\n".join(out).strip("\n") + "\n"


def export_viewport(scene: Scene) -> tuple[int, int, int, int]:
    """The viewport the dither is baked for: the scene's image at the framebuffer's corner."""
    return (0, 0, scene.image.width, scene.image.height)


def frame_values(scene: Scene, mesh: PreparedMesh) -> tuple[FrameMatrices, dict]:
    """The matrices and every uniform value of the scene's frame at its image size."""
    matrices = FrameMatrices.of(scene, mesh, scene.image.width, scene.image.height)
    return matrices, frame_uniforms(scene, matrices, export_viewport(scene))


def _standalone(program: str, macro: str, defines: dict[str, str], values: dict) -> str:
    """One stage of app/shaders/<program>.glsl: included, resolved, baked, tidied."""
    body = inline_includes(shader_source(program), shader_source)
    source = stage_source(body, macro, defines)
    standalone = resolve_conditionals(source, {**defines, macro: "1"})
    return _tidy(bake_uniforms(standalone, values, KEPT_UNIFORMS))


def stage_sources(scene: Scene, mesh: PreparedMesh) -> dict[str, str]:
    """{file name: standalone GLSL} for each stage of the scene's variant (and of
    the background pass, for a dithered scene)."""
    variant = Variant.of(scene)
    _, values = frame_values(scene, mesh)
    out = {name: _header(scene) + _standalone(PROGRAM, macro, variant.defines(), values)
           for macro, name in STAGE_FILES.items()
           if macro != "GEOMETRY_SHADER" or variant.has_geometry_stage}
    if scene.lighting.dither:  # a clear cannot dither: the renderer draws the background
        out.update({name: _background_header() + _standalone(BACKGROUND, macro, background_defines(scene), values)
                    for macro, name in BACKGROUND_FILES.items()})
    return out


def load_scene_mesh(scene: Scene) -> PreparedMesh:
    return load_mesh(scene.mesh.source, scene.mesh.normalize, scene.mesh.crease_angle_deg)


def export_glsl(scene: Scene, out_dir: str | os.PathLike, mesh: PreparedMesh | None = None) -> list[Path]:
    """Write the scene's program and a README.txt into `out_dir` (made if
    missing), whole or not at all (app.export.folder): every text is built,
    then written beside the folder, then moved in; an earlier export's file
    this one does not write (mesh.geom) is removed."""
    mesh = mesh if mesh is not None else load_scene_mesh(scene)
    files = stage_sources(scene, mesh)
    files[README] = readme_text(scene, mesh, files, frame_values(scene, mesh)[0])
    replace_files(out_dir, files, EXPORT_FILES)
    return [Path(out_dir) / name for name in files]
