"""`lighting-explorer lobe SCENE --incidence DEG [--light N] [--samples K] --out lobe.csv [--force]`
and `lighting-explorer figures --out DIR`. Bad input: UsageError or
SceneError (one line, exit 2), checked before anything is written."""
from __future__ import annotations

import argparse
import math

from app.command_line import UsageError, output_path


def _degrees(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected degrees (a number), got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number of degrees, got {text!r}")
    return value


def _whole(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None


def lobe_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    from app.model.lobe import DEFAULT_SAMPLES, INCIDENCE_RANGE, MAX_SAMPLES
    from app.output_checks import force_argument
    parser.add_argument("scene", metavar="SCENE.json", help="a scene file (or one of our PNGs)")
    parser.add_argument("--incidence", required=True, type=_degrees, metavar="DEG",
                        help=f"the light's angle from the normal, {INCIDENCE_RANGE[0]:g} to {INCIDENCE_RANGE[1]:g}")
    parser.add_argument("--light", type=_whole, default=0, metavar="N", help="which light of the scene (default 0)")
    parser.add_argument("--samples", type=_whole, default=DEFAULT_SAMPLES, metavar="K",
                        help=f"outgoing angles from -90 to 90 (default {DEFAULT_SAMPLES}, at most {MAX_SAMPLES})")
    parser.add_argument("--out", required=True, type=output_path, metavar="lobe.csv")
    force_argument(parser, kind="CSV")
    return parser


def run_lobe(args: argparse.Namespace) -> int:
    from app.api import load_scene
    from app.output_checks import check_output, mesh_file, scene_preset_file
    from app.model.lobe import LobeError, lobe, lobe_csv
    from app.scene.jsonfile import write_atomic

    scene = load_scene(args.scene)
    check_output(args.out, [args.scene, mesh_file(scene.mesh.source), scene_preset_file(args.scene)],
                 suffix=".csv", force=args.force)
    try:
        result = lobe(scene, args.incidence, args.light, args.samples)
    except LobeError as exc:
        raise UsageError(f"--{exc}") from None
    try:
        write_atomic(args.out, lobe_csv(result))
    except OSError as exc:
        raise UsageError(f"{args.out}: cannot write the CSV: {exc.strerror or exc}") from None
    return 0


def figures_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--out", required=True, type=output_path, metavar="DIR",
                        help="folder for alpha-3.png … emerald.png and figures.md (made if missing)")
    return parser


def run_figures(args: argparse.Namespace) -> int:
    from app.export.folder import InTheWay
    from app.lecture.gallery import write_figures
    try:
        write_figures(args.out)
    except OSError as exc:
        where = exc.filename if isinstance(exc, InTheWay) else args.out
        raise UsageError(f"{where}: cannot write the figures: {exc.strerror or exc}") from None
    return 0
