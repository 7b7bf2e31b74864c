"""Reading and writing the JSON files: strict parsing, atomic writes.

Parsing refuses what Python's json module would let through by default
(NaN/Infinity literals) and marks duplicate keys so the validator can
refuse them by key path.
"""
from __future__ import annotations

import contextlib
import errno
import json
import os
import re
import secrets
import stat
import time
from pathlib import Path
from typing import Any

from app.file_names import unusable_name

from .errors import SceneError
from .limits import MAX_JSON_BYTES, MAX_NUMBER_CHARS, check_json_depth, check_json_size

# A JSON string, or one of the non-finite literals Python's json accepts.
_STRING_OR_CONSTANT = re.compile(r'"(?:[^"\\]|\\.)*"|(-?Infinity|NaN)', re.DOTALL)
# A JSON string, or a number at least MAX_NUMBER_CHARS + 1 characters long.
_STRING_OR_LONG_NUMBER = re.compile(
    r'"(?:[^"\\]|\\.)*"|(-?[0-9][0-9.eE+-]{%d,})' % MAX_NUMBER_CHARS, re.DOTALL)


class JsonObject(dict):
    """A parsed object that remembers which keys it saw more than once."""
    duplicate_keys: tuple[str, ...] = ()


def _object_from_pairs(pairs: list[tuple[str, Any]]) -> JsonObject:
    obj = JsonObject(pairs)
    if len(obj) != len(pairs):
        seen: set[str] = set()
        obj.duplicate_keys = tuple(k for k, _ in pairs if k in seen or seen.add(k))
    return obj


def _line_column(text: str, pos: int) -> tuple[int, int]:
    line = text.count("\n", 0, pos) + 1
    return line, pos - (text.rfind("\n", 0, pos) + 1) + 1


def _position(text: str, pattern: re.Pattern) -> str:
    """'line L column C' of the first match of `pattern`'s group 1 outside strings.

    json gives no position to its hooks; the first such token outside a
    string is the one it is parsing, as parsing goes left to right.
    """
    match = next((m for m in pattern.finditer(text) if m.group(1)), None)
    if match is None:  # cannot happen for text json has parsed this far
        return "somewhere"
    line, column = _line_column(text, match.start(1))
    return f"line {line} column {column}"


def _constant_refuser(text: str, source: str):
    def refuse(name: str) -> None:
        raise SceneError(source, "", f"{_position(text, _STRING_OR_CONSTANT)}: {name} is not "
                                     "allowed (every number must be finite)")
    return refuse


def _number_reader(text: str, source: str, convert):
    def read(token: str):
        # Also keeps int() from refusing (past 4300 digits) with a traceback.
        if len(token) > MAX_NUMBER_CHARS:
            raise SceneError(source, "", f"{_position(text, _STRING_OR_LONG_NUMBER)}: a number "
                                         f"of {len(token)} characters (at most {MAX_NUMBER_CHARS})")
        return convert(token)
    return read


def _decode_problem(error: json.JSONDecodeError) -> str:
    """json's message, finished: two of them end in "at", meant to be
    followed by the position that we give before them."""
    if error.msg.startswith("Invalid control character"):
        code = ord(error.doc[error.pos])
        return f"invalid control character (U+{code:04X}) in a string (write it as \\u{code:04x})"
    if error.msg.startswith("Unterminated string"):
        return "a string starts here and never ends (no closing quote)"
    return error.msg.removesuffix(" at")


def parse_json(text: str, source: str) -> Any:
    """Parse JSON text; any problem is a SceneError naming line and column.

    Texts over the limits of app.scene.limits are refused before parsing.
    """
    check_json_size(len(text), source, "the text")
    check_json_depth(text, source)
    try:
        return json.loads(text, object_pairs_hook=_object_from_pairs,
                          parse_constant=_constant_refuser(text, source),
                          parse_int=_number_reader(text, source, int),
                          parse_float=_number_reader(text, source, float))
    except json.JSONDecodeError as e:
        raise SceneError(source, "", f"invalid JSON at line {e.lineno} column {e.colno}: "
                                     f"{_decode_problem(e)}") from None
    except RecursionError:
        raise SceneError(source, "", "invalid JSON: nested too deeply") from None


def read_text(path: Path, source: str, regular_only: bool = False) -> str:
    """A file's text as UTF-8 (a leading byte-order mark is dropped)."""
    try:
        data = _read_bounded(path, source, regular_only)
    except OSError as e:
        raise SceneError(source, "", f"cannot read the file: {e.strerror or e}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SceneError(source, "", f"not valid UTF-8 (byte 0x{data[e.start]:02x} "
                                     f"at offset {e.start})") from None
    # Editors on Windows write a BOM; it carries no meaning in UTF-8.
    return text.removeprefix("\ufeff")


# How long a FIFO given as the scene may wait for a program to open it and
# write: `render <(make-scene)` has its writer at once; a FIFO that nothing
# writes to would otherwise be waited on for ever.
PIPE_WRITER_WAIT_S = 10.0
_PIPE_POLL_S = 0.05


def _read_bounded(path: Path, source: str, regular_only: bool) -> bytes:
    """The file's bytes, refused unread when over MAX_JSON_BYTES.

    regular_only: refuse a FIFO too (a preset a scene names could be one,
    and a scene from a PNG found anywhere could name it); a scene given by
    the user may be a pipe, as in `render <(make-scene)`. A device (/dev/tty
    would wait for ever, /dev/zero never end) or a folder is never read.
    """
    try:
        # Non-blocking, so that opening a FIFO returns at once to be looked at.
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except ValueError:  # the system was never asked: see app.file_names
        raise SceneError(source, "", f"cannot read the file: the name {unusable_name(path)}") from None
    with os.fdopen(fd, "rb") as f:
        info = os.fstat(f.fileno())
        if stat.S_ISREG(info.st_mode):
            check_json_size(info.st_size, source)
            # One byte more than the size shows a file growing while read;
            # never ask for the limit itself, which read() would allocate.
            data = f.read(info.st_size + 1)
        elif stat.S_ISFIFO(info.st_mode) and not regular_only:
            data = _read_pipe(f.fileno(), source)
        else:
            kind = "a regular file" if regular_only else "a regular file or a pipe"
            raise SceneError(source, "", f"cannot read the file: not {kind}")
    check_json_size(len(data), source)
    return data


def _read_pipe(fd: int, source: str) -> bytes:
    """A pipe's bytes up to MAX_JSON_BYTES + 1, once a program writes to it.

    Read without blocking, an empty read means that no program has the pipe
    open for writing (yet): looked at again until PIPE_WRITER_WAIT_S. Once
    one has (the read would block), it is waited for as any reader would.
    """
    deadline = time.monotonic() + PIPE_WRITER_WAIT_S
    while True:
        try:
            first = os.read(fd, MAX_JSON_BYTES + 1)
        except BlockingIOError:  # a writer holds it open, nothing written yet
            first = b""
            break
        if first:
            break
        if time.monotonic() >= deadline:
            raise SceneError(source, "", "cannot read the file: a pipe that no program wrote to "
                                         f"within {PIPE_WRITER_WAIT_S:g} s")
        time.sleep(_PIPE_POLL_S)
    os.set_blocking(fd, True)
    chunks, size = [first], len(first)
    while size <= MAX_JSON_BYTES:
        chunk = os.read(fd, MAX_JSON_BYTES + 1 - size)
        if not chunk:
            break
        chunks.append(chunk)
        size += len(chunk)
    return b"".join(chunks)


def read_json(path: str | os.PathLike, source: str | None = None, regular_only: bool = False) -> Any:
    """Read and parse a JSON file; errors name `source` (default: the path).

    regular_only: refuse anything but a plain file (see _read_bounded).
    """
    source = str(path) if source is None else source
    return parse_json(read_text(Path(path), source, regular_only), source)


def _compact(value: Any) -> str:
    text = json.dumps(value, allow_nan=False, ensure_ascii=False, separators=(", ", ": "))
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        # A file name that is not UTF-8 on disk reaches Python as lone
        # surrogates (\udc80-\udcff), which UTF-8 cannot hold: written as
        # JSON escapes they read back as the same name.
        text = json.dumps(value, allow_nan=False, ensure_ascii=True, separators=(", ", ": "))
    return text


def _member(value: Any) -> str:
    if isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
        return "[\n" + ",\n".join("    " + _compact(v) for v in value) + "\n  ]"
    return _compact(value)


def dumps(data: dict) -> str:
    """JSON text for a scene or preset: one top-level key a line, easy to diff."""
    members = [f"  {json.dumps(key)}: {_member(value)}" for key, value in data.items()]
    return "{\n" + ",\n".join(members) + "\n}\n"


class NotAFileError(OSError):
    """An output path holding something a write must not replace: a folder,
    a FIFO, a socket or a block device."""


# What each kind of non-regular file a write refuses is called in the
# refusal (app.export.folder refuses links and character devices too).
NOT_FILE_KINDS = ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
                  (stat.S_ISSOCK, "a socket"), (stat.S_ISBLK, "a block device"))


def write_atomic(path: str | os.PathLike, content: str | bytes) -> None:
    """Replace `path` by `content` (text as UTF-8, or bytes) so that readers see
    the old file or the new, never a part.

    The text goes to a temporary file in the same folder (so os.replace is a
    rename on one file system), is flushed to disk, then renamed over `path`.
    On any failure the temporary file is removed and `path` is untouched.

    What already sits at `path` decides the rest: a symbolic link is followed
    (its target is replaced, the link kept), an existing file's permission
    bits are kept, a character device (`/dev/null`) is written straight into,
    and anything else that is not a regular file (a folder, FIFO, socket or
    block device) is refused with NotAFileError, never replaced.
    """
    data = content.encode("utf-8") if isinstance(content, str) else content
    existing = _existing_output(Path(path))
    if existing is not None and stat.S_ISCHR(existing.st_mode):
        _write_device(path, data)
        return
    target = Path(os.path.realpath(path))  # a link's target, so the link survives
    mode = None if existing is None else stat.S_IMODE(existing.st_mode)
    try:
        _replace_file(target, data, mode)
    except OSError as exc:
        # The error names the path asked for, never the temporary file (a
        # ".out.png.5c196c25.tmp" means nothing to the user): the one place
        # that turns these into messages (describe) shows exc.filename.
        exc.filename, exc.filename2 = os.fspath(path), None
        raise


def _existing_output(path: Path) -> os.stat_result | None:
    """What sits at `path`, links followed (None if nothing); NotAFileError for
    a folder, FIFO, socket or block device."""
    if not path.name:  # Path("") is ".", the current folder: no file name at all
        raise NotAFileError(errno.EINVAL, "an empty path names no file", str(path))
    try:
        info = os.stat(path)
    except FileNotFoundError:  # nothing there, or a link to a file not yet made
        return None
    for is_kind, kind in NOT_FILE_KINDS:
        if is_kind(info.st_mode):
            raise NotAFileError(errno.EINVAL, f"it is {kind}, not a regular file; "
                                              "refusing to replace it", str(path))
    return info


def _write_device(path: str | os.PathLike, data: bytes) -> None:
    # A device cannot be renamed over (and must never be replaced): write to it.
    fd = os.open(path, os.O_WRONLY)
    with os.fdopen(fd, "wb") as f:
        f.write(data)


# Our temporary files: ".NAME.<8 hex digits>.tmp" (see _replace_file).
_TEMP_NAME = re.compile(r"\..+\.[0-9a-f]{8}\.tmp")
# A temporary file this old is a left-over of a write that was killed (kill -9,
# a power cut): no write of ours takes this long between making and renaming it.
STALE_TEMP_S = 600.0


def remove_stale_temps(folder: Path, now: float | None = None) -> list[str]:
    """Remove our own temporary files in `folder` older than STALE_TEMP_S
    (regular files only, never a link); the names removed. Failures are
    ignored: a left-over is untidy, not a reason to refuse a write."""
    now = time.time() if now is None else now
    removed = []
    with contextlib.suppress(OSError), os.scandir(folder) as entries:
        for entry in entries:
            if not _TEMP_NAME.fullmatch(entry.name):
                continue
            with contextlib.suppress(OSError):
                info = entry.stat(follow_symlinks=False)
                if stat.S_ISREG(info.st_mode) and now - info.st_mtime > STALE_TEMP_S:
                    os.unlink(entry.path)
                    removed.append(entry.name)
    return removed


def _replace_file(target: Path, data: bytes, mode: int | None) -> None:
    """The temporary file beside `target`, given `mode` (else the umask's), renamed over it."""
    remove_stale_temps(target.parent)
    temp = target.with_name(f".{target.name}.{secrets.token_hex(4)}.tmp")
    try:
        write_new_file(temp, data, mode)
        os.replace(temp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temp)
        raise
    sync_folder(target.parent)


def write_new_file(path: Path, data: bytes, mode: int | None) -> None:
    """`data` in a file made at `path` (never one already there), on disk when
    this returns, given `mode` (else the umask's: os.open with 0o666, as a
    plain open() does). A file that replaces another keeps its permissions
    this way: a 600 stays 600."""
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    with os.fdopen(fd, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    if mode is not None:
        os.chmod(path, mode)


def sync_folder(folder: Path) -> None:
    """Make renames into `folder` durable (a no-op where folders cannot be opened: Windows)."""
    with contextlib.suppress(OSError):
        fd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
