"""The limits of a sweep, checked before any cell renders.

Every cell is rendered and held in memory until the sheet is composed, and
the sheet's PNG carries each cell's full scene: past these limits a sweep
would run for minutes and then fail (out of memory, or a sheet that cannot
be read back), so it is refused up front with one line saying which limit
and what was asked. docs/limits.md lists them for users.
"""
from __future__ import annotations

from app.scene.errors import SceneError
from app.scene.limits import MAX_PNG_TEXT_BYTES
from app.scene.validate import DEFAULT_MAX_SIZE

# A 16 x 16 grid. Each cell's full scene is 1 to 3 KB of JSON (one light to
# the eight a scene may have), so 256 of them stay inside the text a sheet
# may carry and still be read back; and 16 cells across the widest sheet
# are still 500 pixels each.
MAX_CELLS = 256
# Each side, as for a single render (the usual GL limit on a framebuffer).
MAX_SHEET_SIDE = DEFAULT_MAX_SIZE
# 8192 x 8192: 192 MiB of RGB, and the command's peak is about five times
# the sheet's RGB (931 MB for a 13856 x 4714 sheet); and under Pillow's 89,478,485-pixel decompression-bomb
# guard, so programs built on Pillow open the sheet without a warning.
MAX_SHEET_PIXELS = 8192 * 8192
# The sweep JSON the sheet embeds: what reading a sheet back accepts.
MAX_SHEET_TEXT_BYTES = MAX_PNG_TEXT_BYTES


def check_value_count(count: int, key: str, source: str) -> None:
    """One key's values: each is a column (or row) of cells."""
    if count > MAX_CELLS:
        raise SceneError(source, key, f"{count} values, more than the {MAX_CELLS} cells a sweep may have")


def check_cell_count(rows: int, columns: int, source: str) -> None:
    if rows * columns > MAX_CELLS:
        raise SceneError(source, "", f"{columns} columns by {rows} rows are {rows * columns} cells, "
                                     f"more than the {MAX_CELLS} a sweep may have")


def check_sheet_size(width: int, height: int, grid: str, source: str) -> None:
    """The sheet's pixels, labels and margins included; `grid` says what made them."""
    asked = f"the sheet would be {width}x{height} pixels ({grid})"
    if max(width, height) > MAX_SHEET_SIDE:
        raise SceneError(source, "", f"{asked}, more than the {MAX_SHEET_SIDE} a side may have")
    if width * height > MAX_SHEET_PIXELS:
        raise SceneError(source, "", f"{asked}, {width * height} in all, more than the "
                                     f"{MAX_SHEET_PIXELS} (8192x8192) a sheet may have")


def check_sheet_text(size: int, source: str) -> None:
    if size > MAX_SHEET_TEXT_BYTES:
        raise SceneError(source, "", f"the sheet would carry {size} bytes of sweep JSON (every cell's "
                                     f"full scene), more than the {MAX_SHEET_TEXT_BYTES} a sheet may carry "
                                     "to be read back: fewer cells, or fewer lights")
