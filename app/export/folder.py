"""An export's files written into a folder whole or not at all.

Every file goes first into a hidden staging folder on the destination's file
system; only once all of them are complete are they renamed into place. So a
full disk, or anything else that fails while writing, leaves the destination
as it was (and the staging folder is removed). What could make a rename fail
(a folder where a file goes) is refused before the first byte is written.
Into an existing folder the files move one rename each: should one of those
renames fail all the same (the folder changed under the export, a file
system error), the files moved before it stay new; each file is whole.

A new folder is staged beside its place and renamed there whole. An existing
one is staged inside itself: the only place sure to be on its file system
(it may be a mount point) and writable (`--out ~`: a user may not write /home).

The export owns a fixed set of names: one of them left by an earlier export
that this one does not write (flat shading's mesh.geom, after a Phong
export) is removed, so the folder never holds a stale stage. Other files in
the folder are never touched. A staging folder left by an export that was
killed (kill -9, a power cut) is removed by the next export into that
folder, once older than any export takes (STALE_TEMP_S, as for temporary
files): only our own name pattern, only a real folder of plain files.
"""
from __future__ import annotations

import contextlib
import errno
import os
import re
import secrets
import time
import shutil
import stat
from pathlib import Path

from app.scene.jsonfile import NOT_FILE_KINDS, STALE_TEMP_S, sync_folder, write_new_file

# How each kind of thing in the way is called in a refusal: what any write
# refuses, and links and devices, which an export's own files never are.
_KINDS = (*NOT_FILE_KINDS, (stat.S_ISLNK, "a symbolic link"), (stat.S_ISCHR, "a character device"))


class InTheWay(OSError):
    """Something at the destination the export must not replace; `filename`
    is its path."""


def replace_files(folder: str | os.PathLike, files: dict[str, str | bytes], owned: tuple[str, ...]) -> None:
    """Make `folder` (and its parents, if missing) hold exactly `files` of the
    names in `owned`: each written (text as UTF-8, bytes as they are), the
    other owned names removed.

    OSError (InTheWay before anything is written) on failure; then `folder`
    is as it was and no staging folder is left.
    """
    named = Path(folder)  # as the user wrote it, for messages
    folder = Path(os.path.realpath(folder))  # a link to a folder: the files go into its target
    _check_destination(folder, files, named)
    is_new = not folder.exists()
    folder.parent.mkdir(parents=True, exist_ok=True)
    for where in (folder.parent,) if is_new else (folder.parent, folder):
        remove_stale_stagings(where, folder.name)
    staging = _make_staging(folder.parent if is_new else folder, folder.name)
    try:
        for name, text in files.items():
            data = text if isinstance(text, bytes) else text.encode("utf-8")
            write_new_file(staging / name, data, _mode_of(folder / name))
        if is_new:  # the folder appears with every file in it at once
            os.rename(staging, folder)
        else:
            _move_in(staging, folder, files, owned)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    sync_folder(folder)
    sync_folder(folder.parent)


def _check_destination(folder: Path, files: dict[str, str], named: Path) -> None:
    """InTheWay, naming the path as `named`, for what would make a rename fail
    or replace what is not an earlier export's file."""
    if folder.exists() and not folder.is_dir():
        raise InTheWay(errno.ENOTDIR, f"it is {_kind(folder) or 'a file'}, not a folder", str(named))
    for name in files:
        kind = _kind(folder / name)
        if kind is not None:
            raise InTheWay(errno.EINVAL, f"it is {kind}, not a regular file; refusing to replace it",
                           str(named / name))


def _kind(path: Path) -> str | None:
    """What non-regular thing sits at `path` (the link itself, not followed); None
    for a regular file or nothing."""
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return None
    return next((kind for is_kind, kind in _KINDS if is_kind(mode)), None)


def remove_stale_stagings(where: Path, name: str, now: float | None = None) -> list[str]:
    """Remove from `where` the staging folders of exports into `name`
    (".NAME.<8 hex digits>.export") older than STALE_TEMP_S: real folders
    (never a link) holding only plain files, as ours do. The names removed;
    failures are ignored (a left-over is untidy, not a reason to refuse)."""
    now = time.time() if now is None else now
    pattern = re.compile(rf"\.{re.escape(name)}\.[0-9a-f]{{8}}\.export")
    removed = []
    with contextlib.suppress(OSError), os.scandir(where) as entries:
        for entry in entries:
            with contextlib.suppress(OSError):
                if pattern.fullmatch(entry.name) and _is_stale_staging(Path(entry.path), now):
                    shutil.rmtree(entry.path)
                    removed.append(entry.name)
    return removed


def _is_stale_staging(path: Path, now: float) -> bool:
    info = os.lstat(path)
    if not stat.S_ISDIR(info.st_mode) or now - info.st_mtime <= STALE_TEMP_S:
        return False
    return all(_is_regular(inside) for inside in path.iterdir())


def _make_staging(where: Path, name: str) -> Path:
    # os.mkdir, not tempfile.mkdtemp: a new DIR renamed from it gets the
    # umask's mode, as `mkdir` would give it, not mkdtemp's 700.
    staging = where / f".{name}.{secrets.token_hex(4)}.export"
    os.mkdir(staging)
    return staging


def _mode_of(path: Path) -> int | None:
    """The permission bits a replaced file keeps (None: nothing there)."""
    with contextlib.suppress(FileNotFoundError):
        return stat.S_IMODE(os.lstat(path).st_mode)
    return None


def _move_in(staging: Path, folder: Path, files: dict[str, str], owned: tuple[str, ...]) -> None:
    """Each staged file renamed over its place (one file system: each rename is
    whole), then an earlier export's owned files this one did not write removed."""
    for name in files:
        os.replace(staging / name, folder / name)
    for name in owned:
        if name not in files and _is_regular(folder / name):
            os.unlink(folder / name)


def _is_regular(path: Path) -> bool:
    try:
        return stat.S_ISREG(os.lstat(path).st_mode)
    except FileNotFoundError:
        return False


