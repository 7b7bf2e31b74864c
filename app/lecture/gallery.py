"""The lecture's figures, rendered by the project's renderer: (a)–(c) the
same sphere and light at α = 3, 10 and 100; (d) Gouraud and (e) Phong on a
mesh coarse enough that Gouraud misses the highlight; the terms figure of
equations (1)–(4); emerald. Each figure's scene is a data file,
app/lecture/figures/<name>.json, and each PNG embeds it and is exactly what
`lighting-explorer render` (`--terms` for the terms figure) draws from it."""
from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from app.lecture.data import data_source, read_data
from app.scene.io import scene_from_dict
from app.scene.model import Scene


@dataclass(frozen=True)
class Figure:
    name: str        # file stem: figures/<name>.json, <name>.png
    terms: bool      # drawn as the terms view (4 panes) rather than one picture
    caption: str     # one sentence on what it shows (figures.md)


FIGURES = (
    Figure("alpha-3", False, "Figure (a): α = 3, a wide, soft highlight, as on a matte or barely polished surface."),
    Figure("alpha-10", False, "Figure (b): α = 10 on the same sphere and light, the highlight smaller and sharper."),
    Figure("alpha-100", False, "Figure (c): α = 100, a small, tight highlight, the look of a polished or metallic "
                               "material."),
    Figure("gouraud", False, "Figure (d): Gouraud shading lights only the vertices of this coarse sphere, so the "
                             "highlight, which falls between them, is lost."),
    Figure("phong", False, "Figure (e): Phong shading lights every fragment of the same mesh, and the highlight "
                           "is there."),
    Figure("terms", True, "The model's terms side by side: ambient (1), diffuse (2), specular (4) and their sum (6), "
                          "which is what the picture shows."),
    Figure("emerald", False, "The lecture's emerald material (α = 0.6 × 128 = 76.8) on the teapot."),
)
FIGURE_NAMES = tuple(f.name for f in FIGURES)
MARKDOWN = "figures.md"


def figure_scene(name: str) -> Scene:
    """The figure's scene, from app/lecture/figures/<name>.json, validated."""
    path = f"figures/{name}.json"
    return scene_from_dict(read_data(path), source=data_source(path), base_dir=os.getcwd())


def render_figure(renderer_for, fig: Figure, scene: Scene | None = None) -> np.ndarray:
    """The figure's picture; `renderer_for(width, height)` gives a HeadlessRenderer."""
    from app.render.terms import terms_strip
    scene = figure_scene(fig.name) if scene is None else scene
    renderer = renderer_for(scene.image.width, scene.image.height)
    return terms_strip(renderer.render_terms(scene)) if fig.terms else renderer.render(scene)


def figures_markdown() -> str:
    """figures.md: each figure with its one sentence."""
    lines = ["# The lecture's figures", "",
             "Rendered by Lighting Explorer from the scenes each PNG embeds "
             "(`lighting-explorer render FIGURE.png --out …` draws it again).", ""]
    for f in FIGURES:
        lines += [f"## {f.name}", "", f"![{f.name}]({f.name}.png)", "", f.caption, ""]
    return "\n".join(lines)


def figure_files() -> dict[str, bytes | str]:
    """Every file `figures --out DIR` writes, by name: the PNGs, scenes
    embedded, and figures.md."""
    from app.render.headless import HeadlessRenderer
    from app.scene.png import png_bytes

    renderers: dict[tuple[int, int], HeadlessRenderer] = {}

    def renderer_for(width: int, height: int) -> HeadlessRenderer:
        if (width, height) not in renderers:
            renderers[width, height] = HeadlessRenderer(width, height)
        return renderers[width, height]

    files: dict[str, bytes | str] = {}
    try:
        for f in FIGURES:
            scene = figure_scene(f.name)
            files[f"{f.name}.png"] = png_bytes(render_figure(renderer_for, f, scene), scene)
    finally:
        for r in renderers.values():
            r.close()
    files[MARKDOWN] = figures_markdown()
    return files


def write_figures(out_dir: str | os.PathLike) -> list[str]:
    """Write the figures into `out_dir` (made if missing), whole or not at all
    (app.export.folder); the names written."""
    from app.export.folder import replace_files
    files = figure_files()
    replace_files(out_dir, files, tuple(files))
    return list(files)
