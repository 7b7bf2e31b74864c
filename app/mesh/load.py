"""``load_mesh``: a scene's mesh source to a PreparedMesh."""
from __future__ import annotations

import contextlib
import math
import os
import stat
from pathlib import Path

from app.file_names import unusable_name
from app.messages import quoted

from .builtins import PREFIX, builtin_mesh, check_builtin
from .errors import MeshError
from .foreign import FOREIGN_SUFFIXES, read_foreign
from .limits import PEAK_MEMORY_FACTOR, check_file_size
from .model import MeshData, PreparedMesh
from .obj_reader import parse_obj_taking
from .prepare import prepare


def load_mesh(source: str, normalize: bool = True, crease_angle_deg: float = 180.0) -> PreparedMesh:
    """Read a built-in (``builtin:teapot``...) or a mesh file and prepare it.

    Relative paths are taken from the working directory (the scene loader
    resolves them against the scene file first). Every bad input raises
    MeshError with a one-line message.
    """
    data = read_mesh(source, crease_angle_deg)
    with memory_is_mesh_error(source):
        return prepare(data, normalize)


@contextlib.contextmanager
def memory_is_mesh_error(source: str):
    """MemoryError anywhere inside, as the one-line MeshError of `source`."""
    try:
        yield
    except MemoryError:
        raise MeshError(source, "not enough memory to load the mesh (loading takes up to "
                                f"{max(PEAK_MEMORY_FACTOR.values()):g} times the file's size: docs/limits.md)") from None


def read_mesh(source: str, crease_angle_deg: float = 180.0) -> MeshData:
    """The MeshData of a source, before re-centring and normalising."""
    with memory_is_mesh_error(source):
        return _read_mesh(source, crease_angle_deg)


def _read_mesh(source: str, crease_angle_deg: float) -> MeshData:
    _check_crease(source, crease_angle_deg)
    if source.startswith(PREFIX):
        return builtin_mesh(source)
    path = Path(source)
    if _is_dir(path, source):
        raise MeshError(source, "is a directory, not a mesh file")
    suffix = _known_suffix(path, source)
    if suffix == ".obj":
        return parse_obj_taking([_read_bytes(path, source)], source, crease_angle_deg)
    box = [_read_bytes(path, source)]  # same clear message for a missing file
    return read_foreign(path, source, crease_angle_deg, box)


def check_source(source: str) -> None:
    """MeshError for what read_mesh would refuse before reading a byte: an
    unknown built-in, a name no file can have, a missing file, a folder, a
    FIFO or device, an unknown file type, an empty file or one over the size
    limit. One stat, so that a typo is told at once (before a window is
    opened, before a sweep renders); what the file holds is read_mesh's."""
    if source.startswith(PREFIX):
        check_builtin(source)
        return
    path = Path(source)
    if _is_dir(path, source):
        raise MeshError(source, "is a directory, not a mesh file")
    _known_suffix(path, source)
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise MeshError(source, "no such file") from None
    except OSError as exc:  # _is_dir has said why for most; a race for the rest
        raise MeshError(source, f"cannot read file: {exc.strerror or exc}") from None
    if not stat.S_ISREG(info.st_mode):
        raise MeshError(source, "is not a regular file")
    if info.st_size == 0:
        raise MeshError(source, "file is empty")
    check_file_size(info.st_size, source)


def _known_suffix(path: Path, source: str) -> str:
    """The file's suffix, lower case, if a reader knows it; MeshError if not."""
    suffix = path.suffix.lower()
    if suffix != ".obj" and suffix not in FOREIGN_SUFFIXES:
        known = ", ".join(sorted([".obj", *FOREIGN_SUFFIXES]))
        kind = quoted(suffix) if suffix else "'(none)'"
        raise MeshError(source, f"unsupported mesh file type {kind} (known: {known})")
    return suffix


def _check_crease(source: str, crease_angle_deg: float) -> None:
    if not (isinstance(crease_angle_deg, (int, float)) and math.isfinite(crease_angle_deg)
            and 0.0 <= crease_angle_deg <= 180.0):
        raise MeshError(source, f"crease_angle_deg must be from 0 to 180, got {crease_angle_deg!r}")


def _is_dir(path: Path, source: str) -> bool:
    try:
        return stat.S_ISDIR(os.stat(path).st_mode)
    except (FileNotFoundError, NotADirectoryError):
        return False  # said later, once the type is known to be a mesh's
    except OSError as exc:  # a name too long, a folder without permission
        raise MeshError(source, f"cannot read file: {exc.strerror or exc}") from None
    except ValueError:  # the system was never asked: see app.file_names
        raise MeshError(source, f"cannot read file: the name {unusable_name(source)}") from None


def _read_bytes(path: Path, source: str) -> bytes:
    """The file's bytes, refused unread when it is not a plain file or over the size limit."""
    try:
        # Non-blocking, so that opening a FIFO returns at once to be refused.
        with os.fdopen(os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0)), "rb") as f:
            info = os.fstat(f.fileno())
            if not stat.S_ISREG(info.st_mode):  # a FIFO or device would never end
                raise MeshError(source, "is not a regular file")
            check_file_size(info.st_size, source)
            # One byte more than the size shows a file growing while read; never
            # ask for the limit itself, which read() would allocate at once.
            data = f.read(info.st_size + 1)
        check_file_size(len(data), source)
        return data
    except FileNotFoundError:
        raise MeshError(source, "no such file") from None
    except IsADirectoryError:
        raise MeshError(source, "is a directory, not a mesh file") from None
    except OSError as exc:
        raise MeshError(source, f"cannot read file: {exc.strerror or exc}") from None
