"""report.csv: one row per measurement, every number the markdown summarises."""
from __future__ import annotations

import csv
import io

from app.bench.measure import Measurement

COLUMNS = ("scene", "light", "material", "shininess", "program", "shading", "level", "triangles",
           "width", "height", "frames", "gpu_ms", "wall_ms", "gpu_best_ms", "wall_best_ms", "rmse_levels", "max_error_levels",
           "share_over_1_level", "covered_both_pixels", "silhouette_pixels", "silhouette_share")


def csv_row(m: Measurement) -> list:
    e, t = m.error, m.times
    return [m.scene, m.light, m.material, m.shininess, m.program, m.shading, m.level, m.triangles,
            m.width, m.height, t.frames, f"{t.gpu_ms:.4f}", f"{t.wall_ms:.4f}", f"{t.gpu_best_ms:.4f}",
            f"{t.wall_best_ms:.4f}", f"{e.rmse:.4f}",
            e.max_error, f"{e.share_over_1:.5f}", e.covered_both, e.silhouette_pixels,
            f"{e.silhouette_share:.5f}"]


def csv_text(measurements: list[Measurement]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    writer.writerows(csv_row(m) for m in measurements)
    return out.getvalue()
