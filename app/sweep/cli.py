"""`lighting-explorer sweep SCENE.json --vary KEY=V1,V2,… [--vary KEY=…] --out
SHEET.png [--size WxH] [--jobs N]`.

SCENE may be one of our PNGs; a sheet given with no --vary is its own sweep
rendered again (at --size if given).
"""
from __future__ import annotations

import argparse

from app.command_line import output_path
from app.output_checks import check_output, force_argument, mesh_file, scene_preset_file
from app.scene.errors import SceneError


def sweep_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The sweep command's arguments, on whatever parser the CLI gives it."""
    parser.add_argument("scene", metavar="SCENE.json", help="the base scene (or one of our PNGs, a sheet too)")
    parser.add_argument("--vary", action="append", default=[], metavar="KEY=V1,V2,…",
                        help="a key path and its values (once or twice: columns, then rows)")
    parser.add_argument("--out", required=True, type=output_path, metavar="SHEET.png")
    parser.add_argument("--size", metavar="WxH", help="each cell's size (default: the scene's image)")
    parser.add_argument("--jobs", metavar="N", help="worker processes (default: one per core)")
    force_argument(parser)
    return parser


def _jobs(text: str | None) -> int | None:
    if text is None:
        return None
    if not text.strip().isdigit() or int(text) < 1:
        raise SceneError("--jobs", "", f"expected a whole number >= 1, got {text!r}")
    return int(text)


def _sweep_of(args):
    from app.api import load_scene
    from app.scene.png import is_png
    from app.sweep.plan import make_sweep, sweep_from_dict
    from app.sweep.sheet import read_sheet_json

    sheet = read_sheet_json(args.scene) if is_png(args.scene) and not args.vary else None
    if sheet is not None:
        return sweep_from_dict(sheet.get("sweep"), args.scene, args.size)
    if not args.vary:
        raise SceneError("--vary", "", "expected at least one --vary KEY=V1,V2,… (or a sheet to render again)")
    return make_sweep(load_scene(args.scene), args.vary, args.size, scene_origin=args.scene)


def run_sweep(args: argparse.Namespace) -> int:
    """Render every combination and write the sheet; SceneError on bad input."""
    from app.sweep.plan import cells
    from app.sweep.sheet import check_sheet, write_sheet
    from app.sweep.workers import render_cells

    jobs = _jobs(args.jobs)
    sweep = _sweep_of(args)
    grid = cells(sweep)
    check_output(args.out, [args.scene, scene_preset_file(args.scene),
                            *(mesh_file(c.scene.mesh.source) for c in grid)], force=args.force)
    check_sheet(sweep, grid, args.out)  # a sheet too big is refused before any cell renders
    images = render_cells(sweep, jobs)
    try:
        write_sheet(args.out, sweep, grid, images)
    except OSError as exc:
        raise SceneError(args.out, "", f"cannot write the PNG: {exc.strerror or exc}") from None
    return 0
