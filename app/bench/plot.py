"""speed_vs_error.png drawn with Pillow alone: error (log) against time per
frame (log), one line per shading mode through the levels, Pareto front ringed."""
from __future__ import annotations

import io

from PIL import Image, ImageDraw, ImageFont

from app.bench.log_scale import LogScale, tick_label
from app.bench.summary import ERROR_BUDGETS, ModePoint, pareto_front

SIZE = (1000, 680)
LEFT, RIGHT, TOP, BOTTOM = 90, 40, 70, 70
MODE_COLOURS = {"flat": (217, 95, 2), "gouraud": (27, 158, 119), "phong": (117, 112, 179)}
LOD_COLOUR = (231, 41, 138)
GRID, AXIS, INK, BUDGET = (225, 225, 225), (60, 60, 60), (20, 20, 20), (150, 150, 150)
MIN_ERROR = 0.01  # an exact frame (RMSE 0) is plotted here: log axes have no zero


def font(size: int) -> ImageFont.ImageFont:
    """Pillow's default font, scaled where this Pillow can (FreeType)."""
    try:
        return ImageFont.load_default(size=size)
    except (TypeError, OSError, ImportError):
        return ImageFont.load_default()


def plot_png(points: list[ModePoint], clock: str, title: str, lod: tuple = ()) -> bytes:
    """The plot as PNG bytes. `lod`: app.bench.lod.LodCost rows; those with
    an error against the exact sphere (the icosphere's) are drawn as a line."""
    lod = [c for c in lod if c.truth_rmse == c.truth_rmse]
    image = Image.new("RGB", SIZE, "white")
    draw = ImageDraw.Draw(image)
    x = LogScale.around([p.cost(clock) for p in points] + [c.times.cost(clock) for c in lod],
                        LEFT, SIZE[0] - RIGHT)
    y = LogScale.around([_error(p) for p in points] + [max(c.truth_rmse, MIN_ERROR) for c in lod]
                        + list(ERROR_BUDGETS), SIZE[1] - BOTTOM, TOP)
    _axes(image, draw, x, y, clock)
    _budgets(draw, x, y)
    _mode_lines(draw, points, x, y, clock)
    _pareto(draw, pareto_front(points, clock), x, y, clock)
    _lod_line(draw, lod, x, y, clock)
    _legend(draw, bool(lod))
    draw.text((LEFT, 18), title, fill=INK, font=font(18))
    out = io.BytesIO()
    image.save(out, format="PNG")
    return out.getvalue()


def _error(p: ModePoint) -> float:
    return max(p.worst_rmse, MIN_ERROR)


def _axes(image, draw, x: LogScale, y: LogScale, clock: str) -> None:
    small = font(13)
    for t in x.minor_ticks() + x.major_ticks():
        draw.line([(x(t), y.start), (x(t), y.end)], fill=GRID)
    for t in y.minor_ticks() + y.major_ticks():
        draw.line([(x.start, y(t)), (x.end, y(t))], fill=GRID)
    draw.rectangle([x.start, y.end, x.end, y.start], outline=AXIS)
    for t in x.labelled_ticks():
        draw.line([(x(t), y.start), (x(t), y.start + 6)], fill=AXIS)
        draw.text((x(t), y.start + 9), tick_label(t), fill=INK, font=small, anchor="mt")
    for t in y.labelled_ticks():
        draw.line([(x.start - 6, y(t)), (x.start, y(t))], fill=AXIS)
        draw.text((x.start - 9, y(t)), tick_label(t), fill=INK, font=small, anchor="rm")
    what = "GPU time (GL timer query)" if clock == "gpu" else "wall time (draw + glFinish)"
    draw.text(((x.start + x.end) / 2, SIZE[1] - 28), f"time per frame, ms: {what}, log scale",
              fill=INK, font=font(15), anchor="mm")
    _vertical_text(image, "RMSE, 8-bit levels (worst scene), log scale", (22, (y.start + y.end) / 2))


def _vertical_text(image: Image.Image, text: str, centre: tuple[float, float]) -> None:
    label_font = font(15)
    box = label_font.getbbox(text)
    strip = Image.new("RGB", (box[2] + 4, box[3] + 4), "white")
    ImageDraw.Draw(strip).text((2, 2), text, fill=INK, font=label_font)
    strip = strip.rotate(90, expand=True)
    image.paste(strip, (int(centre[0] - strip.width / 2), int(centre[1] - strip.height / 2)))


def _budgets(draw, x: LogScale, y: LogScale) -> None:
    for budget in ERROR_BUDGETS:
        yy = y(budget)
        for start in range(int(x.start), int(x.end), 8):
            draw.line([(start, yy), (min(start + 3, x.end), yy)], fill=BUDGET)
        # left end: cheap and exact at once is where no point can be
        draw.text((x.start + 4, yy - 3), f"budget {tick_label(budget)}", fill=BUDGET, font=font(12), anchor="lb")


def _mode_lines(draw, points: list[ModePoint], x: LogScale, y: LogScale, clock: str) -> None:
    for mode, colour in MODE_COLOURS.items():
        line = sorted((p for p in points if p.shading == mode), key=lambda p: p.level)
        xy = [(x(p.cost(clock)), y(_error(p))) for p in line]
        if len(xy) > 1:
            draw.line(xy, fill=colour, width=3)
        for (px, py), p in zip(xy, line):
            draw.ellipse([px - 4, py - 4, px + 4, py + 4], fill=colour)
            draw.text((px + 6, py - 6), f"{p.level}", fill=colour, font=font(12), anchor="lb")


def _lod_line(draw, lod: list, x: LogScale, y: LogScale, clock: str) -> None:
    """Phong levels of detail of the icosphere, labelled by triangle count in thousands."""
    line = sorted(lod, key=lambda c: c.triangles)
    xy = [(x(c.times.cost(clock)), y(max(c.truth_rmse, MIN_ERROR))) for c in line]
    if len(xy) > 1:
        draw.line(xy, fill=LOD_COLOUR, width=2)
    for (px, py), c in zip(xy, line):
        draw.rectangle([px - 4, py - 4, px + 4, py + 4], fill=LOD_COLOUR)
        draw.text((px + 6, py + 4), f"{c.triangles // 1000}k", fill=LOD_COLOUR, font=font(12), anchor="lt")


def _pareto(draw, front: list[ModePoint], x: LogScale, y: LogScale, clock: str) -> None:
    xy = [(x(p.cost(clock)), y(_error(p))) for p in front]
    for (x0, y0), (x1, y1) in zip(xy, xy[1:]):
        _dashed(draw, (x0, y0), (x1, y1))
    for px, py in xy:
        draw.ellipse([px - 8, py - 8, px + 8, py + 8], outline=INK, width=2)


def _dashed(draw, a: tuple[float, float], b: tuple[float, float], dash: float = 5.0) -> None:
    length = max(((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2) ** 0.5, 1e-9)
    for k in range(int(length // (2 * dash)) + 1):
        t0, t1 = 2 * k * dash / length, min((2 * k + 1) * dash / length, 1.0)
        draw.line([(a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1])),
                   (a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1]))], fill=INK, width=1)


def _legend(draw, with_lod: bool = False) -> None:
    """Bottom left: cheap and exact at once is where no point can be."""
    entries, legend_font = list(MODE_COLOURS.items()), font(14)
    if with_lod:
        entries.append(("phong, levels of detail", LOD_COLOUR))
    height = 26 * (len(entries) + 3) + 6
    left, top = LEFT + 10, SIZE[1] - BOTTOM - 10 - height
    draw.rectangle([left, top, left + 240, top + height], fill="white", outline=AXIS)
    for row, (mode, colour) in enumerate(entries):
        yy = top + 16 + 26 * row
        draw.line([(left + 10, yy), (left + 40, yy)], fill=colour, width=3)
        draw.ellipse([left + 21, yy - 4, left + 29, yy + 4], fill=colour)
        draw.text((left + 50, yy), mode, fill=INK, font=legend_font, anchor="lm")
    yy = top + 16 + 26 * len(entries)
    draw.ellipse([left + 17, yy - 8, left + 33, yy + 8], outline=INK, width=2)
    draw.text((left + 50, yy), "Pareto front", fill=INK, font=legend_font, anchor="lm")
    _dashed(draw, (left + 10, yy), (left + 16, yy))
    yy += 26
    for start in range(left + 10, left + 40, 8):
        draw.line([(start, yy), (start + 3, yy)], fill=BUDGET)
    draw.text((left + 50, yy), "error budgets (RMSE)", fill=INK, font=legend_font, anchor="lm")
    draw.text((left + 10, yy + 26), "numbers: subdivision level N", fill=INK, font=legend_font, anchor="lm")
