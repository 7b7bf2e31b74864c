"""A sweep as plain data: a base scene, one or two varied keys with their values,
a cell size; and the grid of cells it makes, each a full, validated scene.

The first varied key runs along the columns, the second (if any) down the rows.
Values are stored as the JSON the validated cell scene holds at that key (an
absolute mesh path, a scaled colour), so a sweep read back from a sheet renders
the same cells wherever it is run.
"""
from __future__ import annotations

import itertools
import os
from dataclasses import dataclass
from typing import Any

from app.overrides import parse_size
from app.scene.errors import SceneError
from app.scene.io import scene_to_dict
from app.scene.light_types import type_has_cone
from app.scene.model import ImageSize, Scene
from app.scene.validate import DEFAULT_MAX_SIZE, scene_from_dict
from app.sweep.keys import get_value, parse_key, parse_value, with_value
from app.sweep.limits import check_cell_count, check_value_count
from app.sweep.mesh_files import check_mesh_files

MAX_VARIED_KEYS = 2
SWEEP_FORMAT = 1


@dataclass(frozen=True)
class Vary:
    """One varied key: its values (scene JSON) and the label each is shown with."""
    key: str
    values: tuple[Any, ...]
    labels: tuple[str, ...]


@dataclass(frozen=True)
class Sweep:
    base: Scene
    varies: tuple[Vary, ...]
    size: ImageSize

    @property
    def columns(self) -> Vary:
        return self.varies[0]

    @property
    def rows(self) -> Vary | None:
        return self.varies[1] if len(self.varies) > 1 else None

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns) of the grid."""
        return (len(self.rows.values) if self.rows else 1), len(self.columns.values)


@dataclass(frozen=True)
class Cell:
    """One cell of the grid and the scene it shows (its image size is the cell's)."""
    row: int
    column: int
    scene: Scene

    @property
    def index(self) -> tuple[int, int]:
        return self.row, self.column


def split_values(text: str) -> list[str]:
    """`3,10,100` -> ["3", "10", "100"]; commas inside [..] or {..} stay (`[1,0,0],[0,1,0]`)."""
    parts, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        depth += (ch in "[{") - (ch in "]}")
        if ch == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts]


def _label(key: str, text: str) -> str:
    if parse_key(key)[-1] == "source" and not text.startswith("builtin:"):
        return os.path.basename(text) or text  # a mesh file by its name, not its folders
    return text


def _without_stray_edges(data: dict) -> dict:
    """A light varied away from spot keeps no soft edge: edge_deg belongs to
    spot lights only (as scene_to_dict writes them), and would be refused."""
    lights = data.get("lights")
    if not isinstance(lights, list) or all(not isinstance(l, dict) or type_has_cone(l.get("type")) or
                                           "edge_deg" not in l for l in lights):
        return data
    return {**data, "lights": [{k: v for k, v in l.items() if k != "edge_deg"}
                               if isinstance(l, dict) and not type_has_cone(l.get("type")) else l for l in lights]}


def _validate(data: dict, origin: str) -> Scene:
    """The one scene validation; its error re-labelled with what the user typed."""
    try:
        return scene_from_dict(_without_stray_edges(data), max_size=DEFAULT_MAX_SIZE)
    except SceneError as exc:
        raise SceneError(origin, exc.path, exc.message) from None


def parse_vary(argument: str, base: Scene) -> Vary:
    """`KEY=V1,V2,…` against the base scene: each value typed and validated."""
    key, sep, values_text = argument.partition("=")
    key = key.strip()
    if not sep or not values_text.strip():
        raise SceneError("--vary", argument, "expected KEY=V1,V2,… (e.g. material.shininess=3,10,100)")
    data = scene_to_dict(base)
    current = get_value(data, key)
    texts = split_values(values_text)
    check_value_count(len(texts), key, "--vary")  # before validating a scene for each
    values, labels = [], []
    for text in texts:
        if not text:
            raise SceneError("--vary", key, f"empty value in {values_text!r}")
        origin = f"--vary {key}={text}"
        scene = _validate(with_value(data, key, parse_value(text, current, key, origin)), origin)
        values.append(get_value(scene_to_dict(scene), key))  # canonical: what the scene holds
        labels.append(_label(key, text))
    return Vary(key, tuple(values), tuple(labels))


def make_sweep(base: Scene, vary_arguments: list[str], size: str | None = None,
               scene_origin: str | None = None) -> Sweep:
    """A Sweep from the command line's --vary arguments and optional --size WxH.
    `scene_origin`: the base scene's file, named by an error in a mesh that
    cells keep from it (checked_cells)."""
    if not 1 <= len(vary_arguments) <= MAX_VARIED_KEYS:
        raise SceneError("--vary", "", f"expected 1 or 2 varied keys, got {len(vary_arguments)}")
    varies = tuple(parse_vary(a, base) for a in vary_arguments)
    if len(varies) == 2 and varies[0].key == varies[1].key:
        raise SceneError("--vary", varies[1].key, "is varied twice")
    cell_size = parse_size(size, DEFAULT_MAX_SIZE) if size is not None else base.image
    sweep = Sweep(base, varies, cell_size)
    checked_cells(sweep, "--vary", scene_origin)
    return sweep


def _settings(sweep: Sweep, row: int, column: int) -> list[tuple[str, Any]]:
    """The (key, value) pairs of one cell, a key before any key inside it
    (`material` before `material.specular`), so neither undoes the other."""
    pairs = [(sweep.columns.key, sweep.columns.values[column])]
    if sweep.rows:
        pairs.append((sweep.rows.key, sweep.rows.values[row]))
    return sorted(pairs, key=lambda pair: len(parse_key(pair[0])))


def cells(sweep: Sweep) -> list[Cell]:
    """Every combination, row by row, each a validated scene at the cell size."""
    data = scene_to_dict(sweep.base)
    data["image"] = {"width": sweep.size.width, "height": sweep.size.height}
    rows, columns = sweep.shape
    out = []
    for r, c in itertools.product(range(rows), range(columns)):
        cell = data
        for key, value in _settings(sweep, r, c):
            cell = with_value(cell, key, value)
        out.append(Cell(r, c, _validate(cell, _origin(sweep, r, c))))
    return out


def _origin(sweep: Sweep, row: int, column: int) -> str:
    """How an error names a cell: the --vary values that make it."""
    origin = f"--vary {sweep.columns.key}={sweep.columns.labels[column]}"
    if sweep.rows:
        origin += f" with {sweep.rows.key}={sweep.rows.labels[row]}"
    return origin


def checked_cells(sweep: Sweep, source: str, scene_origin: str | None = None) -> list[Cell]:
    """The cells, refused before anything renders: too many of them (counted
    before a scene is validated for each), any combination not a valid scene,
    or a mesh file that cannot be one (app.sweep.mesh_files). A mesh the
    cells keep from the base scene is told as `scene_origin`'s where given
    (the scene file's typo, not a --vary value's); one no cell keeps (every
    cell varies it) is not checked."""
    check_cell_count(*sweep.shape, source)
    grid = cells(sweep)
    first_cells: dict[str, str] = {}
    for cell in grid:
        kept = scene_origin is not None and cell.scene.mesh.source == sweep.base.mesh.source
        first_cells.setdefault(cell.scene.mesh.source, scene_origin if kept else _origin(sweep, cell.row, cell.column))
    check_mesh_files(first_cells)
    return grid


def sweep_to_dict(sweep: Sweep) -> dict:
    """The sweep as JSON: enough to render it again."""
    return {"format": SWEEP_FORMAT, "scene": scene_to_dict(sweep.base),
            "size": [sweep.size.width, sweep.size.height],
            "vary": [{"key": v.key, "values": list(v.values), "labels": list(v.labels)}
                     for v in sweep.varies]}


def sweep_from_dict(data: Any, source: str, size: str | None = None) -> Sweep:
    """A sweep read back from a sheet (`sweep_to_dict`'s form), validated again."""
    try:
        scene = data["scene"]
        varies = tuple(Vary(str(v["key"]), tuple(v["values"]), tuple(str(x) for x in v["labels"]))
                       for v in data["vary"])
        width, height = (int(x) for x in data["size"])
        ok = 1 <= len(varies) <= MAX_VARIED_KEYS and all(len(v.values) == len(v.labels) > 0 for v in varies)
    except (KeyError, TypeError, ValueError):
        ok = False
    if not ok:
        raise SceneError(source, "", "the embedded sweep is malformed")
    cell_size = parse_size(size if size is not None else f"{width}x{height}", DEFAULT_MAX_SIZE)
    sweep = Sweep(_validate(scene, source), varies, cell_size)
    checked_cells(sweep, source)  # every key and value checked again, as for a typed sweep
    return sweep
