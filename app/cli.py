"""The console script `lighting-explorer`: the GUI, `render`, `bench`, `sweep`, `export-glsl`, `lobe` and `figures`.

Exit status 0 on success, 2 on bad input with one line on stderr saying what
was wrong and where, never a traceback for a user's mistake, never a partial
output file.
"""
from __future__ import annotations

import argparse
import os
import sys

from app.command_line import EXIT_BAD_INPUT, PROG, Parser, UsageError, error_line, output_path, user_errors

__all__ = ["EXIT_BAD_INPUT", "UsageError", "main"]


def _scene_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--mesh", metavar="M", help="an .obj (or .ply/.stl/.off/.glb) file, or builtin:NAME")
    parser.add_argument("--material", metavar="P", help="a preset name (emerald, gold…) or a preset .json")


def render_parser() -> argparse.ArgumentParser:
    parser = Parser(prog=f"{PROG} render", description="Render a scene to PNG without a window.")
    parser.add_argument("scene", metavar="SCENE.json", help="a scene file (or one of our PNGs)")
    parser.add_argument("--out", required=True, type=output_path, metavar="OUT.png")
    parser.add_argument("--size", metavar="WxH")
    parser.add_argument("--shading", metavar="MODE", help="flat, gouraud or phong")
    parser.add_argument("--terms", action="store_true",
                        help="write the terms view: ambient | diffuse | specular | sum, one 4W×H PNG")
    _scene_arguments(parser)
    return parser


def gui_parser() -> argparse.ArgumentParser:
    parser = Parser(prog=PROG,
                    description="Explore the Phong lighting model. Subcommands: render, bench, sweep, export-glsl, "
                                "lobe, figures.")
    parser.add_argument("scene", nargs="?", metavar="SCENE.json", help="open this scene (default scene if none)")
    _scene_arguments(parser)
    return parser


RENDER_STEPS = ("reading the scene", "loading the mesh", "drawing", "writing the PNG")


def run_render(argv: list[str]) -> int:
    from app.api import load_scene
    from app.overrides import apply_overrides, check_scene_mesh
    from app.progress import Progress
    from app.render.headless import HeadlessRenderer
    from app.render.terms import terms_strip
    from app.scene.png import write_png

    args = render_parser().parse_args(argv)
    with Progress("render", steps=RENDER_STEPS) as progress:
        scene = load_scene(args.scene)
        if args.mesh is None:  # --mesh is checked as it is applied
            check_scene_mesh(scene, args.scene)
        scene = apply_overrides(scene, size=args.size, shading=args.shading,
                                mesh=args.mesh, material=args.material)
        with HeadlessRenderer(scene.image.width, scene.image.height) as renderer:
            progress.next()
            renderer.prepare(scene)
            progress.next()
            image = terms_strip(renderer.render_terms(scene)) if args.terms else renderer.render(scene)
        progress.next()
        try:
            write_png(args.out, image, scene)
        except OSError as exc:
            raise UsageError(f"{args.out}: cannot write the PNG: {exc.strerror or exc}") from None
        progress.next()
    return 0


def run_gui(argv: list[str]) -> int:
    if argv and not argv[0].startswith("-"):
        _refuse_unknown_subcommand(argv[0])
    args = gui_parser().parse_args(argv)
    from app.ui.window.main import run_window
    return run_window(args.scene, mesh=args.mesh, material=args.material)


def _refuse_unknown_subcommand(scene: str) -> None:
    """A bare word that is no file (`lighting-explorer rendr`) is a mistyped
    subcommand, not a scene to open in a window."""
    if os.path.exists(scene) or os.path.splitext(scene)[1] or os.sep in scene:
        return
    raise UsageError(f"no subcommand or scene file named {scene!r} "
                     f"(subcommands: {', '.join(SUBCOMMANDS)}; see {PROG} --help)")


def run_bench(argv: list[str]) -> int:
    from app.bench.cli import run_bench as bench
    return bench(argv)


def run_sweep(argv: list[str]) -> int:
    from app.sweep.cli import run_sweep as sweep, sweep_arguments
    parser = Parser(prog=f"{PROG} sweep", description="Render a contact sheet of one or two varied keys.")
    return sweep(sweep_arguments(parser).parse_args(argv))


def run_export_glsl(argv: list[str]) -> int:
    from app.export.cli import export_arguments, run_export
    parser = Parser(prog=f"{PROG} export-glsl", description="Write the scene's program as standalone GLSL.")
    return run_export(export_arguments(parser).parse_args(argv))


def run_lobe(argv: list[str]) -> int:
    from app.lecture.cli import lobe_arguments, run_lobe as lobe
    parser = Parser(prog=f"{PROG} lobe", description="Write the material's lobe in the plane of incidence as CSV.")
    return lobe(lobe_arguments(parser).parse_args(argv))


def run_figures(argv: list[str]) -> int:
    from app.lecture.cli import figures_arguments, run_figures as figures
    parser = Parser(prog=f"{PROG} figures", description="Write the lecture's figures (PNG) and figures.md.")
    return figures(figures_arguments(parser).parse_args(argv))


SUBCOMMANDS = {"render": run_render, "bench": run_bench, "sweep": run_sweep, "export-glsl": run_export_glsl,
               "lobe": run_lobe, "figures": run_figures}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    command = SUBCOMMANDS.get(argv[0]) if argv else None
    try:
        return command(argv[1:]) if command else run_gui(argv)
    except user_errors() as exc:
        print(error_line(exc), file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
