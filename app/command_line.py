"""What every `lighting-explorer` subcommand shares: its argument parser,
the error a malformed command line raises, and how a user's mistake is shown
(one line on stderr with one program prefix, exit status 2)."""
from __future__ import annotations

import argparse
import re
import sys

PROG = "lighting-explorer"
EXIT_BAD_INPUT = 2


class UsageError(Exception):
    """A malformed command line (or an output the command cannot write)."""


# A value that starts with a minus and a digit or point ("-5x10", "-.5"): none
# of our flags looks like that, so it can only be the value of the flag before.
_MINUS_NUMBER = re.compile(r"-[0-9.]")


class Parser(argparse.ArgumentParser):
    """argparse that raises UsageError with one line instead of printing usage
    and exiting. The line names no program: `error_line` adds the one prefix."""

    def error(self, message: str):
        raise UsageError(f"{message} (see {self.prog} --help)")

    def parse_known_args(self, args=None, namespace=None):
        args = sys.argv[1:] if args is None else list(args)
        return super().parse_known_args(self._joined_minus_values(args), namespace)

    def _joined_minus_values(self, args: list[str]) -> list[str]:
        """`--size -5x10` as `--size=-5x10`, so that the flag's own check says
        what is wrong with the value. argparse takes "-5x10" for a flag (only
        plain negative numbers pass) and says "expected one argument"."""
        joined: list[str] = []
        waiting = None  # a flag that takes one value, just seen
        for at, arg in enumerate(args):
            if arg == "--":  # what follows is positional, whatever it looks like
                return joined + args[at:]
            if waiting is not None and _MINUS_NUMBER.match(arg):
                joined[-1] = f"{waiting}={arg}"
                waiting = None
                continue
            joined.append(arg)
            action = self._option_string_actions.get(arg)
            waiting = arg if action is not None and action.nargs is None else None
        return joined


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
