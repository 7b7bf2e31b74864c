"""The one guarded way to read a file the window reads at start (settings,
session, the shader lab's kept text, user presets): whatever is wrong with
it (not UTF-8, nested too deep, the wrong types, unreadable) it is set aside
as <name>.corrupt-YYYYmmdd-HHMMSS with a message for the status line, and
the window starts without it. A file that is not there is a first start.

It lives outside app.ui so that the window's parts (wherever they move) all
call this one reader.
"""
from __future__ import annotations

import logging
import os
import stat
import time
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from app.messages import one_line

log = logging.getLogger(__name__)
T = TypeVar("T")


def set_aside(path: Path, now: float | None = None) -> Path:
    """Rename a corrupt file to <name>.corrupt-YYYYmmdd-HHMMSS (never deleted:
    the user may want it back) and return the new path."""
    stamp = time.strftime("%Y%m%d-%H%M%S", time.localtime(now))
    target = path.with_name(f"{path.name}.corrupt-{stamp}")
    counter = 1
    while target.exists():  # two corruptions within one second keep both
        counter += 1
        target = path.with_name(f"{path.name}.corrupt-{stamp}-{counter}")
    path.rename(target)
    return target


def read_startup_file(path: Path, what: str, read: Callable[[Path], T]) -> tuple[T | None, str | None]:
    """(what `read(path)` gives, None), (None, None) when there is no file, or
    (None, a message) when reading it failed in any way: the file is then set
    aside (if it is a regular file) so the next start does not meet it again."""
    try:
        info = os.stat(path)
    except FileNotFoundError:
        return None, None
    except (OSError, ValueError) as exc:
        return None, one_line(f"the {what} {path} cannot be read: {_problem(exc)}")
    try:
        return read(path), None
    except RecursionError:
        problem = "nested too deep to read"
    except MemoryError:
        problem = "too big for the memory left"
    except Exception as exc:  # noqa: BLE001: any problem of a start-up file must not stop the window
        problem = _problem(exc)
    if not stat.S_ISREG(info.st_mode):  # a folder in its place: not ours to move
        return None, one_line(f"the {what} {path} is unusable ({problem}); it is not a regular file")
    try:
        aside = set_aside(path)
    except OSError as rename_error:
        return None, one_line(f"the {what} is unusable ({problem}) and could not be set aside: {rename_error}")
    log.warning("%s %s set aside as %s: %s", what, path, aside, problem)
    return None, one_line(f"the {what} was unusable and was set aside as {aside.name}: {problem}")


def _problem(exc: BaseException) -> str:
    message = getattr(exc, "message", None) or str(exc) or type(exc).__name__
    if isinstance(exc, OSError) and exc.strerror:
        message = exc.strerror
    return message
