"""`lighting-explorer bench [--out DIR] [--quick] [--size WxH]`."""
from __future__ import annotations

import argparse
import os
import shlex
import time

from app.bench.config import FULL, QUICK
from app.command_line import PROG, UsageError, output_path

DEFAULT_OUT = "bench-report"
# The float64 truth peaks near 250 bytes a pixel: 4096x4096 is about 4 GB.
# The GL's own (possibly lower) limit is checked once the context exists.
SIZE_LIMIT = 4096


def bench_arguments(parser: argparse.ArgumentParser) -> None:
    parser.description = ("Measure speed against error of flat, Gouraud and Phong shading on the "
                          "icosphere (levels 0-7) against the exact sphere; write report.md, "
                          "report.csv and speed_vs_error.png.")
    parser.add_argument("--out", default=DEFAULT_OUT, type=output_path, metavar="DIR",
                        help=f"folder for the report (default {DEFAULT_OUT}/)")
    parser.add_argument("--quick", action="store_true",
                        help="fewer levels and frames at 256x192: under a minute on software GL")
    parser.add_argument("--size", metavar="WxH", help="render size (default 640x480, or 256x192 with --quick)")


def run_bench(args: argparse.Namespace) -> int:
    """Run the bench as the command line says; 0 on success."""
    from app.bench.output import ensure_out_dir
    from app.overrides import parse_size

    config = QUICK if args.quick else FULL
    if args.size is not None:
        size = parse_size(args.size, SIZE_LIMIT)
        config = config.with_size(size.width, size.height)
    made = not os.path.lexists(args.out)
    _writable(args.out, ensure_out_dir)
    try:
        return _measure_and_write(args, config)
    except BaseException:  # Ctrl+C or a failure: "nothing was written" leaves no folder behind either
        if made:
            _remove_if_empty(args.out)
        raise


def _remove_if_empty(out: str) -> None:
    try:
        os.rmdir(out)  # only an empty folder: never anything the user put there meanwhile
    except OSError:
        pass


def _measure_and_write(args: argparse.Namespace, config) -> int:
    from app.bench.output import write_report
    from app.bench.run import measurement_count, run_benchmark
    from app.progress import Progress

    started = time.perf_counter()
    with Progress("bench", measurement_count(config) + 1, unit="step") as bar:  # + writing the report
        say = bar.say

        def measured(line: str) -> None:
            say(line)
            bar.advance()

        say(f"bench: {config.width}x{config.height}, levels {config.levels[0]}-{config.levels[-1]}, "
            f"{config.frames} frames after {config.warmup} warm-up")
        result = run_benchmark(config, measured)
        paths = _writable(args.out, lambda out: write_report(result, out, _command_line(args)))
        bar.advance()
    say(f"bench: wrote {', '.join(str(p) for p in paths)} in {time.perf_counter() - started:.1f} s")
    return 0


def _command_line(args: argparse.Namespace) -> str:
    """The command that made the report, for its header, from what was parsed."""
    words = [PROG, "bench"] + ["--quick"] * args.quick
    words += ["--size", args.size] * (args.size is not None) + ["--out", args.out] * (args.out != DEFAULT_OUT)
    return shlex.join(words)


def _writable(out: str, write):
    """write(out), with a file-system failure turned into one line for the user."""
    try:
        return write(out)
    except OSError as exc:
        raise UsageError(f"{out}: cannot write the report there: {exc.strerror or exc}") from None
