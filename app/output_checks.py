"""What the commands check about an --out before any work: it is not one of
the command's own inputs, and it replaces no file of another kind unless
--force says so; and how an interrupted command ends (Ctrl+C: one line,
exit 130, no partial file, since every output is written atomically).

Kept out of app/cli.py so that each command calls it in a line or two.
"""
from __future__ import annotations

import os
import stat
from collections.abc import Iterable

from app.command_line import UsageError
from app.messages import shown

EXIT_INTERRUPTED = 130  # 128 + SIGINT, what a shell reports for a Ctrl+C
INTERRUPTED_LINE = "interrupted (Ctrl+C): nothing was written"


def check_output(out: str, inputs: Iterable[str | None], suffix: str = ".png",
                 force: bool = False) -> None:
    """UsageError when writing `out` would destroy an input or a file of
    another kind. An input is the same file when both names reach one inode
    (a symbolic or hard link counts) or resolve to one path."""
    info = _stat(out)
    for source in inputs:
        if source and _same_file(out, info, source):
            raise UsageError(f"--out {shown(out)}: is the same file as the input {shown(source)}; "
                             "writing the output would destroy it (choose another --out)")
    if info is None or not stat.S_ISREG(info.st_mode) or force:
        return
    kind = os.path.splitext(out)[1]
    if kind.lower() != suffix:
        named = repr(kind) if kind else "no suffix"
        raise UsageError(f"--out {shown(out)}: an existing file with {named}, not a {suffix} "
                         f"file: not replaced (pass --force to replace it)")


def force_argument(parser, kind: str = "PNG") -> None:
    """--force on a command's parser: replace an existing file of another kind."""
    parser.add_argument("--force", action="store_true",
                        help=f"replace an existing --out even if it is not a {kind}")


def _stat(path: str) -> os.stat_result | None:
    try:
        return os.stat(path)
    except (OSError, ValueError):  # not there (or no usable name): nothing to destroy
        return None


def _same_file(out: str, out_info: os.stat_result | None, source: str) -> bool:
    source_info = _stat(source)
    if out_info is not None and source_info is not None:
        return (out_info.st_dev, out_info.st_ino) == (source_info.st_dev, source_info.st_ino)
    try:
        return os.path.realpath(out) == os.path.realpath(source)
    except (OSError, ValueError):
        return False


def mesh_file(source: str | None) -> str | None:
    """A mesh source that names a file (a built-in names none)."""
    from app.mesh.builtins import PREFIX
    return None if source is None or source.startswith(PREFIX) else source


def preset_file(material: str | None) -> str | None:
    """--material as a file, when it names one (a preset name names none)."""
    return material if material and os.path.exists(material) else None


def scene_preset_file(scene_path: str) -> str | None:
    """The preset file a scene file (or one of our PNGs) names at `material`,
    relative to the scene's folder as the loader reads it; None for a preset
    name, an inline material or a scene that cannot be read again (a pipe).
    The loaded Scene keeps only the material's values, not where they came
    from, so the file is read a second time for its name."""
    from pathlib import Path

    from app.scene.errors import SceneError
    from app.scene.jsonfile import read_json
    from app.scene.materials import looks_like_path
    from app.scene.png import is_png, read_png_scene
    try:
        if not os.path.isfile(scene_path):
            return None
        data = read_png_scene(scene_path) if is_png(scene_path) else read_json(scene_path)
    except (SceneError, OSError, ValueError):
        return None
    value = data.get("material") if isinstance(data, dict) else None
    if not (isinstance(value, str) and value and looks_like_path(value)):
        return None
    return str(Path(scene_path).absolute().parent / value)


__all__ = ["EXIT_INTERRUPTED", "INTERRUPTED_LINE", "check_output", "force_argument",
           "mesh_file", "preset_file", "scene_preset_file"]
