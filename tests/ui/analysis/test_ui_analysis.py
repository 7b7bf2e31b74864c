"""The analysis tools in the real window (pyglet under Xvfb, each test in
its own process, see ui_support.window_test), driven by real X events where
the mapping matters: the compare panes are the render command's pictures,
the error view measures Gouraud and Phong against Phong on the finer surface
(built off the UI thread; nothing for Phong on the flat plane), an
Alt+click probes exactly the pixel under the pointer and the Analysis
window shows the float64 model there, the wipe's divider drags. Screenshots
of each view are left in the test's tmp folder (analysis-*.png)."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from ui_support import close_explorer, frames, frames_until, open_explorer, screen_after_frame, window_test, xvfb_display  # noqa: F401

if shutil.which("xdotool") is None:
    pytest.fail("xdotool is not installed: ./install.sh --dev installs it", pytrace=False)


def xdo(config, *args: str, frames_after: int = 3) -> None:
    subprocess.run(["xdotool", *args], check=True, env=os.environ)
    frames(config, frames_after)


def point_at(config, x: int, y: int) -> None:
    """Put the pointer on window pixel (x, y) (X11 coordinates: row 0 at the top)."""
    ox, oy = config.wnd.position
    xdo(config, "mousemove", str(ox + x), str(oy + y), frames_after=1)


def view_pixels(config) -> np.ndarray:
    """The window's pixels after the 3D pass, before the UI pass draws over them."""
    return screen_after_frame(config, before_ui=True)


def region(config, window: np.ndarray, viewport) -> np.ndarray:
    x, y, w, h = viewport
    top = window.shape[0] - y - h
    return window[top:top + h, x:x + w]


def save(image: np.ndarray, path: Path) -> None:
    from PIL import Image
    Image.fromarray(image).save(path)


def render_command(scene, tmp: Path, name: str) -> np.ndarray:
    """The picture `lighting-explorer render` makes of `scene` (its own process, EGL)."""
    from PIL import Image
    from app.scene.io import save_scene
    save_scene(scene, tmp / f"{name}.json")
    subprocess.run([sys.executable, "-m", "app.cli", "render", str(tmp / f"{name}.json"),
                    "--out", str(tmp / f"{name}.png")], check=True)
    with Image.open(tmp / f"{name}.png") as png:
        return np.asarray(png.convert("RGB"))


def set_analysis(config, **changes) -> None:
    config.state = config.state.with_(analysis=config.state.analysis.with_(**changes))


def quiet(config):
    """No light markers (the render command draws none) and a shiny material."""
    from app.scene.model import Material
    config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))
    scene = config.state.scene
    config.state = config.state.with_(scene=scene.with_(material=Material(
        (0.05, 0.05, 0.08), (0.35, 0.45, 0.7), (0.9, 0.9, 0.9), 60.0, None)))


@window_test
def test_compare_panes_are_the_render_commands_pictures(tmp):
    from app.ui.analysis.draw import pane_scene
    from app.ui.state.analysis import COMPARE, SINGLE
    from app.ui.view.screenshot import sized
    from app.ui.view.panes import view_panes

    config = open_explorer()
    try:
        quiet(config)
        xdo(config, "key", "v")                                    # Single -> Compare
        assert config.state.analysis.view_mode == COMPARE
        save(screen_after_frame(config), tmp / "analysis-compare.png")
        window = view_pixels(config)
        for pane in view_panes(config.layout, config.state.analysis):
            # each pane is its mode with the camera stepped back for the pane's aspect
            view_size = config.layout.viewport()[2:]
            scene = sized(pane_scene(config.state.scene, pane, view_size), *pane.size)
            expected = render_command(scene, tmp, pane.shading)
            shown = region(config, window, pane.viewport).astype(int)
            assert shown.shape == expected.shape
            # A pane sits 380+ px into the window, the render command's picture at 0: the
            # rasteriser snaps vertices to its sub-pixel grid at different offsets, so an
            # edge pixel that is a near tie may fall the other way (seen: 1 of 95,000).
            bad = np.abs(shown - expected).max(axis=2) > 2
            assert bad.mean() < 5e-4, f"{pane.shading} pane differs from the render command in {bad.sum()} pixels"
        xdo(config, "key", "v")
        xdo(config, "key", "v")
        xdo(config, "key", "v")                                    # Compare -> Terms -> Error -> Single
        assert config.state.analysis.view_mode == SINGLE
    finally:
        close_explorer(config)


@window_test
def test_error_view_measures_and_recomputes_only_on_change(tmp):
    from app.accuracy.heat_map import UNCOVERED
    from app.ui.state.analysis import ERROR

    config = open_explorer()
    try:
        quiet(config)
        config.state = config.state.with_(scene=config.state.scene.with_(shading="gouraud"))
        set_analysis(config, view_mode=ERROR, error_scale="16")
        frames_until(config, lambda: config.state.analysis.error is not None)   # the teapot's patches, finer
        frames(config, 2)
        stats = config.state.analysis.error
        assert stats is not None and stats.max_level > 20 and stats.rmse > 0.5
        window = screen_after_frame(config)
        save(window, tmp / "analysis-error.png")
        view = region(config, window, config.layout.viewport())
        uncovered = np.all(view == UNCOVERED, axis=2)
        assert 0.3 < uncovered.mean() < 0.95
        em, programs = config.analysis.error_map, config.view.renderer.programs
        count, compiles = em.update_count, programs.compile_count
        frames(config, 4)                                          # idle frames
        assert em.update_count == count
        material = config.state.scene.material
        for alpha in (30.0, 31.0, 32.0):                           # a slider drag
            config.state = config.state.with_(scene=config.state.scene.with_(material=replace(material, shininess=alpha)))
            frames(config, 1)
        assert em.update_count == count + 3 and programs.compile_count == compiles
        xdo(config, "key", "3")                                    # Phong against the finer patches
        phong = config.state.analysis.error
        assert phong.max_level > 5 and 0.0 < phong.rmse < stats.rmse
        assert em.references.build_count == 1                      # one reference for every mode
        config.state = config.state.with_(scene=config.state.scene.with_(mesh=replace(
            config.state.scene.mesh, source="builtin:plane")))
        frames_until(config, lambda: config.state.analysis.error not in (None, phong))
        assert config.state.analysis.error.max_level == 0          # flat: Phong is exact
    finally:
        close_explorer(config)


@window_test
def test_alt_click_probes_the_pixel_under_the_pointer(tmp):
    from app.model.lighting import light_terms, lights_in_eye_space, unit_or
    from app.model.probe import probe_pixel
    from app.model.transforms import view_matrix

    config = open_explorer(size=(1500, 960))                      # room for the numbers and the plots
    try:
        quiet(config)
        # The Analysis window, docked beside the view, opened first: the probe
        # would open it, and the view, narrowed, would move the pixel.
        config.state = config.state.with_(analysis=config.state.analysis.with_(show_window=True))
        frames(config, 3)
        before = view_pixels(config)
        left, bottom, width, height = config.layout.viewport()
        top = before.shape[0] - bottom - height
        column, row = int(width * 0.56), int(height * 0.42)         # on the teapot's body
        point_at(config, left + column, top + row)
        xdo(config, "keydown", "alt", frames_after=1)
        xdo(config, "click", "1", frames_after=1)
        xdo(config, "keyup", "alt", frames_after=4)
        analysis, scene = config.state.analysis, config.state.scene
        assert analysis.probe_at is not None and analysis.probe_at.pixel == (column, row)
        assert analysis.probe_at.size == (width, height) and analysis.show_window
        camera_before = scene.camera
        probe = analysis.probe
        assert probe is not None and probe.pixel == (column, row)
        # The probed colour is the pixel the window showed there (Phong, per fragment).
        shown = before[top + row, left + column].astype(int)
        assert np.abs(np.round(255 * probe.colour) - shown).max() <= 3
        # Every number is the float64 model at that point.
        mesh = config.view.renderer.prepared_mesh(scene.mesh)
        again = probe_pixel(scene, mesh, width, height, column, row)
        assert np.allclose(again.position, probe.position) and np.allclose(again.normal, probe.normal)
        P, N = probe.position[None], probe.normal[None]
        for light, eye_light in zip(probe.lights, lights_in_eye_space(scene.lights, view_matrix(scene.camera))):
            terms = light_terms(eye_light, scene.material, P, N, unit_or(-P, N))
            for key in ("ambient", "diffuse", "specular", "attenuation", "spot", "n_dot_l", "r_dot_v", "total"):
                assert np.allclose(light.terms[key], terms[key][0], rtol=1e-12, atol=1e-15), key
        config.widgets.rects = {}
        save(screen_after_frame(config), tmp / "analysis-probe.png")
        window = view_pixels(config)
        plots = sorted(label.split("##")[1] for label in config.widgets.rects if "##" in label
                       and label.split("##")[1] in ("attenuation", "spot", "lobe"))
        assert plots == ["attenuation", "lobe", "spot"], "the Analysis window has no plots"
        assert config.state.scene.camera == camera_before, "an Alt+click must not orbit"
        view = config.layout.viewport()
        drawn = np.any(region(config, window, view) != region(config, before, view), axis=2)
        assert drawn[row - 3:row + 4, column - 3:column + 4].any(), "no probe marker at the probed pixel"
    finally:
        close_explorer(config)


@window_test
def test_wipe_divider_drags_and_probe_tool_key(tmp):
    from app.ui.state.analysis import COMPARE, WIPE

    config = open_explorer()
    try:
        quiet(config)
        set_analysis(config, view_mode=COMPARE, compare_layout=WIPE, wipe_modes=("flat", "phong"))
        frames(config, 3)
        x, y, w, h = config.layout.view_rect
        divider = int(x + 0.5 * w)
        point_at(config, divider, int(y + h / 2))
        xdo(config, "mousedown", "1", frames_after=1)
        for step in range(1, 5):
            point_at(config, divider - step * 40, int(y + h / 2))
        xdo(config, "mouseup", "1")
        split = config.state.analysis.wipe_split
        assert split == pytest.approx((divider - 160 - x) / w, abs=0.01)
        save(screen_after_frame(config), tmp / "analysis-wipe.png")
        camera = config.state.scene.camera
        xdo(config, "key", "p")                                   # probe tool: a plain click probes
        assert config.state.analysis.probe_tool
        point_at(config, int(x + 0.35 * w), int(y + 0.45 * h))   # left of the Analysis window
        xdo(config, "click", "1", frames_after=4)
        assert config.state.analysis.probe_at is not None and config.state.scene.camera == camera
    finally:
        close_explorer(config)
