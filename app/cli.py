"""The console script `lighting-explorer`: the GUI, `render`, `bench`, `sweep` and `export-glsl`.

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
    parser.add_argument("--max-error", type=max_error_levels, default=0.0, metavar="LEVELS",
                        help="draw the coarsest level of detail whose picture stays within LEVELS (8-bit "
                             "levels) of the full mesh's outside at most 0.1%% of its pixels (Phong; the "
                             "levels are built first); default 0: the full mesh")
    _scene_arguments(parser)
    return parser


def max_error_levels(text: str) -> float:
    """argparse `type` of --max-error: a number from 0 to 255, refused at once."""
    from app.render.headless import HeadlessRenderer
    from app.scene.errors import SceneError
    try:
        return HeadlessRenderer.check_max_error(float(text))
    except (ValueError, SceneError):
        raise argparse.ArgumentTypeError(f"expected a number of 8-bit levels from 0 to 255, got {text!r}") from None


def gui_parser() -> argparse.ArgumentParser:
    parser = Parser(prog=PROG,
                    description="Explore the Phong lighting model. Subcommands: render, bench, sweep, export-glsl.")
    parser.add_argument("scene", nargs="?", metavar="SCENE.json", help="open this scene (default scene if none)")
    _scene_arguments(parser)
    return parser


RENDER_STEPS = ("reading the scene", "loading the mesh", "drawing", "writing the PNG")


def run_render(argv: list[str]) -> int:
    from app.api import load_scene
    from app.overrides import apply_overrides, check_scene_mesh
    from app.progress import Progress
    from app.render.headless import HeadlessRenderer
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
            image = renderer.render(scene, max_error=args.max_error)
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


SUBCOMMANDS = {"render": run_render, "bench": run_bench, "sweep": run_sweep, "export-glsl": run_export_glsl}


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
