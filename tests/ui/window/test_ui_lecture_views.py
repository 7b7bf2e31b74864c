"""The lecture's views in the real window (issue 18), each in its own process
on a private Xvfb (ui_support.window_test): the terms view is what `render
--terms` writes, materials side by side are the render command's pictures of
each material. Screenshots go to docs/shots/issue18-*.png."""
from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from ui_support import close_explorer, frames, open_explorer, screen_after_frame, window_test, xvfb_display  # noqa: F401

from repo_paths import ROOT

SHOTS = ROOT / "docs" / "shots"

if shutil.which("xdotool") is None:
    pytest.fail("xdotool is not installed: ./install.sh installs it", pytrace=False)


def xdo(config, *args: str, frames_after: int = 3) -> None:
    subprocess.run(["xdotool", *args], check=True, env=os.environ)
    frames(config, frames_after)


def region(window: np.ndarray, viewport) -> np.ndarray:
    x, y, w, h = viewport
    top = window.shape[0] - y - h
    return window[top:top + h, x:x + w]


def save_shot(image: np.ndarray, name: str) -> None:
    from PIL import Image
    SHOTS.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(SHOTS / f"issue18-{name}.png")


def quiet(config) -> None:
    """No light markers (the render command draws none)."""
    config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))


def window_box(title: str) -> tuple[float, float, float, float]:
    """(x, y, w, h) of an ImGui window as last drawn (floating or docked), window units."""
    from imgui_bundle import imgui
    window = imgui.internal.find_window_by_name(title)
    assert window is not None, f"no window {title!r}"
    return window.pos.x, window.pos.y, window.size.x, window.size.y


def same_picture(shown: np.ndarray, expected: np.ndarray, what: str, strict: bool = False) -> None:
    """Within 2 levels of 255; `strict`: every pixel (else a few near-tie edge pixels may differ)."""
    assert shown.shape == expected.shape, f"{what}: {shown.shape} against {expected.shape}"
    if strict:
        worst = int(np.abs(shown.astype(int) - expected.astype(int)).max())
        assert worst <= 2, f"{what} differs from the headless render by {worst} levels"
        return
    # A pane lies hundreds of pixels into the window, the headless picture at 0: an edge
    # pixel that is a near tie may fall the other way in the rasteriser (a few in 10^4).
    bad = np.abs(shown.astype(int) - expected.astype(int)).max(axis=2) > 2
    assert bad.mean() < 5e-4, f"{what} differs from the headless render in {bad.sum()} pixels"


@window_test
def test_terms_view_panes_are_render_terms(tmp):
    from app.render.headless import HeadlessRenderer
    from app.ui.state.analysis import COMPARE, TERMS
    from app.ui.view.panes import view_panes
    from app.ui.view.screenshot import sized

    config = open_explorer()
    try:
        quiet(config)
        xdo(config, "key", "v")                                    # Single -> Compare
        xdo(config, "key", "v")                                    # Compare -> Terms
        assert config.state.analysis.view_mode == TERMS
        window = screen_after_frame(config, before_ui=True)
        panes = view_panes(config.layout, config.state.analysis)
        assert [p.term for p in panes] == ["ambient", "diffuse", "specular", "sum"]
        size = panes[0].size
        with HeadlessRenderer(*size) as headless:
            expected = headless.render_terms(sized(config.state.scene, *size))
        for pane in panes:
            same_picture(region(window, pane.viewport), expected[pane.term], f"the {pane.term} pane", strict=True)
        save_shot(screen_after_frame(config), "terms")

        # a double click on the specular pane enlarges it; its picture is the specular term at its size
        specular = panes[2]
        ox, oy = config.wnd.position
        x, y, w, h = specular.rect
        xdo(config, "mousemove", str(ox + int(x + w / 2)), str(oy + int(y + h / 2)), frames_after=2)
        xdo(config, "click", "--repeat", "2", "--delay", "80", "1", frames_after=4)
        assert config.state.analysis.terms_pane == "specular"
        window = screen_after_frame(config, before_ui=True)
        big = view_panes(config.layout, config.state.analysis)[0]
        with HeadlessRenderer(*big.size) as headless:
            expected = headless.render(sized(config.state.scene, *big.size), "specular")
        same_picture(region(window, big.viewport), expected, "the enlarged specular pane")
        save_shot(screen_after_frame(config), "terms-picked")
        xdo(config, "key", "v")                                    # Terms -> Error
        assert config.state.analysis.view_mode not in (TERMS, COMPARE)
    finally:
        close_explorer(config)


@window_test
def test_materials_side_by_side_are_the_render_commands_pictures(tmp):
    from app.render.headless import HeadlessRenderer
    from app.scene.materials import load_preset
    from app.ui.analysis.commands import materials_side_by_side
    from app.ui.analysis.draw import pane_scene
    from app.ui.view.panes import view_panes
    from app.ui.view.screenshot import sized

    config = open_explorer()
    try:
        quiet(config)
        config.widgets.rects = {}
        xdo(config, "mousemove", "1", "1", frames_after=1)
        from ui_support import x_click
        x_click(config, config.widgets.rects["View"])
        x_click(config, config.widgets.rects["Materials side by side"])
        analysis = config.state.analysis
        assert (analysis.view_mode, analysis.contrast) == ("compare", "vary")
        assert analysis == materials_side_by_side(analysis)
        assert config.state.scene.material.name == "emerald"      # the current one, beside three others
        assert analysis.vary_values == ("current", "gold", "chrome", "jade")
        frames(config, 2)
        window = screen_after_frame(config, before_ui=True)
        panes = view_panes(config.layout, analysis)
        assert len(panes) == 4
        view_size = config.layout.viewport()[2:]
        for pane, name in zip(panes, analysis.vary_values):
            scene = config.state.scene
            scene = scene if name == "current" else scene.with_(material=load_preset(name))
            scene = sized(pane_scene(scene, pane, view_size), *pane.size)
            with HeadlessRenderer(*pane.size) as headless:
                expected = headless.render(scene)
            same_picture(region(window, pane.viewport), expected, f"the {name} pane")
        save_shot(screen_after_frame(config), "materials")
    finally:
        close_explorer(config)


@window_test
def test_tour_in_both_languages_gives_the_scene_back(tmp):
    from ui_support import x_click
    from app.lecture.tour import load_tour
    from app.ui.state.analysis import COMPARE, TERMS
    from app.ui.tour.steps import tour_state

    config = open_explorer()
    try:
        before_scene, before_analysis = config.state.scene, config.state.analysis
        config.widgets.rects = {}
        xdo(config, "mousemove", "1", "1", frames_after=1)
        x_click(config, config.widgets.rects["Help"])
        x_click(config, config.widgets.rects["Lecture tour"])
        assert tour_state(config.state).open
        english, spanish = load_tour("en"), load_tour("es")
        assert config.state.scene == english.steps[0].scene
        for _ in range(2):                                        # models -> ambient -> diffuse
            x_click(config, config.widgets.rects["Next##tour"], frames_after=6)
        step = english.steps[2]
        assert tour_state(config.state).step == 2 and config.state.scene == step.scene
        assert (config.state.analysis.view_mode, config.state.analysis.terms_pane) == (TERMS, "diffuse")
        frames(config, 4)
        save_shot(screen_after_frame(config), "tour-en")
        x_click(config, config.widgets.rects["Language##tour:Español"], frames_after=4)
        assert tour_state(config.state).language == "es"
        for _ in range(3):                                        # -> attenuation -> specular -> alpha
            x_click(config, config.widgets.rects["Siguiente##tour"], frames_after=6)
        assert tour_state(config.state).step == 5
        analysis = config.state.analysis
        assert (analysis.view_mode, analysis.vary_key, analysis.vary_values) == \
            (COMPARE, "material.shininess", (3, 10, 100))
        assert spanish.steps[5].scene == config.state.scene
        frames(config, 4)
        save_shot(screen_after_frame(config), "tour-es")
        for _ in range(6):                                        # ... -> gouraud_phong, the last step
            x_click(config, config.widgets.rects["Siguiente##tour"], frames_after=4)
        from ui_support import frames_until
        frames_until(config, lambda: config.state.loading is None and not config.host.loading)
        frames(config, 3)
        assert tour_state(config.state).step == 11 and config.state.analysis.vary_values == ("gouraud", "phong")
        from app.ui.view.panes import view_panes
        window = screen_after_frame(config, before_ui=True)
        gouraud, phong = (region(window, p.viewport).astype(int).sum(axis=2).max()
                          for p in view_panes(config.layout, config.state.analysis))
        assert gouraud < phong - 60, f"Gouraud's peak {gouraud} is not below Phong's {phong}: the highlight is not lost"
        save_shot(screen_after_frame(config), "tour-shading-es")
        x_click(config, config.widgets.rects["Salir del recorrido##tour"], frames_after=6)
        assert not tour_state(config.state).open
        assert config.state.scene == before_scene and config.state.analysis == before_analysis
    finally:
        close_explorer(config)


@window_test
def test_lobe_window_with_an_overlay_and_the_sphere_dragged(tmp):
    from ui_support import x_click
    from app.ui.lobe.panel import lobe_state
    from app.ui.lobe.sphere import pointed_light
    from app.ui.lobe.state import Overlay

    config = open_explorer(size=(1400, 900))
    try:
        config.widgets.rects, config.lobes.widgets.rects = {}, {}
        camera = config.state.scene.camera
        xdo(config, "mousemove", "1", "1", frames_after=1)
        x_click(config, config.widgets.rects["View"])
        x_click(config, config.widgets.rects["Lobe"], frames_after=6)
        assert lobe_state(config.state).show
        x_click(config, config.lobes.widgets.rects["Add overlay"], frames_after=4)
        assert lobe_state(config.state).overlays == (Overlay(), Overlay("gold", "phong"))
        x0, y0, x1, y1 = config.lobes.widgets.rects["##lit sphere"]
        ox, oy = config.wnd.position
        # drag from the sphere's centre to a point right of and above it
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        tx, ty = cx + 0.5 * (x1 - x0) / 2, cy - 0.3 * (y1 - y0) / 2
        xdo(config, "mousemove", str(ox + int(cx)), str(oy + int(cy)), frames_after=2)
        xdo(config, "mousedown", "1", frames_after=2)
        xdo(config, "mousemove", str(ox + int(cx) + 10), str(oy + int(cy)), frames_after=2)
        xdo(config, "mousemove", str(ox + int(tx)), str(oy + int(ty)), frames_after=3)
        lobe = lobe_state(config.state)
        xdo(config, "mouseup", "1", frames_after=3)
        u = 2.0 * (int(tx) - x0) / (x1 - x0) - 1.0
        v = 1.0 - 2.0 * (int(ty) - y0) / (y1 - y0)
        theta, azimuth = pointed_light(u, v)
        assert abs(lobe.incidence_deg - theta) < 1.0, (lobe.incidence_deg, theta)
        assert azimuth[0] > 0.5 and azimuth[1] > 0.2 and lobe.azimuth[0] > 0.5, lobe.azimuth
        assert config.lobes.renderer.draw_count >= 2          # the sphere was drawn again with the light moved
        assert config.state.scene.camera == camera, "a drag in the Lobe window moved the 3D view's camera"
        frames(config, 3)
        # drag L's tip on the polar plot to 60° (the light on the plot's negative side)
        import math
        (x0, y0), (sx, sy) = config.lobes.widgets.polar_frame
        theta = math.radians(lobe_state(config.state).incidence_deg)
        from app.ui.lobe.panel import plotted
        curves, _ = plotted(config.state.scene, lobe_state(config.state))
        length = max(float(c.intensity.max()) for c in curves) * 1.05
        tip = (x0 - math.sin(theta) * length * sx, y0 + math.cos(theta) * length * sy)
        goal = (x0 - math.sin(math.radians(60)) * length * sx, y0 + math.cos(math.radians(60)) * length * sy)
        xdo(config, "mousemove", str(ox + round(tip[0])), str(oy + round(tip[1])), frames_after=3)
        xdo(config, "mousedown", "1", frames_after=2)
        xdo(config, "mousemove", str(ox + round((tip[0] + goal[0]) / 2)), str(oy + round((tip[1] + goal[1]) / 2)),
            frames_after=2)
        xdo(config, "mousemove", str(ox + round(goal[0])), str(oy + round(goal[1])), frames_after=3)
        xdo(config, "mouseup", "1", frames_after=3)
        assert abs(lobe_state(config.state).incidence_deg - 60.0) < 1.5, lobe_state(config.state).incidence_deg
        assert config.state.scene.camera == camera
        save_shot(screen_after_frame(config), "lobe")
    finally:
        close_explorer(config)


@window_test
def test_lecture_figures_window_shows_and_writes_the_figures(tmp):
    from PIL import Image
    from ui_support import x_click
    from app.lecture.gallery import FIGURES, figure_files
    from app.ui.figures.panel import figures_state

    config = open_explorer(size=(1400, 900))
    try:
        config.widgets.rects = config.figures.widgets.rects = {}
        xdo(config, "mousemove", "1", "1", frames_after=1)
        x_click(config, config.widgets.rects["Help"])
        x_click(config, config.widgets.rects["Lecture figures"], frames_after=len(FIGURES) + 3)
        assert figures_state(config.state).show
        assert set(config.figures.pictures) == {f.name for f in FIGURES}
        save_shot(screen_after_frame(config), "figures")
        x_click(config, config.figures.widgets.rects["Write them to a folder..."], frames_after=3)
        assert config.state.dialog is not None and config.state.dialog.mode == "folder"
        out = tmp / "lecture"
        config.state = config.state.with_(dialog=None).ask("write_figures", str(out))
        frames(config, 3)
        expected = figure_files()                       # what `lighting-explorer figures` writes
        assert sorted(p.name for p in out.iterdir()) == sorted(expected)
        for name, data in expected.items():
            if name.endswith(".png"):
                with Image.open(out / name) as png:
                    written = np.asarray(png.convert("RGB")).astype(int)
                from io import BytesIO
                with Image.open(BytesIO(data)) as png:
                    command = np.asarray(png.convert("RGB")).astype(int)
                assert written.shape == command.shape and np.abs(written - command).max() <= 2, name
            else:
                assert (out / name).read_text() == data
        assert "Lecture figures: 8 files" in config.state.status.text
    finally:
        close_explorer(config)


@window_test
def test_sweep_of_material_presets_fits_its_window(tmp):
    import time
    from ui_support import x_click

    config = open_explorer()
    try:
        config.widgets.rects, config.sweeps.widgets.rects = {}, {}
        xdo(config, "mousemove", "1", "1", frames_after=1)
        x_click(config, config.widgets.rects["View"])
        x_click(config, config.widgets.rects["Sweep..."])
        sweep = config.state.sweep.with_(columns="material preset", column_values="emerald,gold,chrome,jade,ruby",
                                         rows="shading mode", row_values="flat,gouraud,phong")
        config.state = config.state.with_(sweep=sweep)
        frames(config, 2)
        x_click(config, config.sweeps.widgets.rects["Render"], frames_after=3)
        plan = config.state.sweep.plan
        assert plan.shape == (3, 5) and plan.columns.key == "material"
        deadline = time.monotonic() + 240
        while not config.state.sweep.complete:
            assert time.monotonic() < deadline, "the sweep did not finish"
            frames(config, 2)
        frames(config, 3)
        x, y, w, h = window_box("Sweep")
        for column in range(5):                               # every column inside the window: none clipped
            x0, y0, x1, y1 = config.sweeps.widgets.rects[f"##cell0,{column}"]
            assert x <= x0 and x1 <= x + w, f"column {column} at {x0}..{x1}, the window {x}..{x + w}"
        assert x1 - x0 < plan.size.width, "the 5 columns of 160 px were not scaled to fit"
        from app.sweep.plan import cells
        assert [cell.scene.material.name for cell in cells(plan)[:5]] == ["emerald", "gold", "chrome", "jade", "ruby"]
        save_shot(screen_after_frame(config), "sweep-materials")
        # unticked, the cells keep their size and the sheet scrolls sideways in its own region
        config.state = config.state.with_(sweep=config.state.sweep.with_(fit=False))
        frames(config, 3)
        x0, y0, x1, y1 = config.sweeps.widgets.rects["##cell0,0"]
        assert round(x1 - x0) >= plan.size.width
        from imgui_bundle import imgui
        sheet = [win for win in imgui.get_current_context().windows if win.name.startswith("Sweep/##sheet_area")]
        assert sheet and sheet[0].scroll_max.x > 0, "the full-size sheet does not scroll sideways"
    finally:
        close_explorer(config)
