"""Writes report.md, report.csv and speed_vs_error.png into a folder, each
file whole or not at all."""
from __future__ import annotations

import errno
import os
from pathlib import Path

from app.bench.machine import machine_info
from app.bench.plot import plot_png
from app.bench.report_csv import csv_text
from app.bench.report_md import markdown
from app.bench.run import BenchResult
from app.bench.summary import cost_clock, mode_points
from app.scene.jsonfile import write_atomic

REPORT_FILES = ("report.md", "report.csv", "speed_vs_error.png")


def plot_title(result: BenchResult) -> str:
    c = result.config
    # ASCII only: Pillow's default font has no dash or multiplication sign
    return (f"Speed against error: icosphere N = {c.levels[0]}..{c.levels[-1]} against the exact sphere, "
            f"{c.width}x{c.height}, {result.gl_renderer.split(' (')[0]}")


def ensure_out_dir(out_dir: str | Path) -> Path:
    """Make the report folder if missing; OSError when it cannot hold files
    (checked before a run, not after minutes of measuring)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    if not os.access(out, os.W_OK | os.X_OK):
        raise PermissionError(errno.EACCES, "permission denied", str(out))
    return out


def write_report(result: BenchResult, out_dir: str | Path, command: str) -> list[Path]:
    """The three files in `out_dir` (made if missing); returns their paths."""
    out = ensure_out_dir(out_dir)
    info = machine_info(result.gl_renderer, result.gl_version, command)
    points = mode_points(result.rows("specialised"))
    contents = {"report.md": markdown(result, info), "report.csv": csv_text(result.measurements),
                "speed_vs_error.png": plot_png(points, cost_clock(result.gl_renderer), plot_title(result),
                                               tuple(result.lod_costs))}
    for name, content in contents.items():
        write_atomic(out / name, content)
    return [out / name for name in REPORT_FILES]
