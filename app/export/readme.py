"""README.txt for an exported program: what the files are, what a host program
must set, and the scene's own matrices, so the export can reproduce its picture."""
from __future__ import annotations

import re

import numpy as np

from app.mesh.model import PreparedMesh
from app.render.frame import FrameMatrices, clear_colour, cull_mode
from app.scene.model import Scene

_MATRIX_DOCS = (
    ("u_model_view", "model_view", "mat4", "mesh-local -> eye space (view x model)"),
    ("u_projection", "projection", "mat4", "eye -> clip space (perspective)"),
    ("u_normal_matrix", "normal", "mat3", "inverse transpose of u_model_view's upper 3x3"),
)


def _matrix_rows(matrix: np.ndarray) -> list[str]:
    return ["    [" + ", ".join(f"{x: .9g}" for x in row) + "]" for row in np.asarray(matrix)]


def _declares(files: dict[str, str], kind: str, name: str) -> bool:
    """Whether a mesh stage declares `uniform … name` or `in … name`."""
    pattern = re.compile(rf"^\s*{kind}\s+\w+\s+{name}\s*;", re.M)
    return any(pattern.search(text) for file, text in files.items() if file.startswith("mesh."))


def _why_no_normals(scene: Scene) -> str:
    if scene.shading == "flat":
        return "flat shading lights each triangle with its own face normal"
    return "the model_view_normals mistake transforms normals by u_model_view's 3x3"


def _stages(scene: Scene, files: dict[str, str]) -> list[str]:
    lines = [f"- {name}" for name in sorted(files) if name.startswith("mesh.")]
    if scene.shading == "flat":
        lines.append("  Flat shading: the geometry stage lights each triangle once, at its centroid,")
        lines.append("  with the face's own normal; the vertex stage reads only in_position.")
    if scene.lighting.dither:
        lines.append("- background.vert, background.frag: a second program, the dithered background")
        lines.append("  (see Dither below).")
    return lines


def _uniforms(scene: Scene, files: dict[str, str]) -> list[str]:
    lines = ["Set only these uniforms (column-major, as GLSL reads them):"]
    lines += [f"- {name} ({kind}): {what}" for name, _, kind, what in _MATRIX_DOCS
              if _declares(files, "uniform", name)]
    if not _declares(files, "uniform", "u_normal_matrix"):
        lines += ["This program has no u_normal_matrix: do not set it (moderngl raises KeyError).",
                  f"Why: {_why_no_normals(scene)}."]
    return lines


def _attributes(scene: Scene, files: dict[str, str]) -> list[str]:
    lines = ["Attributes (vec3, mesh-local coordinates):", "- in_position"]
    if _declares(files, "in", "in_normal"):
        lines.append("- in_normal")
    else:
        lines.append("This program has no in_normal (flat shading): bind only in_position.")
    return lines


def _dither(scene: Scene) -> list[str]:
    if not scene.lighting.dither:
        return []
    width, height = scene.image.width, scene.image.height
    return [
        f"Dither: each pixel's 8x8 Bayer offset is baked for a {width}x{height} viewport whose",
        "lower-left corner is the framebuffer's (0, 0) (u_pixel_origin = (0, 0) and",
        f"u_image_height = {height}.0 are constants). Drawn elsewhere or at another size the",
        "dither is the same pattern, shifted. A clear cannot dither the background: after",
        "clearing, draw the program of background.vert and background.frag (no uniforms, no",
        "attributes) as GL_TRIANGLES with 3 vertices and the depth test off, then the mesh.",
        "",
    ]


def _clear(scene: Scene) -> str:
    colour = "[" + ", ".join(f"{c:.9g}" for c in clear_colour(scene)) + "]"
    if scene.lighting.output == "srgb":
        return f"the background as written, sRGB-encoded: {colour} (the scene's linear {list(scene.background)})"
    return f"the background {colour} (linear RGB)"


def readme_text(scene: Scene, mesh: PreparedMesh, files: dict[str, str], matrices: FrameMatrices) -> str:
    """The README for this scene's export (files: the stages written beside it, by name; matrices:
    the frame's, app.export.glsl.frame_values)."""
    cull = cull_mode(scene, mesh, matrices)
    lights = ", ".join(f"{l.type} ({l.space} space)" for l in scene.lights)
    lines = [
        "Lighting Explorer: the scene's program as standalone GLSL 330 core",
        "",
        f"Shading: {scene.shading}. Two-sided: {str(scene.two_sided).lower()}. Lights: {lights}.",
        "",
        "Files (no #include; compile the mesh.* files as one program):",
        *_stages(scene, files),
        "",
        "Every scene value (material, lights, the ambient sum, the front-face sign) is baked",
        "in as a constant, written so each float reads back as exactly the float32 the",
        "program uploads. Colours are premultiplied (kd*Ld, ks*Ls per light), and lights",
        "are in eye space for the scene's camera: a host that moves its camera moves the",
        "lights with it. Export again after changing the scene.",
        "Drawn as below, the pixels equal Lighting Explorer's render of the scene; a compiler",
        "that simplifies pow(x, 1.0) or pow(x, 2.0) once the exponent is a constant may put",
        "a few pixels one 8-bit level away.",
        "",
        *_uniforms(scene, files),
        "",
        *_attributes(scene, files),
        "Mesh-local means the mesh as Lighting Explorer prepares it: its bounding box centred",
        "at the origin and, with mesh.normalize, scaled so the farthest vertex is at distance 1;",
        "for other coordinates fold that step into u_model_view.",
        "",
        *_dither(scene),
        "GL state: depth test with GL_LESS, counter-clockwise front faces, clear to",
        f"{_clear(scene)}; "
        + ("no face culling." if cull is None else f"{cull}-face culling is safe for this scene."),
        "",
        f"The scene's own values at its image size {scene.image.width}x{scene.image.height}"
        " (rows as written, not transposed):",
    ]
    for name, field, kind, _ in _MATRIX_DOCS:
        lines += [f"{name} =", *_matrix_rows(getattr(matrices, field))]
    return "\n".join(lines) + "\n"
