"""The console script `lighting-explorer` (also `python -m app`): the window,
or one of the subcommands in SUBCOMMANDS.

Exit status 0 on success, 2 on bad input with one line on stderr saying what
was wrong and where, never a traceback for a user's mistake, never a partial
output file.

Adding a subcommand is one Subcommand entry: its name, its one line for
`--help`, and two "module:function" names, one that adds its arguments to the
parser it is given and one that runs it with the parsed arguments. They are
imported only when that subcommand runs, so the window's start stays light.
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys
from dataclasses import dataclass

from app import __version__
from app.command_line import EXIT_BAD_INPUT, PROG, Parser, UsageError, error_line, user_errors
from app.render_command import RENDER_STEPS, scene_arguments
from app.output_checks import EXIT_INTERRUPTED, INTERRUPTED_LINE
from app.quiet import quiet_numpy

__all__ = ["EXIT_BAD_INPUT", "RENDER_STEPS", "SUBCOMMANDS", "Subcommand", "UsageError", "main"]


@dataclass(frozen=True)
class Subcommand:
    name: str
    help: str        # one line, listed by `lighting-explorer --help`
    arguments: str   # "module:function", function(parser) adds the arguments
    run: str         # "module:function", function(args) -> exit status

    def parser(self) -> Parser:
        parser = Parser(prog=f"{PROG} {self.name}", description=self.help[0].upper() + self.help[1:] + ".")
        _function(self.arguments)(parser)
        return parser


def _function(spec: str):
    module, name = spec.split(":")
    return getattr(importlib.import_module(module), name)


SUBCOMMANDS = {command.name: command for command in (
    Subcommand("render", "render a scene to PNG without a window",
               "app.render_command:render_arguments", "app.render_command:run_render"),
    Subcommand("bench", "measure speed against error of flat, Gouraud and Phong shading",
               "app.bench.cli:bench_arguments", "app.bench.cli:run_bench"),
    Subcommand("sweep", "render a contact sheet of one or two varied keys",
               "app.sweep.cli:sweep_arguments", "app.sweep.cli:run_sweep"),
    Subcommand("export-glsl", "write the scene's program as standalone GLSL",
               "app.export.cli:export_arguments", "app.export.cli:run_export"),
    Subcommand("lobe", "write the material's lobe in the plane of incidence as CSV",
               "app.lecture.cli:lobe_arguments", "app.lecture.cli:run_lobe"),
    Subcommand("figures", "write the lecture's figures (PNG) and figures.md",
               "app.lecture.cli:figures_arguments", "app.lecture.cli:run_figures"),
)}


def gui_parser() -> Parser:
    listed = "\n".join(f"  {name:<13} {command.help}" for name, command in SUBCOMMANDS.items())
    parser = Parser(prog=PROG, formatter_class=argparse.RawDescriptionHelpFormatter,
                    description="Explore the Phong lighting model: with no subcommand, open the window.",
                    epilog=f"subcommands (see {PROG} SUBCOMMAND --help):\n{listed}")
    parser.add_argument("scene", nargs="?", metavar="SCENE.json", help="open this scene (default scene if none)")
    scene_arguments(parser)
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    return parser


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


def run_subcommand(name: str, argv: list[str]) -> int:
    """Parse argv for the named subcommand and run it; a user's mistake raises."""
    command = SUBCOMMANDS[name]
    return _function(command.run)(command.parser().parse_args(argv))


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        with quiet_numpy():
            if argv and argv[0] in SUBCOMMANDS:
                return run_subcommand(argv[0], argv[1:])
            return run_gui(argv)
    except user_errors() as exc:
        print(error_line(exc), file=sys.stderr)
        return EXIT_BAD_INPUT
    except MemoryError:  # past what the readers check: the machine's, not the input's
        print(error_line("not enough memory to finish; nothing was written"), file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:  # every output is written atomically: nothing partial is left
        print(error_line(INTERRUPTED_LINE), file=sys.stderr)
        return EXIT_INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
