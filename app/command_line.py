"""What every `lighting-explorer` subcommand shares: its argument parser,
the error a malformed command line raises, and how a user's mistake is shown
(one line on stderr with one program prefix, exit status 2)."""
from __future__ import annotations

import argparse

PROG = "lighting-explorer"
EXIT_BAD_INPUT = 2


class UsageError(Exception):
    """A malformed command line (or an output the command cannot write)."""


class Parser(argparse.ArgumentParser):
    """argparse that raises UsageError with one line instead of printing usage
    and exiting. The line names no program: `error_line` adds the one prefix."""

    def error(self, message: str):
        raise UsageError(f"{message} (see {self.prog} --help)")


def output_path(text: str) -> str:
    """argparse `type` of every --out: an empty path is refused at once, before
    any work (it would otherwise mean the current folder, or no file name)."""
    if text == "":
        raise argparse.ArgumentTypeError("expected a path, got an empty one")
    return text


def user_errors() -> tuple[type[BaseException], ...]:
    """The exceptions that are a user's mistake: one line, never a traceback."""
    from app.mesh.errors import MeshError
    from app.render.context import ContextError
    from app.scene.errors import SceneError
    return (SceneError, MeshError, ContextError, UsageError)


def error_line(exc: BaseException) -> str:
    """The one stderr line for a user's mistake, with the program's name once."""
    return f"{PROG}: {exc}"
