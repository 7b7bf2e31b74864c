"""The contact sheet: cells in a grid, the varied values written above the
columns and left of the rows, and the whole sweep embedded in the PNG.

Layout (first key along the columns, second down the rows):

        column key
  row   value1  value2  ...
  key
  val1  [cell]  [cell]
  val2  [cell]  [cell]

Each cell's pixels are the renderer's image untouched, so a cell equals
`render` of its scene at the cell size; the PNG's JSON gives every cell's
rectangle [x, y, w, h] (from the top-left) and full scene.
"""
from __future__ import annotations

import io
import json
import os
from dataclasses import dataclass

import numpy as np

from app.scene.errors import SceneError
from app.scene.io import scene_to_dict
from app.scene.jsonfile import write_atomic
from app.scene.png import SCENE_CHUNK_KEY
from app.scene.png_text import read_png_text
from app.sweep.labels import short_labels
from app.sweep.limits import check_sheet_size, check_sheet_text
from app.sweep.plan import Cell, Sweep, sweep_to_dict

SWEEP_CHUNK_KEY = "lighting-explorer:sweep"
SHEET_BACKGROUND = (255, 255, 255)
TEXT_COLOUR = (20, 20, 20)
KEY_COLOUR = (90, 90, 90)


def _font(size: int):
    from PIL import ImageFont
    return ImageFont.load_default(size=size)  # Pillow's own FreeType font: no system font needed


def font_size(sweep: Sweep) -> int:
    """Readable at any cell size: about a twelfth of the cell, 12 to 28 px."""
    return int(np.clip(min(sweep.size.width, sweep.size.height) // 12, 12, 28))


def _text_width(font, text: str) -> int:
    left, _, right, _ = font.getbbox(text)
    return int(right - left)


def _fit(font, text: str, width: int) -> str:
    """The text, cut at its end with an ellipsis if wider than `width` (a key's name)."""
    if _text_width(font, text) <= width:
        return text
    while len(text) > 1 and _text_width(font, text + "…") > width:
        text = text[:-1]
    return text + "…"


@dataclass(frozen=True)
class Layout:
    """Where everything goes on the sheet, in pixels from the top-left."""
    gap: int
    line: int          # height of one line of text
    left: int          # width of the row-label band (the gap alone with one key)
    top: int           # height of the header band
    cell_w: int
    cell_h: int
    rows: int
    columns: int

    @classmethod
    def of(cls, sweep: Sweep, font) -> "Layout":
        size = font_size(sweep)
        gap = max(4, size // 2)
        line = int(size * 1.3)
        rows, columns = sweep.shape
        left = gap
        if sweep.rows:
            widest = max(_text_width(font, t) for t in (*sweep.rows.labels, sweep.rows.key))
            left = min(widest, 2 * sweep.size.width) + 2 * gap
        return cls(gap, line, left, 2 * line + 2 * gap, sweep.size.width, sweep.size.height, rows, columns)

    @property
    def size(self) -> tuple[int, int]:
        return (self.left + self.columns * (self.cell_w + self.gap),
                self.top + self.rows * (self.cell_h + self.gap))

    def rect(self, row: int, column: int) -> tuple[int, int, int, int]:
        return (self.left + column * (self.cell_w + self.gap), self.top + row * (self.cell_h + self.gap),
                self.cell_w, self.cell_h)


def fitted_labels(font, labels, width: int) -> list[str]:
    """The labels as drawn in `width` pixels: shortened, if need be, keeping
    the part that tells the values apart (app.sweep.labels)."""
    return short_labels(labels, lambda text: _text_width(font, text) <= width)


def column_texts(sweep: Sweep, layout: Layout, font) -> list[str]:
    return fitted_labels(font, sweep.columns.labels, layout.cell_w)


def row_texts(sweep: Sweep, layout: Layout, font) -> list[str]:
    return fitted_labels(font, sweep.rows.labels, layout.left - 2 * layout.gap) if sweep.rows else []


def _draw_labels(draw, sweep: Sweep, layout: Layout, font) -> None:
    grid_w = layout.columns * (layout.cell_w + layout.gap) - layout.gap
    title = _fit(font, sweep.columns.key, max(grid_w, layout.cell_w))
    draw.text((layout.left + grid_w / 2, layout.gap), title, fill=KEY_COLOUR, font=font, anchor="mt")
    for c, label in enumerate(column_texts(sweep, layout, font)):
        x, y, w, _ = layout.rect(0, c)
        draw.text((x + w / 2, y - layout.gap), label, fill=TEXT_COLOUR, font=font, anchor="md")
    if sweep.rows:
        band = layout.left - 2 * layout.gap
        draw.text((layout.gap, layout.top - layout.gap), _fit(font, sweep.rows.key, band),
                  fill=KEY_COLOUR, font=font, anchor="ld")
        for r, label in enumerate(row_texts(sweep, layout, font)):
            _, y, _, h = layout.rect(r, 0)
            draw.text((layout.gap, y + h / 2), label, fill=TEXT_COLOUR, font=font, anchor="lm")


def compose(sweep: Sweep, images: dict[tuple[int, int], np.ndarray]):
    """The sheet as a PIL image, and the layout that placed it."""
    from PIL import Image, ImageDraw
    font = _font(font_size(sweep))
    layout = Layout.of(sweep, font)
    sheet = Image.new("RGB", layout.size, SHEET_BACKGROUND)
    _draw_labels(ImageDraw.Draw(sheet), sweep, layout, font)
    pixels = np.array(sheet)
    for (row, column), image in images.items():
        x, y, w, h = layout.rect(row, column)
        pixels[y:y + h, x:x + w] = image  # after the text: labels never touch a cell
    return Image.fromarray(pixels, "RGB"), layout


def sheet_json(sweep: Sweep, cells: list[Cell], layout: Layout) -> dict:
    """What the PNG embeds: the sweep, and each cell's rectangle and full scene."""
    return {"sweep": sweep_to_dict(sweep),
            "cells": [{"row": c.row, "column": c.column, "rect": list(layout.rect(c.row, c.column)),
                       "scene": scene_to_dict(c.scene)} for c in cells]}


def sheet_png(sweep: Sweep, cells: list[Cell], images: dict[tuple[int, int], np.ndarray]) -> bytes:
    """The PNG bytes: the sheet, the sweep JSON, and the base scene (so the sheet
    opens as a scene like any of our screenshots)."""
    from PIL import PngImagePlugin
    picture, layout = compose(sweep, images)
    info = PngImagePlugin.PngInfo()
    info.add_itxt(SWEEP_CHUNK_KEY, json.dumps(sheet_json(sweep, cells, layout)), zip=True)
    info.add_itxt(SCENE_CHUNK_KEY, json.dumps(scene_to_dict(sweep.base)), zip=True)
    out = io.BytesIO()
    picture.save(out, "PNG", pnginfo=info)
    return out.getvalue()


def check_sheet(sweep: Sweep, cells: list[Cell], source: str) -> None:
    """Refuse, before anything renders, a sheet too big to compose or to read
    back: its pixels (labels and margins included) and its embedded JSON."""
    layout = Layout.of(sweep, _font(font_size(sweep)))
    rows, columns = sweep.shape
    grid = f"{columns} by {rows} cells of {sweep.size.width}x{sweep.size.height}, with labels"
    check_sheet_size(*layout.size, grid, source)
    check_sheet_text(len(json.dumps(sheet_json(sweep, cells, layout))), source)


def write_sheet(path: str | os.PathLike, sweep: Sweep, cells: list[Cell],
                images: dict[tuple[int, int], np.ndarray]) -> None:
    """Write atomically: the sheet is whole or absent, never half written."""
    try:
        write_atomic(path, sheet_png(sweep, cells, images))
    except MemoryError:  # the limits leave room on most machines, not under every ulimit
        width, height = Layout.of(sweep, _font(font_size(sweep))).size
        raise SceneError(str(path), "", f"not enough memory to compose the {width}x{height} sheet") from None


def read_sheet_json(path: str | os.PathLike) -> dict | None:
    """The JSON a sheet embeds, or None for a PNG that is no sheet.

    Only the chunk list is read, as for a PNG's scene: the picture is never
    decoded, so a PNG that claims a huge image costs nothing."""
    from app.scene.jsonfile import parse_json
    text = read_png_text(path, SWEEP_CHUNK_KEY, str(path))
    return None if text is None else parse_json(text, str(path))
