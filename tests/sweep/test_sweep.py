"""sweep: every cell of the sheet is render's picture of that cell's scene, the
PNG carries the rectangles, scenes and the sweep, and bad keys or values exit
2 with one line and no file."""
from __future__ import annotations

import json
import struct
import zlib

import numpy as np
import pytest
from PIL import Image

from app.api import load_scene
from app.cli import main
from app.sweep.keys import parse_value
from app.sweep.plan import cells, make_sweep, split_values
from app.sweep import limits, sheet, workers
from app.sweep.labels import short_labels
from app.sweep.sheet import Layout, check_sheet, column_texts, compose, font_size, read_sheet_json, row_texts
from app.sweep.sheet import _font as sheet_font
from app.sweep.workers import SweepRun

SCENE = {"mesh": {"source": "builtin:icosphere:2"}, "image": {"width": 40, "height": 30}}


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(SCENE))
    return path


def cell_pixels(sheet: np.ndarray, rect) -> np.ndarray:
    x, y, w, h = rect
    return sheet[y:y + h, x:x + w]


def test_cells_are_renders_of_their_scenes(pool, tmp_path, scene_file, capsys):
    """Each cell is render of its scene and the sheet renders again."""
    out = tmp_path / "sheet.png"
    code = main(["sweep", str(scene_file), "--vary", "material.shininess=3,100", "--vary", "shading=flat,phong",
                 "--size", "32x24", "--jobs", "2", "--out", str(out)])
    assert (code, capsys.readouterr().err) == (0, "")
    sheet = np.asarray(Image.open(out).convert("RGB"))
    embedded = read_sheet_json(out)
    assert [(c["row"], c["column"]) for c in embedded["cells"]] == [(0, 0), (0, 1), (1, 0), (1, 1)]
    for cell in embedded["cells"]:
        scene = load_scene(cell["scene"])
        assert (scene.image.width, scene.image.height) == (32, 24)
        assert scene.material.shininess == (3.0, 100.0)[cell["column"]]
        assert scene.shading == ("flat", "phong")[cell["row"]]
        assert np.array_equal(cell_pixels(sheet, cell["rect"]), pool.render(scene, float_target=False))
    assert len({tuple(c["rect"]) for c in embedded["cells"]}) == 4
    assert load_scene(out).material.shininess == 76.8  # the sheet opens as its base scene

    again = tmp_path / "again.png"
    assert main(["sweep", str(out), "--jobs", "1", "--out", str(again)]) == 0
    assert np.array_equal(np.asarray(Image.open(again).convert("RGB")), sheet)
    assert read_sheet_json(again)["sweep"] == embedded["sweep"]


BAD = {
    "unknown key": (["--vary", "material.shine=3,10"], "material.shine"),
    "out of range": (["--vary", "lights[0].cutoff_deg=30,95"], "lights[0].cutoff_deg"),
    "not a number": (["--vary", "material.shininess=3,abc"], "material.shininess"),
    "bad choice": (["--vary", "shading=flat,wavy"], "shading"),
    "no such light": (["--vary", "lights[2].exponent=1"], "lights[2].exponent"),
    "three keys": (["--vary", "shading=flat", "--vary", "two_sided=true", "--vary", "material.shininess=3"],
                   "--vary"),
    "no values": (["--vary", "shading="], "shading"),
    "bad size": (["--vary", "shading=flat", "--size", "0x10"], "--size"),
    "bad jobs": (["--vary", "shading=flat", "--jobs", "many"], "--jobs"),
}


@pytest.mark.parametrize("case", BAD)
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, scene_file, capsys, case):
    arguments, named = BAD[case]
    out = tmp_path / "sheet.png"
    assert main(["sweep", str(scene_file), *arguments, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert named in err and err.count("\n") == 1
    assert list(tmp_path.iterdir()) == [scene_file]


def test_values_are_parsed_by_the_type_the_key_holds():
    assert parse_value("false", True, "two_sided") is False
    assert parse_value("30", 45.0, "lights[0].cutoff_deg") == 30.0
    assert parse_value("0.5", [0.2, 0.4, 0.6], "material.specular") == [0.1, 0.2, 0.3]  # a strength
    assert parse_value("[1, 0, 0]", [0.2, 0.4, 0.6], "material.specular") == [1, 0, 0]
    assert parse_value("gold", {"shininess": 76.8}, "material") == "gold"
    assert split_values("[1,0,0],[0,1,0], 2") == ["[1,0,0]", "[0,1,0]", "2"]


def test_vary_values_validated_as_scenes():
    """A vary value is checked by the scene validation with every other value."""
    base = load_scene(SCENE)
    sweep = make_sweep(base, ["material.specular=0,1", "lights[0].attenuation[2]=0,0.5"], "8x6")
    scenes = [c.scene for c in cells(sweep)]
    assert [s.material.specular for s in scenes[:2]] == [(0.0, 0.0, 0.0), base.material.specular]
    assert [s.lights[0].attenuation for s in scenes[::2]] == [(1.0, 0.0, 0.0), (1.0, 0.0, 0.5)]
    with pytest.raises(ValueError, match=r"material\.specular=2: material\.specular.*\[0, 1\]"):
        make_sweep(base, ["material.specular=2"])  # ks x 2 leaves [0, 1]


def test_run_hands_back_each_cell_once_as_it_finishes():
    sweep = make_sweep(load_scene(SCENE), ["material.shininess=1,2,3,4"], "8x6")
    seen = {}
    with SweepRun(sweep, jobs=1) as run:
        while not run.done:
            for cell, image in run.poll():  # never blocks: a UI frame calls this
                assert cell.index not in seen
                seen[cell.index] = image
    assert sorted(seen) == [(0, 0), (0, 1), (0, 2), (0, 3)] and run.finished == 4
    assert all(image.shape == (6, 8, 3) for image in seen.values())


def test_cancel_drops_the_cells_not_started():
    sweep = make_sweep(load_scene(SCENE), ["material.shininess=1,2,3,4,5,6,7,8"], "8x6")
    with SweepRun(sweep, jobs=1) as run:
        run.cancel()  # the worker is still starting: at most two cells were handed to it
        assert list(run) == [] and run.poll() == [] and run.done
    assert run.finished == 0 and run.dropped >= 6


def test_a_key_inside_another_varied_key_is_applied_after_it():
    sweep = make_sweep(load_scene(SCENE), ["material.specular=[0,0,0],[1,1,1]", "material=gold,ruby"], "8x6")
    scenes = {c.index: c.scene for c in cells(sweep)}
    assert scenes[(1, 0)].material.diffuse == load_scene({"material": "ruby"}).material.diffuse
    assert [scenes[(1, c)].material.specular for c in (0, 1)] == [(0.0, 0.0, 0.0), (1.0, 1.0, 1.0)]


LEVELS = "mesh.source=builtin:icosphere:1,builtin:icosphere:3,builtin:icosphere:5"


def test_wide_label_keeps_differing_part():
    """A label too wide keeps the part that differs between the values."""
    at_most = lambda n: lambda text: len(text) <= n  # noqa: E731 (a width in characters)
    levels = ["builtin:icosphere:1", "builtin:icosphere:3", "builtin:icosphere:10"]
    assert short_labels(levels, at_most(30)) == levels  # fits: untouched
    assert short_labels(levels, at_most(12)) == ["…icosphere:1", "…icosphere:3", "…cosphere:10"]
    assert short_labels(levels, at_most(3)) == ["…:1", "…:3", "…10"]
    scans = ["scan_001_highres.obj", "scan_002_highres.obj"]
    assert short_labels(scans, at_most(12)) == ["scan_001_hi…", "scan_002_hi…"]
    assert short_labels(scans, at_most(5)) == ["…001…", "…002…"]
    # Nothing shared (or one value): the middle goes, the start and the end stay.
    assert short_labels(["aaaaaaaaaaaaaaaa", "bbbbbbbbbbbbbbbbbbbb"], at_most(8)) == ["aaa…aaaa", "bbb…bbbb"]


def test_narrow_mesh_labels_still_differ():
    """The sheet labels of mesh levels differ where their columns are narrow."""
    base = load_scene({"mesh": {"source": "builtin:icosphere:1"}})
    sweep = make_sweep(base, [LEVELS, "lights[0].exponent=1,2"], "96x96")
    font = sheet_font(font_size(sweep))
    layout = Layout.of(sweep, font)
    texts = column_texts(sweep, layout, font)
    assert [t[-2:] for t in texts] == [":1", ":3", ":5"] and all(t.startswith("…") for t in texts)
    assert row_texts(sweep, layout, font) == ["1", "2"]
    picture = np.asarray(compose(sweep, {})[0])  # the labels alone: no cell rendered
    strip = slice(layout.line + layout.gap, layout.top - layout.gap)  # below the key, above the cells
    drawn = [picture[strip, x:x + w].tobytes() for x, _, w, _ in (layout.rect(0, c) for c in range(3))]
    assert len(set(drawn)) == 3, "two columns read the same"


def numbers(count: int) -> str:
    return ",".join(str(n) for n in range(1, count + 1))


TOO_MUCH = {
    "a side": (["--vary", "shading=flat,gouraud,phong", "--size", "16000x16000"],
               "{out}: the sheet would be 48056x16114 pixels (3 by 1 cells of 16000x16000, with labels), "
               "more than the 16384 a side may have"),
    "all pixels": (["--vary", "shading=flat,gouraud,phong", "--size", "5000x5000"],
                   "{out}: the sheet would be 15056x5114 pixels (3 by 1 cells of 5000x5000, with labels), "
                   "76996384 in all, more than the 67108864 (8192x8192) a sheet may have"),
    "a million cells": (["--vary", f"material.shininess={numbers(1000)}", "--vary",
                         f"lights[0].exponent={numbers(1000)}", "--size", "1x1"],
                        "--vary: material.shininess: 1000 values, more than the 256 cells a sweep may have"),
    "cells of two keys": (["--vary", f"material.shininess={numbers(30)}", "--vary",
                           f"lights[0].exponent={numbers(30)}", "--size", "1x1"],
                          "--vary: 30 columns by 30 rows are 900 cells, more than the 256 a sweep may have"),
}


@pytest.mark.parametrize("case", TOO_MUCH)
def test_too_big_a_sweep_is_refused_before_any_cell_renders(tmp_path, scene_file, capsys, monkeypatch, case):
    monkeypatch.setattr(workers, "render_cells", lambda *args: pytest.fail("a cell was rendered"))
    arguments, message = TOO_MUCH[case]
    out = tmp_path / "sheet.png"
    assert main(["sweep", str(scene_file), *arguments, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err == f"lighting-explorer: {message.format(out=out)}\n"
    assert list(tmp_path.iterdir()) == [scene_file]


def test_the_largest_sweep_of_the_largest_scene_can_be_read_back():
    spots = [{"type": "spot", "position": [0, 0, 3], "edge_deg": 2}] * 8  # every light a scene may have
    base = load_scene({**SCENE, "lights": spots})
    sweep = make_sweep(base, [f"material.shininess={numbers(16)}", f"lights[7].exponent={numbers(16)}"], "16x16")
    assert sweep.shape[0] * sweep.shape[1] == limits.MAX_CELLS
    check_sheet(sweep, cells(sweep), "sheet.png")  # its JSON fits what read_sheet_json accepts


def test_a_sheet_whose_json_would_not_read_back_is_refused(monkeypatch):
    sweep = make_sweep(load_scene(SCENE), [f"material.shininess={numbers(16)}"], "8x6")
    monkeypatch.setattr(limits, "MAX_SHEET_TEXT_BYTES", 10_000)  # 16 cells of ~1 KB each
    with pytest.raises(ValueError, match=r"^sheet\.png: the sheet would carry 1\d{4} bytes of sweep JSON "
                                         r"\(every cell's full scene\), more than the 10000 a sheet may carry"):
        check_sheet(sweep, cells(sweep), "sheet.png")


def test_out_of_memory_while_composing_is_one_line_and_no_file(tmp_path, scene_file, capsys, monkeypatch):
    def no_memory(*args):
        raise MemoryError
    monkeypatch.setattr(sheet, "compose", no_memory)
    out = tmp_path / "sheet.png"
    assert main(["sweep", str(scene_file), "--vary", "shading=flat,phong", "--size", "8x6", "--jobs", "1",
                 "--out", str(out)]) == 2
    assert capsys.readouterr().err == f"lighting-explorer: {out}: not enough memory to compose the 34x54 sheet\n"
    assert list(tmp_path.iterdir()) == [scene_file]


def png_claiming(width: int, height: int) -> bytes:
    """A PNG of only a header claiming width x height pixels (and no pixels)."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) + \
        chunk(b"IEND", b"")


def test_huge_png_sweep_without_decoding(tmp_path, capsys):
    """A png claiming a huge picture is read for its sweep without decoding."""
    huge = tmp_path / "huge.png"
    huge.write_bytes(png_claiming(60000, 60000))  # Pillow would refuse it as a decompression bomb
    assert read_sheet_json(huge) is None
    assert main(["sweep", str(huge), "--out", str(tmp_path / "sheet.png")]) == 2
    assert capsys.readouterr().err == ("lighting-explorer: --vary: expected at least one --vary KEY=V1,V2,… "
                                       "(or a sheet to render again)\n")


@pytest.mark.parametrize("name, problem", [("empty.obj", "file is empty"), ("missing.obj", "no such file"),
                                           ("folder.obj", "is a directory, not a mesh file")])
def test_bad_mesh_cell_refused_first(tmp_path, scene_file, capsys, monkeypatch,
                                                                     name, problem):
    """A bad mesh file in a cell is refused before any cell renders."""
    monkeypatch.setattr(workers, "render_cells", lambda *args: pytest.fail("a cell was rendered"))
    (tmp_path / "empty.obj").write_bytes(b"")
    (tmp_path / "folder.obj").mkdir()
    mesh = tmp_path / name
    assert main(["sweep", str(scene_file), "--vary", f"mesh.source=builtin:cube,{mesh}", "--vary",
                 "shading=flat,phong", "--size", "8x6", "--out", str(tmp_path / "sheet.png")]) == 2
    assert capsys.readouterr().err == (f"lighting-explorer: --vary mesh.source={name} with shading=flat: "
                                       f"mesh.source: {mesh}: {problem}\n")
    assert not (tmp_path / "sheet.png").exists()


def test_mistyped_builtin_refused_first(tmp_path, scene_file, capsys, monkeypatch):
    """A mistyped built in mesh is refused before any cell renders."""
    monkeypatch.setattr(workers, "render_cells", lambda *args: pytest.fail("a cell was rendered"))
    assert main(["sweep", str(scene_file), "--vary", "mesh.source=builtin:cube,builtin:cubee",
                 "--size", "8x6", "--out", str(tmp_path / "sheet.png")]) == 2
    assert capsys.readouterr().err.startswith("lighting-explorer: --vary mesh.source=builtin:cubee: "
                                              "mesh.source: builtin:cubee: unknown built-in mesh (known: ")
    assert not (tmp_path / "sheet.png").exists()


def test_a_mesh_file_is_not_read_to_plan_a_sweep(tmp_path, monkeypatch):
    import app.mesh.load
    mesh = tmp_path / "tri.obj"
    mesh.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    monkeypatch.setattr(app.mesh.load, "read_mesh", lambda *args: pytest.fail("read before rendering"))
    sweep = make_sweep(load_scene(SCENE), [f"mesh.source=builtin:cube,{mesh}"], "8x6")
    assert [c.scene.mesh.source for c in cells(sweep)] == ["builtin:cube", str(mesh)]


@pytest.fixture
def fresh_worker_globals(monkeypatch):
    """This process standing in for a worker: its renderer globals restored after."""
    monkeypatch.setattr(workers, "_renderer", None)
    monkeypatch.setattr(workers, "_startup_error", None)
    monkeypatch.setenv("LP_NUM_THREADS", "1")  # _start_worker sets it where unset


def test_a_worker_out_of_memory_says_so_in_one_line(monkeypatch, fresh_worker_globals):
    import moderngl
    import app.render.headless

    def no_framebuffer(width, height):
        raise moderngl.Error("the framebuffer is not complete (INCOMPLETE_ATTACHMENT)")
    monkeypatch.setattr(app.render.headless, "HeadlessRenderer", no_framebuffer)
    workers._start_worker(4600, 4600, 1)  # what ulimit -v 900000 gave, as a traceback and a broken pool
    scene = load_scene(SCENE)
    assert workers._render_cell(scene) == ("cannot make a 4600x4600 renderer: "
                                           "the framebuffer is not complete (INCOMPLETE_ATTACHMENT)")

    class OutOfMemory:
        def render(self, scene):
            raise MemoryError
    monkeypatch.setattr(workers, "_startup_error", None)
    monkeypatch.setattr(workers, "_renderer", OutOfMemory())
    assert workers._render_cell(scene) == "not enough memory to render the cell and hand it back"


def test_too_big_picture_names_the_cell():
    """A picture too big to hand back is one line naming the cell."""
    from concurrent.futures import Future
    sweep = make_sweep(load_scene(SCENE), ["shading=flat,phong"], "8x6")
    failed = Future()
    failed.set_exception(MemoryError())  # what ulimit -v 1100000 gave, pickling a 4600x4600 cell
    with SweepRun(sweep, jobs=1) as run:
        with pytest.raises(ValueError, match=r"^sweep cell \(row 1, column 2\): not enough memory to render "
                                             r"the cell and hand it back$"):
            run._result(cells(sweep)[1], failed)
        assert run.done  # the run is over: no cell after it
