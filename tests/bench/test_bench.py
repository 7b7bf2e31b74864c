"""The bench: analytic truth at hand-computed pixels, the uber program against
the specialised variants, the sweep's claims (error falls with N, Phong beats
Gouraud on a highlight between vertices), the three output files, the CLI."""
from __future__ import annotations

import csv
import math

import numpy as np
import pytest
from PIL import Image

from app.bench.config import BenchConfig
from app.bench.log_scale import LogScale, tick_label
from app.bench.machine import cpu_model
from app.bench.measure import Bench
from app.bench.metrics import image_error
from app.bench.output import REPORT_FILES, write_report
from app.bench.report_csv import COLUMNS
from app.bench.run import run_benchmark
from app.bench.scenes import LIGHTS, MATERIALS, BenchScene, bench_scenes
from app.bench.summary import ModePoint, cheapest_within, cost_clock, pareto_front
from app.cli import EXIT_BAD_INPUT, UsageError, main, run_subcommand
from app.mesh.load import load_mesh
from app.model.sphere import render_sphere_truth
from app.scene.errors import SceneError
from app.scene.model import Camera, ImageSize, Light, Scene, Transform

FOV = 45.0
SPHERE_CENTRE = np.array([0.0, 0.0, -3.0])  # eye space, for the default camera at (0, 0, 3)
TINY = BenchConfig(width=64, height=48, levels=(0, 1, 2, 3, 4), frames=2, warmup=1, uber_levels=(2,),
                   option_levels=(2,), blinn_lights=("point",), lod_levels=(6,))
LOD_ROWS = 2 * 3  # two meshes at icosphere level 6: the full mesh and its levels of 20,480 and 5,120
# Option cases priced per mode: seven options in all three modes, the mistakes where they act.
OPTION_ROWS = 7 * 3 + 1 + 1 + 2 + 3 + 2


# --- ground truth against pixels computed by hand -----------------------------------------

def middle_row_hit(column: int, width: int, height: int) -> np.ndarray:
    """Eye-space point where the middle row's pixel `column` meets the unit sphere
    at (0, 0, -3): |t·r - C|² = 1 with r = (x, 0, -1), solved by hand."""
    x = (2.0 * (column + 0.5) / width - 1.0) * math.tan(math.radians(FOV) / 2.0) * width / height
    a, b, c = x * x + 1.0, -2.0 * 3.0, 9.0 - 1.0   # r·r, -2 r·C, C·C - 1
    t = (-b - math.sqrt(b * b - 4.0 * a * c)) / (2.0 * a)
    return t * np.array([x, 0.0, -1.0])


def by_hand(material, light, N, L, V, att=1.0, spot=1.0) -> np.ndarray:
    """ka·La + att·spot·(kd·Ld·N·L + ks·Ls·(R·V)^α), specular only where N·L > 0."""
    ka, kd, ks = (np.array(c) for c in (material.ambient, material.diffuse, material.specular))
    n_dot_l = float(N @ L)
    colour = ka * np.array(light.ambient)
    if n_dot_l > 0.0:
        R = 2.0 * N * n_dot_l - L
        lobe = max(float(R @ V), 0.0) ** material.shininess
        colour = colour + att * spot * (kd * np.array(light.diffuse) * n_dot_l
                                        + ks * np.array(light.specular) * lobe)
    return np.clip(colour, 0.0, 1.0)


def truth_scene(light: Light, size: int, material=MATERIALS["broad"]) -> Scene:
    return Scene(lights=(light,), material=material, image=ImageSize(size, size))


def test_truth_on_the_axis_facing_a_point_light():
    light = Light(type="point", position=(0.0, 0.0, 5.0), attenuation=(1.0, 0.1, 0.02))
    colour, covered = render_sphere_truth(truth_scene(light, 33), 33, 33)
    # Pixel centre (16, 16) looks straight down -z: it meets the sphere at (0, 0, -2) in
    # eye space, N = L = V = +z, d = 4, R·V = 1.
    N = np.array([0.0, 0.0, 1.0])
    expected = by_hand(MATERIALS["broad"], light, N, N, N, att=1.0 / (1.0 + 0.1 * 4 + 0.02 * 16))
    assert covered[16, 16]
    np.testing.assert_allclose(colour[16, 16], expected, atol=1e-12)
    assert colour[16, 16].max() > 0.5  # lit, not merely ambient


def test_truth_at_the_terminator():
    light = Light(type="directional", direction=(-1.0, 0.0, 0.0))  # L = +x everywhere
    size, row = 33, 16
    colour, covered = render_sphere_truth(truth_scene(light, size), size, size)
    ambient = by_hand(MATERIALS["broad"], light, np.array([0.0, 0.0, 1.0]), np.array([-1.0, 0.0, 0.0]),
                      np.array([0.0, 0.0, 1.0]))
    # The centre column meets the sphere where N·L = 0 exactly: ambient only; so is the
    # dark side just left of it. Just right of it the diffuse starts.
    for column in (15, 16):
        assert covered[row, column]
        np.testing.assert_allclose(colour[row, column], ambient, atol=1e-12)
    P = middle_row_hit(17, size, size)
    N = P - SPHERE_CENTRE
    expected = by_hand(MATERIALS["broad"], light, N, np.array([1.0, 0.0, 0.0]), -P / np.linalg.norm(P))
    assert N[0] > 0 and np.all(expected > ambient)
    np.testing.assert_allclose(colour[row, 17], expected, atol=1e-12)


def test_truth_just_outside_and_inside_a_spot_cone():
    size, row, inside, outside = 65, 32, 39, 40
    angle = {c: math.degrees(math.atan(-middle_row_hit(c, size, size)[0] / middle_row_hit(c, size, size)[2]))
             for c in (inside, outside)}
    cutoff = (angle[inside] + angle[outside]) / 2.0   # the cone's edge falls between the two pixels
    light = Light(type="spot", position=(0.0, 0.0, 3.0), direction=(0.0, 0.0, -1.0),  # at the eye
                  attenuation=(1.0, 0.05, 0.0), cutoff_deg=cutoff, exponent=12.0)
    colour, covered = render_sphere_truth(truth_scene(light, size), size, size)
    P = middle_row_hit(inside, size, size)
    d = np.linalg.norm(P)
    L = V = -P / d                                     # the light sits at the eye
    cos_theta = float(-L @ np.array([0.0, 0.0, -1.0]))
    expected = by_hand(MATERIALS["broad"], light, P - SPHERE_CENTRE, L, V,
                       att=1.0 / (1.0 + 0.05 * d), spot=cos_theta ** 12.0)
    ambient = np.array(MATERIALS["broad"].ambient) * np.array(light.ambient)
    assert covered[row, inside] and covered[row, outside]
    np.testing.assert_allclose(colour[row, inside], expected, atol=1e-12)
    np.testing.assert_allclose(colour[row, outside], ambient, atol=1e-12)


# --- error metric, summary and plot scale (no GL) ------------------------------------------

def test_image_error_counts_levels_and_silhouette_apart():
    truth = np.full((2, 3, 3), 100 / 255)
    truth_covered = np.array([[True, True, True], [True, False, False]])
    image = np.full((2, 3, 3), 100, np.uint8)
    image[0, 0] = (103, 100, 100)                     # 3 levels off in one channel
    covered = np.array([[True, True, False], [True, True, False]])
    e = image_error(image, covered, truth, truth_covered)
    assert (e.covered_both, e.max_error, e.silhouette_pixels) == (3, 3, 2)
    assert e.rmse == pytest.approx(math.sqrt(9 / 9))
    assert e.share_over_1 == pytest.approx(1 / 3)
    assert e.silhouette_share == pytest.approx(2 / 5)


def point(shading, level, wall, rmse) -> ModePoint:
    return ModePoint(shading, level, 20 * 4 ** level, wall / 10, wall, rmse, rmse, 0, 0.0, 0.0)


def test_pareto_front_and_budgets():
    points = [point("flat", 0, 1.0, 30.0), point("phong", 0, 1.5, 15.0), point("gouraud", 1, 2.0, 20.0),
              point("phong", 2, 3.0, 0.8), point("phong", 3, 6.0, 0.3)]
    front = [(p.shading, p.level) for p in pareto_front(points, "wall")]
    assert front == [("flat", 0), ("phong", 0), ("phong", 2), ("phong", 3)]
    assert (cheapest_within(points, 1.0, "wall").level, cheapest_within(points, 0.5, "wall").level) == (2, 3)
    assert cheapest_within(points, 0.1, "wall") is None
    assert cheapest_within(points, 0.5, "gpu").cost("gpu") == pytest.approx(0.6)


def test_cost_clock_distrusts_software_timer_queries():
    assert cost_clock("llvmpipe (LLVM 15.0.6, 256 bits)") == "wall"
    assert cost_clock("NVIDIA H100 PCIe/PCIe/SSE2") == "gpu"


def test_log_scale_ticks_and_labels():
    scale = LogScale.around([0.8, 7.0], 0, 100)
    assert scale(scale.low) == pytest.approx(0) and scale(scale.high) == pytest.approx(100)
    assert [tick_label(t) for t in scale.labelled_ticks()] == ["1", "2", "5"]
    assert tick_label(0.05) == "0.05" and tick_label(100.0) == "100"


def test_cpu_model_reads_proc_cpuinfo(tmp_path):
    info = tmp_path / "cpuinfo"
    info.write_text("processor\t: 0\nvendor_id\t: X\nmodel name\t: Some CPU @ 3 GHz\n")
    assert cpu_model(str(info)) == "Some CPU @ 3 GHz"


# --- the uber program renders what the specialised one does ---------------------------------

def uber_cases() -> list[BenchScene]:
    three = Scene(lights=(LIGHTS["point"], LIGHTS["directional"], LIGHTS["spot"]), two_sided=False)
    mirrored = Scene(lights=(LIGHTS["spot"],), material=MATERIALS["tight"],
                     transform=Transform(scale=(1.0, -1.0, 1.0)))
    inside = Scene(lights=(Light(type="point", space="camera", position=(0.0, 0.0, 0.0)),),
                   camera=Camera(eye=(0.0, 0.0, 0.3), fov_y_deg=90.0))
    return bench_scenes(64, 48) + [BenchScene("three", "broad", three), BenchScene("mirrored", "tight", mirrored),
                                   BenchScene("inside", "broad", inside)]


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_uber_program_renders_the_specialised_pixels(gl_context, shading):
    with Bench(64, 48, ctx=gl_context) as bench:
        for case in uber_cases():
            specialised, covered = bench.image(case, shading, 2, "specialised")
            uber, uber_covered = bench.image(case, shading, 2, "uber")
            assert covered.sum() > 500, case.name
            assert np.array_equal(covered, uber_covered), case.name
            worst = np.abs(uber.astype(int) - specialised.astype(int)).max()
            assert worst <= 1, f"{case.name} {shading}: uber differs by {worst}/255"


# --- the sweep's claims, and its outputs ---------------------------------------------------

@pytest.fixture(scope="module")
def tiny_run(gl_context, tmp_path_factory):
    lines: list[str] = []
    result = run_benchmark(TINY, lines.append, ctx=gl_context)
    out = tmp_path_factory.mktemp("bench")
    write_report(result, out, "lighting-explorer bench --size 64x48")
    return result, lines, out


def csv_rows(out) -> list[dict]:
    with open(out / "report.csv", newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        assert tuple(reader.fieldnames) == COLUMNS
        return list(reader)


def test_phong_error_falls_as_the_icosphere_is_refined(tiny_run):
    _, _, out = tiny_run
    rows = [r for r in csv_rows(out) if r["program"] == "specialised" and r["shading"] == "phong"]
    for scene in dict.fromkeys(r["scene"] for r in rows):
        rmse = [float(r["rmse_levels"]) for r in sorted((r for r in rows if r["scene"] == scene),
                                                        key=lambda r: int(r["level"]))]
        assert len(rmse) == len(TINY.levels)
        assert all(b < a for a, b in zip(rmse, rmse[1:])), f"{scene}: {rmse}"
        assert rmse[-1] < 1.0 < rmse[0]


def test_outputs_exist_and_parse(tiny_run):
    result, lines, out = tiny_run
    assert sorted(p.name for p in out.iterdir()) == sorted(REPORT_FILES)
    rows = csv_rows(out)
    assert len(rows) == len(result.measurements) == 6 * 3 * (5 + 2) + 2 * 3 * 5
    assert len(lines) == len(rows) + OPTION_ROWS + LOD_ROWS
    assert {r["program"] for r in rows} == {"specialised", "specialised-paired", "uber", "blinn"}
    assert all(int(r["triangles"]) == 20 * 4 ** int(r["level"]) for r in rows)
    with Image.open(out / "speed_vs_error.png") as png:
        assert png.format == "PNG" and png.size[0] >= 800
    text = (out / "report.md").read_text(encoding="utf-8")
    for needle in ("- Machine:", "- GL: llvmpipe", "- Command: `lighting-explorer bench", "- Date:",
                   "| RMSE budget (levels) | cheapest |", "| ≤ 0.5 |", "| ≤ 1 |", "| ≤ 4 |",
                   "Pareto front", "uber / specialised", "the cost of each option and mistake",
                   "| specular blinn | phong | 2 |", "| mistake lecture_interpolation | phong | 2 |",
                   "| dither | flat | 2 |", "## Blinn-Phong: speed against error", "`point/broad+blinn`",
                   "## Levels of detail: speed against error", "| icosphere:6 | full | 81920 |",
                   "| bumpy:6 | 20,480 | 20480 |"):
        assert needle in text
    assert all(c.max_difference <= 1 for c in result.uber_checks)


def highlight_between_vertices() -> BenchScene:
    """Camera and a headlight on the axis through a level-0 face's centre, which
    stays a face centre at every level: the highlight sits between vertices."""
    mesh = load_mesh("builtin:icosphere:0", False)
    centre = mesh.data.positions[mesh.faces[0]].mean(axis=0)
    axis = centre / np.linalg.norm(centre)
    up = (0.0, 1.0, 0.0) if abs(axis[1]) < 0.9 else (1.0, 0.0, 0.0)
    scene = Scene(camera=Camera(eye=tuple(3.0 * axis), up=up), material=MATERIALS["tight"],
                  lights=(Light(type="point", space="camera", position=(0.0, 0.0, 0.0)),))
    return BenchScene("headlight", "tight", scene)


def test_phong_beats_gouraud_between_vertices(gl_context):
    """Phong beats gouraud when the highlight falls between vertices."""
    config = BenchConfig(width=64, height=64, levels=(0, 1, 2, 3), frames=1, warmup=0, uber_levels=(),
                         option_levels=(), blinn_lights=(), lod_levels=())
    result = run_benchmark(config, lambda line: None, ctx=gl_context, scenes=[highlight_between_vertices()])
    rmse = {(m.shading, m.level): m.error.rmse for m in result.measurements}
    for level in config.levels:
        assert rmse["phong", level] <= rmse["gouraud", level], (level, rmse)
    assert rmse["phong", 2] < 0.5 * rmse["gouraud", 2]


# --- the command ---------------------------------------------------------------------------

def test_bench_quick_command_writes_the_report(tmp_path, capsys):
    assert main(["bench", "--quick", "--out", str(tmp_path / "report")]) == 0
    assert all((tmp_path / "report" / name).stat().st_size > 0 for name in REPORT_FILES)
    printed = capsys.readouterr().out.splitlines()
    assert sum(line.startswith("[") and not line.startswith(("[option]", "[lod]")) for line in printed) == \
        6 * 3 * (6 + 2) + 2 * 3 * 6
    assert sum(line.startswith("[option]") for line in printed) == OPTION_ROWS
    assert sum(line.startswith("[lod]") for line in printed) == LOD_ROWS


@pytest.mark.parametrize("argv, error", [(["--size", "0x10"], SceneError), (["--size", "9000x10"], SceneError),
                                         (["--size", "big"], SceneError), (["--frob"], UsageError),
                                         (["--quick", "extra"], UsageError)])
def test_bad_arguments_are_refused_in_one_line(argv, error, capsys):
    with pytest.raises(error):
        run_subcommand("bench", argv)
    assert main(["bench", *argv]) == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("lighting-explorer: ")


def test_an_unwritable_out_folder_is_refused_before_measuring(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["bench", "--quick", "--out", str(blocker / "report")]) == EXIT_BAD_INPUT
    captured = capsys.readouterr()
    assert "cannot write the report" in captured.err and captured.out == ""


def test_option_costs_are_priced_against_the_lecture(tiny_run):
    """Each option changes the picture it is priced on (else its program was not
    the option's), and the lecture's frame is timed in the same turns."""
    result, _, _ = tiny_run
    assert len(result.option_costs) == OPTION_ROWS
    for cost in result.option_costs:
        assert cost.lecture.frames == cost.with_option.frames == TINY.frames
        assert cost.triangles == 20 * 4 ** 2
    changed = {c.option for c in result.option_costs if c.max_difference > 0}
    assert {"specular blinn", "output srgb", "dither", "soft edge", "opengl1 (all four)"} <= changed


def test_levels_of_detail_are_priced_against_the_full_mesh(tiny_run):
    """Each mesh's rows: the full mesh itself (no error), then coarser levels
    timed in the same turns; only the icosphere has the exact sphere's error."""
    result, _, _ = tiny_run
    assert len(result.lod_costs) == LOD_ROWS
    for mesh in ("icosphere:6", "bumpy:6"):
        rows = [c for c in result.lod_costs if c.mesh == mesh]
        assert [c.triangles for c in rows] == [5120, 20480, 81920]
        full = rows[-1]
        assert full.level == "full" and full.rmse == 0 and full.max_error == 0 and full.bound == 0
        assert all(c.times.frames == c.full_times.frames == TINY.frames for c in rows)
        assert rows[0].rmse > 0 and rows[0].bound > 0
        assert all(math.isfinite(c.truth_rmse) == (mesh == "icosphere:6") for c in rows)


def test_blinn_truth_is_blinns(gl_context):
    """The Blinn sweep's error falls towards Blinn's exact sphere, not Phong's."""
    from app.bench.scenes import blinn_scenes
    scene = blinn_scenes(bench_scenes(64, 48), ("point",))[0]
    with Bench(64, 48, gl_context) as bench:
        fine = bench.measure(scene, "phong", 4, "blinn", 1, 0).error.rmse
        colour, _ = bench.truth(scene)
        phong_truth, _ = render_sphere_truth(scene.scene.with_(lighting=Scene().lighting), 64, 48)
    assert fine < 1.0
    assert np.abs(colour - phong_truth).max() > 10 / 255


@pytest.mark.parametrize("there_before", [False, True])
def test_an_interrupted_bench_leaves_no_folder_it_made(tmp_path, capsys, monkeypatch, there_before):
    """Ctrl+C mid-run says "nothing was written" (exit 130): the report folder
    the run made is gone again, and one that was there before stays."""
    import app.bench.run

    def interrupted(config, measured):
        raise KeyboardInterrupt
    monkeypatch.setattr(app.bench.run, "run_benchmark", interrupted)
    out = tmp_path / "report"
    if there_before:
        out.mkdir()
    assert main(["bench", "--quick", "--out", str(out)]) == 130
    assert "nothing was written" in capsys.readouterr().err
    assert out.is_dir() == there_before
