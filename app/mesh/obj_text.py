"""OBJ bytes to clean ASCII-ish lines: encodings, continuations, comments.

The result keeps one logical line per ``\\n`` so that the vectorised parser can
find records by their first bytes; a line map turns logical line indices back
into the file's own (1-based) line numbers for error messages.
"""
from __future__ import annotations

import re

import numpy as np

from app.messages import quoted

from .errors import MeshError

_UTF8_BOM = b"\xef\xbb\xbf"
# Longest first: the UTF-32 LE mark starts with the UTF-16 LE one.
_BOMS = (
    (b"\xff\xfe\x00\x00", "utf-32-le"),
    (b"\x00\x00\xfe\xff", "utf-32-be"),
    (b"\xff\xfe", "utf-16-le"),
    (b"\xfe\xff", "utf-16-be"),
)
# Whitespace other than newline becomes a plain space, so tokens split on b" ".
_SPACES = bytes.maketrans(b"\t\r\v\f", b"    ")
# Control bytes never found in a text OBJ: their presence means binary data.
_BINARY = bytes(c for c in range(32) if c not in b"\t\n\r\v\f")
_ALL_BUT_BINARY = bytes(c for c in range(256) if c not in _BINARY)
# The bytes that call for more than reading as is: binary data, other
# whitespace, a line continuation, a comment. One pass that keeps only these
# (none, or a header's few '#', in the usual file) answers every "is there
# one?" below, where a search of the whole text for each would cost a pass each.
_ALL_BUT_RARE = bytes(c for c in range(256) if c not in _BINARY + b"\t\r\v\f\\#")
_CONTINUATION = re.compile(rb"\\\r?\n")
_COMMENT = re.compile(rb"#[^\n]*")
_LEADING_SPACES = re.compile(rb"(?m)^[ \t]+")
# MSVC's printf spells NaN and infinity "1.#IND", "-1.#QNAN", "1.#INF". The '#'
# would start a comment and leave "1." behind, read as 1.0 without a word; in
# a vertex line (before any real comment) such a token is refused by name.
_MSVC_SPECIAL = re.compile(rb"(?m)^ *v +[^#\n]*?(?<![^ ])([-+]?[0-9]+\.#(?:IND|QNAN|SNAN|INF)[0-9]*)")
# A handful of comments (a header) is dealt with by slicing, which beats a
# regex pass over a large file; a file full of comments uses the regex.
_MANY_COMMENTS = 10000
_NEWLINE = ord("\n")


class ObjText:
    """Cleaned OBJ text: ``data`` ends with a newline, one record per line."""

    def __init__(self, data: bytes, physical_line: np.ndarray | None):
        self.data = data
        self._physical_line = physical_line

    def line_number(self, logical_index: int) -> int:
        """The file's 1-based line number of a logical (joined) line."""
        if self._physical_line is None:
            return int(logical_index) + 1
        return int(self._physical_line[logical_index]) + 1


def clean_obj_text(raw: bytes, name: str, keep_comments: bool = False) -> ObjText:
    """Decode and normalise an OBJ file's bytes, refusing binary data.

    keep_comments: leave trailing comments in (for messages that quote a
    line as written); logical lines are the same either way.
    """
    if not raw:
        raise MeshError(name, "file is empty")
    data = _decode(raw, name)
    rare = data.translate(None, _ALL_BUT_RARE)
    _refuse_binary(rare, data, name)
    physical_line = None
    # The costlier rewrites of a large file run only when the byte they deal
    # with occurs at all (a continuation's own '\r' is gone after it, so the
    # translate below may then change nothing: the same result).
    if b"\\" in rare and (b"\\\n" in data or b"\\\r\n" in data):
        physical_line = _logical_line_starts(data)
        data = _CONTINUATION.sub(b" ", data)
    if any(space in rare for space in (b"\t", b"\r", b"\v", b"\f")):
        data = data.translate(_SPACES)
    if b"#" in rare and b".#" in data:
        _refuse_msvc_specials(data, name, ObjText(data, physical_line))
    if b"#" in rare and not keep_comments:
        data = _strip_comments(data)
    if not data.endswith(b"\n"):
        data += b"\n"
    return ObjText(data, physical_line)


def strip_leading_spaces(data: bytes) -> bytes:
    """Indented records ("  v 1 2 3") made flush, line numbers unchanged."""
    return _LEADING_SPACES.sub(b"", data)


def _decode(raw: bytes, name: str) -> bytes:
    """Bytes in UTF-8 whatever the byte-order mark said."""
    if raw.startswith(_UTF8_BOM):
        return raw[len(_UTF8_BOM):]
    for bom, codec in _BOMS:
        if raw.startswith(bom):
            try:
                return raw[len(bom):].decode(codec).encode("utf-8")
            except UnicodeDecodeError as exc:
                raise MeshError(name, f"invalid {codec} text at byte {exc.start}") from None
    # Without a mark the file is taken as UTF-8; only ASCII matters to the
    # parser, so stray non-UTF-8 bytes in comments or names are let through.
    return raw


def _refuse_binary(rare: bytes, data: bytes, name: str) -> None:
    """rare: the bytes of `data` that _ALL_BUT_RARE keeps."""
    if rare.translate(None, _ALL_BUT_BINARY):
        at = re.search(b"[" + re.escape(_BINARY) + b"]", data).start()
        raise MeshError(name, f"binary data at byte {at}: not an OBJ text file")


def _refuse_msvc_specials(data: bytes, name: str, text: ObjText) -> None:
    match = _MSVC_SPECIAL.search(data)
    if match:
        line = text.line_number(data.count(b"\n", 0, match.start()))
        token = quoted(match.group(1).decode("ascii"))
        raise MeshError(name, f"vertex has non-finite coordinate {token} (MSVC's spelling of "
                              "NaN or infinity)", line)


def _strip_comments(data: bytes) -> bytes:
    """Comments after a record ("v 1 2 3 # tip") cut off, newlines kept.

    Whole comment lines need nothing: a line starting with '#' is not a
    record. Only a record's trailing comment must go before its numbers
    are parsed, and the file is copied only if there is one.
    """
    pieces, kept_from, at, seen = [], 0, data.find(b"#"), 0
    while at >= 0:
        seen += 1
        if seen > _MANY_COMMENTS:
            return _COMMENT.sub(b"", data)
        end = data.find(b"\n", at)
        end = len(data) if end < 0 else end
        if at > 0 and data[at - 1] != _NEWLINE and at >= kept_from:
            pieces.append(data[kept_from:at])
            kept_from = end
        at = data.find(b"#", end)
    if not pieces:
        return data
    pieces.append(data[kept_from:])
    return b"".join(pieces)


def _logical_line_starts(data: bytes) -> np.ndarray:
    """For each logical line, the 0-based physical line it starts on."""
    buf = np.frombuffer(data, np.uint8)
    newlines = np.flatnonzero(buf == 10)
    before = newlines - 1
    continued = (before >= 0) & (buf[np.maximum(before, 0)] == 92)
    crlf = (before >= 1) & (buf[np.maximum(before, 0)] == 13)
    continued |= crlf & (buf[np.maximum(before - 1, 0)] == 92)
    # Physical line i+1 starts a logical line unless newline i was escaped.
    starts_logical = np.concatenate(([True], ~continued))
    return np.flatnonzero(starts_logical)
