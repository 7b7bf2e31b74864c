"""The scene text chunk of a PNG, read without decoding the picture.

Only the chunk list is walked: each chunk's length and type, skipping the
data of all but text chunks, so a PNG that claims a huge image costs nothing
and a corrupt image still gives back its scene. The text is read only up to
MAX_PNG_TEXT_BYTES, compressed and decompressed.
"""
from __future__ import annotations

import os
import stat
import struct
import zlib
from typing import BinaryIO

from app.file_names import unusable_name

from .errors import SceneError
from .limits import MAX_PNG_CHUNKS, MAX_PNG_TEXT_BYTES

SCENE_CHUNK_KEY = "lighting-explorer:scene"  # the keyword of the chunk our PNGs carry
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_TEXT_CHUNKS = (b"tEXt", b"zTXt", b"iTXt")
_MAX_KEYWORD = 79  # the PNG specification's limit, plus its NUL below
_MAX_CHUNK = 2 ** 31 - 1


class _Corrupt(Exception):
    """The PNG is malformed; the message says how."""


def read_png_text(path: str | os.PathLike, keyword: str, source: str) -> str | None:
    """The text of the first tEXt/zTXt/iTXt chunk named `keyword`, or None
    if the PNG has none; SceneError if it is no PNG, corrupt or over the limit."""
    try:
        with _open_file(path, source) as f:
            return _find_text(f, keyword.encode("latin-1"), source)
    except OSError as exc:
        raise SceneError(source, "", f"cannot read the PNG: {exc.strerror or exc}") from None
    except _Corrupt as exc:
        raise SceneError(source, "", f"cannot read the PNG: {exc}") from None


def _open_file(path: str | os.PathLike, source: str) -> BinaryIO:
    try:
        # Non-blocking, so that opening a FIFO returns at once to be refused.
        f = os.fdopen(os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0)), "rb")
    except ValueError:  # the system was never asked: see app.file_names
        raise SceneError(source, "", f"cannot read the PNG: the name {unusable_name(path)}") from None
    if not stat.S_ISREG(os.fstat(f.fileno()).st_mode):
        f.close()
        raise SceneError(source, "", "cannot read the PNG: not a regular file")
    return f


def _find_text(f: BinaryIO, keyword: bytes, source: str) -> str | None:
    if f.read(len(PNG_SIGNATURE)) != PNG_SIGNATURE:
        raise _Corrupt("not a PNG file (no PNG signature)")
    for walked in range(MAX_PNG_CHUNKS):
        length, kind = _chunk_header(f)
        if walked == 0 and kind != b"IHDR":
            raise _Corrupt("the first chunk is not IHDR")
        if kind == b"IEND":
            return None
        if kind in _TEXT_CHUNKS and _keyword_matches(f, keyword, length):
            _check_text_size(length, source, "compressed" if kind != b"tEXt" else "")
            return _text_of(kind, _chunk_data(f, kind, length), len(keyword) + 1, source)
        f.seek(length + 4, os.SEEK_CUR)  # the data and its CRC
    raise SceneError(source, "", f"no scene among the first {MAX_PNG_CHUNKS} chunks "
                                 "(a PNG of ours has it near the start)")


def _chunk_header(f: BinaryIO) -> tuple[int, bytes]:
    header = f.read(8)
    if len(header) < 8:
        raise _Corrupt("the file ends before its IEND chunk")
    length, kind = struct.unpack(">I4s", header)
    if length > _MAX_CHUNK or not kind.isalpha():
        raise _Corrupt(f"a malformed chunk header at byte {f.tell() - 8}")
    return length, kind


def _keyword_matches(f: BinaryIO, keyword: bytes, length: int) -> bool:
    """Whether the chunk's data starts with `keyword` and its NUL; the file
    is left at the start of the data."""
    start = f.tell()
    head = f.read(min(length, _MAX_KEYWORD + 1))
    f.seek(start)
    return head.startswith(keyword + b"\0")


def _check_text_size(size: int, source: str, how: str) -> None:
    if size > MAX_PNG_TEXT_BYTES:
        what = f"{how} scene text" if how else "scene text"
        raise SceneError(source, "", f"the embedded {what} is {size} bytes, more than the "
                                     f"{MAX_PNG_TEXT_BYTES} a scene may have")


def _chunk_data(f: BinaryIO, kind: bytes, length: int) -> bytes:
    data = f.read(length)
    crc = f.read(4)
    if len(data) < length or len(crc) < 4:
        raise _Corrupt("the file ends inside the scene chunk")
    if struct.unpack(">I", crc)[0] != zlib.crc32(kind + data):
        raise _Corrupt("the scene chunk is corrupt (CRC mismatch)")
    return data


def _text_of(kind: bytes, data: bytes, skip: int, source: str) -> str:
    """The text of a chunk's data after its keyword and NUL (`skip` bytes)."""
    rest = data[skip:]
    if kind == b"tEXt":
        return rest.decode("latin-1")
    if kind == b"zTXt":
        if rest[:1] != b"\0":
            raise _Corrupt("unknown compression method in the scene chunk")
        return _inflate(rest[1:], source).decode("latin-1")
    return _itxt_text(rest, source)


def _itxt_text(rest: bytes, source: str) -> str:
    """iTXt: compression flag and method, language tag, translated keyword, text."""
    if len(rest) < 2:
        raise _Corrupt("the scene chunk is cut short")
    compressed, method = rest[0], rest[1]
    fields = rest[2:].split(b"\0", 2)
    if len(fields) < 3 or compressed not in (0, 1) or (compressed and method != 0):
        raise _Corrupt("the scene chunk's iTXt header is malformed")
    text = _inflate(fields[2], source) if compressed else fields[2]
    try:
        return text.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise _Corrupt(f"the scene text is not valid UTF-8 (at byte {exc.start})") from None


def _inflate(data: bytes, source: str) -> bytes:
    """zlib data, refused past MAX_PNG_TEXT_BYTES without inflating more."""
    inflater = zlib.decompressobj()
    try:
        text = inflater.decompress(data, MAX_PNG_TEXT_BYTES + 1)
    except zlib.error as exc:
        raise _Corrupt(f"the scene text does not decompress ({exc})") from None
    if len(text) > MAX_PNG_TEXT_BYTES:
        raise SceneError(source, "", f"the embedded scene text inflates past the "
                                     f"{MAX_PNG_TEXT_BYTES} bytes a scene may have")
    if not inflater.eof:
        raise _Corrupt("the scene text's compressed data is cut short")
    return text
