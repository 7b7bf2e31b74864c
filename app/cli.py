"""The console script `lighting-explorer`: the GUI, `render`, `bench`, `sweep` and `export-glsl`.

Exit status 0 on success, 2 on bad input with one line on stderr saying what
was wrong and where, never a traceback for a user's mistake, never a partial
output file.
"""
from __future__ import annotations

import argparse
import sys

EXIT_BAD_INPUT = 2


class UsageError(Exception):
    """A malformed command line."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, not usage + error
        raise UsageError(f"{self.prog}: {message} (see --help)")


def _user_errors() -> tuple[type[BaseException], ...]:
    from app.mesh.errors import MeshError
    from app.render.context import ContextError
    from app.scene.errors import SceneError
    return (SceneError, MeshError, ContextError, UsageError)


def _scene_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--mesh", metavar="M", help="an .obj (or .ply/.stl/.off/.glb) file, or builtin:NAME")
    parser.add_argument("--material", metavar="P", help="a preset name (emerald, gold…) or a preset .json")


def render_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="lighting-explorer render", description="Render a scene to PNG without a window.")
    parser.add_argument("scene", metavar="SCENE.json", help="a scene file (or one of our PNGs)")
    parser.add_argument("--out", required=True, metavar="OUT.png")
    parser.add_argument("--size", metavar="WxH")
    parser.add_argument("--shading", metavar="MODE", help="flat, gouraud or phong")
    _scene_arguments(parser)
    return parser


def gui_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="lighting-explorer",
                     description="Explore the Phong lighting model. Subcommands: render, bench, sweep, export-glsl.")
    parser.add_argument("scene", nargs="?", metavar="SCENE.json", help="open this scene (default scene if none)")
    _scene_arguments(parser)
    return parser


def run_render(argv: list[str]) -> int:
    from app.api import load_scene
    from app.overrides import apply_overrides
    from app.render.headless import HeadlessRenderer
    from app.screenshot import write_png

    args = render_parser().parse_args(argv)
    scene = apply_overrides(load_scene(args.scene), size=args.size, shading=args.shading,
                            mesh=args.mesh, material=args.material)
    with HeadlessRenderer(scene.image.width, scene.image.height) as renderer:
        image = renderer.render(scene)
    try:
        write_png(args.out, image, scene)
    except OSError as exc:
        raise UsageError(f"{args.out}: cannot write the PNG: {exc.strerror or exc}") from None
    return 0


def run_gui(argv: list[str]) -> int:
    args = gui_parser().parse_args(argv)
    from app.ui.main import run_window
    return run_window(args.scene, mesh=args.mesh, material=args.material)


def run_bench(argv: list[str]) -> int:
    from app.bench.cli import run_bench as bench
    return bench(argv)


def run_sweep(argv: list[str]) -> int:
    from app.sweep.cli import run_sweep as sweep, sweep_arguments
    parser = _Parser(prog="lighting-explorer sweep", description="Render a contact sheet of one or two varied keys.")
    return sweep(sweep_arguments(parser).parse_args(argv))


def run_export_glsl(argv: list[str]) -> int:
    from app.export.cli import export_arguments, run_export
    parser = _Parser(prog="lighting-explorer export-glsl", description="Write the scene's program as standalone GLSL.")
    return run_export(export_arguments(parser).parse_args(argv))


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    commands = {"render": run_render, "bench": run_bench, "sweep": run_sweep,
                "export-glsl": run_export_glsl}
    command = commands.get(argv[0]) if argv else None
    try:
        return command(argv[1:]) if command else run_gui(argv)
    except _user_errors() as exc:
        print(f"lighting-explorer: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
