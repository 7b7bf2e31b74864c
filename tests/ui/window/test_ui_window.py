"""The real window (pyglet under Xvfb, each test in its own process, see
ui_support.window_test): screenshots carry a scene that re-renders to the
same picture, the window shows what `lighting-explorer render` gives for the
same scene, sliders never recompile or re-upload, bad files leave the window
alive and the scene unchanged, the session is restored or set aside."""
from __future__ import annotations

import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

from ui_support import (ScriptedWidgets, close_explorer, frames, loaded, open_explorer, screen_after_frame,
                        window_test, xvfb_display)  # noqa: F401

SHOTS = "pictures/lighting-explorer"


def view_region(config, window: np.ndarray) -> np.ndarray:
    """The 3D view's pixels out of a whole-window image (row 0 at the top)."""
    x, y, w, h = config.layout.viewport()
    top = window.shape[0] - y - h
    return window[top:top + h, x:x + w]


def read_png(path: Path) -> np.ndarray:
    from PIL import Image
    with Image.open(path) as png:
        return np.asarray(png.convert("RGB"))


def render_command(scene, tmp: Path, name: str) -> np.ndarray:
    """The picture `lighting-explorer render` makes of `scene` (a separate process, EGL)."""
    from app.scene.io import save_scene
    save_scene(scene, tmp / f"{name}.json")
    subprocess.run([sys.executable, "-m", "app.cli", "render", str(tmp / f"{name}.json"),
                    "--out", str(tmp / f"{name}.png")], check=True)
    return read_png(tmp / f"{name}.png")


def new_shots(tmp: Path, before=()) -> list[Path]:
    return sorted(set((tmp / SHOTS).glob("*.png")) - set(before))


@window_test
def test_screenshot_of_the_view_and_of_the_window(tmp):
    from app.api import load_scene, render_image
    from app.ui.view.screenshot import sized
    from app.ui.state.ui_state import SCREENSHOT

    config = open_explorer()
    try:
        frames(config, 3)
        config.state = config.state.ask(SCREENSHOT)
        frames(config, 1)
        (shot,) = new_shots(tmp)
        image = read_png(shot)
        _, _, width, height = config.layout.viewport()
        assert image.shape == (height, width, 3)
        background = np.round(np.asarray(config.state.scene.background) * 255)
        covered = np.abs(image.astype(int) - background).max(axis=2) > 3
        assert 0.05 < covered.mean() < 0.9, "the mesh is not in the screenshot"
        embedded = load_scene(shot)
        assert embedded == sized(config.state.scene, width, height)
        assert np.abs(render_image(embedded).astype(int) - image).max() <= 2

        config.state = config.state.with_(show_help=False).ask(SCREENSHOT, include_ui=True)
        frames(config, 3)
        (whole,) = new_shots(tmp, [shot])
        window = read_png(whole)
        assert window.shape == (720, 1280, 3)
        same = np.abs(view_region(config, window).astype(int) - image).max(axis=2) <= 2
        assert same.mean() > 0.99, f"the window's 3D view differs from the shot in {1 - same.mean():.1%}"
        panel = window[60:650, 10:360].astype(int)
        panel_bg = np.round(np.array([0.11, 0.11, 0.12]) * 255)
        assert (np.abs(panel - panel_bg).max(axis=2) <= 2).mean() > 0.3, "no panel in the window shot"
        assert (panel.min(axis=2) > 200).sum() > 500, "no panel text in the window shot"
        assert load_scene(whole).camera == config.state.scene.camera
    finally:
        close_explorer(config)


@window_test
def test_window_shows_what_the_render_command_gives(tmp):
    """A light switched to spot and aimed, δ and the exponent changed through
    the light panel, shading switched by the keys 1 and 2: the 3D view's
    pixels equal `lighting-explorer render` of the same scene within 2/255."""
    from app.ui.view.screenshot import sized
    from app.ui.panels.lights import light_panel

    config = open_explorer()
    try:
        config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))
        config.state = light_panel(config.state, ScriptedWidgets({"Type##light0": "spot"}))
        config.state = light_panel(config.state, ScriptedWidgets(clicks={"Aim at target##light0"}))
        edits = {"Cone δ##light0": 9.0, "Spot exponent##light0": 6.0}
        config.state = light_panel(config.state, ScriptedWidgets(edits))
        assert config.state.scene.lights[0].type == "spot"
        keys, mods = config.wnd.keys, type("Mods", (), {"ctrl": False, "shift": False, "alt": False})()
        for key, shading in ((keys.NUMBER_1, "flat"), (keys.NUMBER_2, "gouraud")):
            config.wnd.key_event_func(key, keys.ACTION_PRESS, mods)
            config.wnd.key_event_func(key, keys.ACTION_RELEASE, mods)
            frames(config, 2)
            assert config.state.scene.shading == shading
            shown = view_region(config, screen_after_frame(config))
            _, _, width, height = config.layout.viewport()
            expected = render_command(sized(config.state.scene, width, height), tmp, shading)
            from PIL import Image
            Image.fromarray(shown).save(tmp / f"{shading}-window.png")
            assert shown.shape == expected.shape
            difference = np.abs(shown.astype(int) - expected).max()
            assert difference <= 2, f"{shading}: window differs from render by {difference}/255"
            brightness = expected.astype(int).max(axis=2)
            # Emerald under La = 0.2 alone is darker than the 0.1 grey background.
            lit, ambient_only = brightness > 120, brightness < 18
            assert lit.mean() > 0.005 and ambient_only.mean() > 0.005, \
                "the cone's edge is not on the mesh: the comparison would prove little"
    finally:
        close_explorer(config)


def bring_into_view(config, label: str) -> tuple[float, float, float, float]:
    """Scroll the panel column (wheel over it) until the widget is on screen."""
    _, top, _, height = config.layout.side_rect
    for _ in range(40):
        x0, y0, x1, y1 = config.widgets.rects[label]
        if y0 >= top and y1 <= top + height:
            return x0, y0, x1, y1
        config.wnd.mouse_position_event_func(100, top + height / 2, 0, 0)
        config.wnd.mouse_scroll_event_func(0, 1 if y0 < top else -1)
        frames(config, 2)
    raise AssertionError(f"{label} never came into view")


def drag_slider(config, label: str, to_fraction: float) -> None:
    """Press on a slider and drag it through the WindowConfig callbacks."""
    x0, y0, x1, y1 = bring_into_view(config, label)
    y, wnd = (y0 + y1) / 2, config.wnd
    wnd.mouse_position_event_func(x0 + 4, y, 0, 0)
    frames(config, 2)
    wnd.mouse_press_event_func(x0 + 4, y, wnd.mouse.left)
    frames(config, 1)
    for step in range(1, 6):
        wnd.mouse_drag_event_func(x0 + (x1 - x0 - 4) * to_fraction * step / 5, y, 5, 0)
        frames(config, 1)
    wnd.mouse_release_event_func(x0 + (x1 - x0 - 4) * to_fraction, y, wnd.mouse.left)
    frames(config, 2)


@window_test
def test_sliders_and_camera_drags_never_recompile_or_reupload(tmp):
    from app.ui.panels.lights import light_panel

    config = open_explorer()
    try:
        config.state = light_panel(config.state, ScriptedWidgets({"Type##light0": "spot"}))
        config.widgets.rects = {}
        frames(config, 3)  # every program this scene needs is compiled now
        renderer = config.view.renderer
        compiled, mesh = renderer.programs.compile_count, renderer.gpu_mesh(config.state.scene.mesh)
        uploads = renderer.upload_count
        before = config.state.scene
        drag_slider(config, "Shininess α", 0.9)
        drag_slider(config, "Cone δ##light0", 0.3)
        drag_slider(config, "strength##light0.diffuse", 0.5)
        wnd, (x, y, w, h) = config.wnd, config.layout.view_rect
        wnd.mouse_position_event_func(x + w / 2, y + h / 2, 0, 0)
        frames(config, 1)
        wnd.mouse_press_event_func(x + w / 2, y + h / 2, wnd.mouse.left)
        wnd.mouse_drag_event_func(x + w / 2 + 80, y + h / 2, 80, 0)
        wnd.mouse_release_event_func(x + w / 2 + 80, y + h / 2, wnd.mouse.left)
        frames(config, 2)
        after = config.state.scene
        assert after.material.shininess > 2 * before.material.shininess
        assert after.lights[0].cutoff_deg != before.lights[0].cutoff_deg
        assert after.lights[0].diffuse != before.lights[0].diffuse
        assert after.camera.eye != before.camera.eye
        assert renderer.programs.compile_count == compiled, "a slider recompiled a program"
        assert renderer.gpu_mesh(after.mesh) is mesh and renderer.upload_count == uploads, "a slider re-uploaded"
    finally:
        close_explorer(config)


@window_test
def test_bad_dropped_files_keep_the_window_and_the_scene(tmp):
    config = open_explorer()
    try:
        bad = {"broken.obj": "v 1 2\nf 1 2 3\n", "broken.json": "{\"lights\": 5}", "shot.png": "no png",
               "empty.stl": ""}
        for name, content in bad.items():
            (tmp / name).write_text(content)
        scene = config.state.scene
        for name in (*bad, "missing.obj"):
            config.wnd.files_dropped_event_func(500, 300, [str(tmp / name)])
            frames(config, 2)
            loaded(config)  # meshes are read off the UI thread
            assert config.state.status.error, f"{name}: no error shown"
            assert Path(name).stem in config.state.status.text or name in config.state.status.text
            assert config.state.scene == scene
        assert config.ctx.error == "GL_NO_ERROR"
    finally:
        close_explorer(config)


@window_test
def test_every_corrupt_start_up_file_is_told(tmp):
    """Five corrupt start-up files (the layout read by the window itself):
    the status line counts five and the Messages window names each one."""
    folder = tmp / "config" / "lighting-explorer"
    (folder / "presets").mkdir(parents=True)
    names = ("session.json", "settings.json", "shader-lab.glsl", "presets/mine.json", "layout.ini")
    for name in names:
        (folder / name).write_bytes(b"\xff\xfe not UTF-8")
    config = open_explorer()
    try:
        frames(config, 2)
        status = config.state.status
        assert status.error and status.text.startswith("5 start-up files"), status
        problems = [m.text for m in config.state.messages if m.error]
        for name in names:
            stem = name.split("/")[-1]
            assert sum(stem + ".corrupt-" in text for text in problems) == 1, (stem, problems)
    finally:
        close_explorer(config)


@window_test
def test_corrupt_session_is_set_aside_and_a_good_one_restored(tmp):
    from app.scene.model import Scene

    folder = tmp / "config" / "lighting-explorer"
    folder.mkdir(parents=True)
    (folder / "session.json").write_text("{\"shading\": \"glossy\"}")
    config = open_explorer()
    try:
        assert config.state.scene == Scene() and config.state.status.error
        assert list(folder.glob("session.json.corrupt-*"))
        config.state = config.state.with_(scene=config.state.scene.with_(shading="flat"))
        frames(config, 2)
    finally:
        close_explorer(config)
    config = open_explorer()
    try:
        assert config.state.scene.shading == "flat" and not config.state.status.error
    finally:
        close_explorer(config)


@window_test
def test_msaa_and_resize_keep_the_view_beside_the_panels(tmp):
    from app.ui.state.ui_state import SCREENSHOT

    config = open_explorer()
    try:
        plain = view_region(config, screen_after_frame(config))
        config.state = config.state.with_(settings=replace(config.state.settings, msaa_samples=4))
        smooth = view_region(config, screen_after_frame(config))
        edges = np.abs(smooth.astype(int) - plain).max(axis=2) > 8
        assert 0 < edges.mean() < 0.05, "MSAA should change the silhouette's pixels only"
        config.state = config.state.ask(SCREENSHOT)
        frames(config, 1)
        assert len(new_shots(tmp)) == 1 and not config.state.status.error
        config.wnd.size = (1000, 640)
        frames(config, 4)
        assert config.wnd.buffer_size == (1000, 640)
        x, y, w, h = config.layout.viewport()
        assert (x, x + w) == (380, 1000) and y + h < 640 and h > 500
        resized = screen_after_frame(config)
        background = np.round(np.asarray(config.state.scene.background) * 255)
        view = view_region(config, resized)
        assert view.shape == (h, w, 3)
        covered = np.abs(view.astype(int) - background).max(axis=2) > 3
        assert 0.05 < covered.mean() < 0.9
    finally:
        close_explorer(config)


@window_test
def test_after_a_resize_the_screen_shows_the_whole_new_frame(tmp):
    """Under llvmpipe the window is shown by a copy that keeps its buffer
    (app.ui.window.present), and Mesa reads a window's new size only on a
    swap: every frame after a resize was drawn into a buffer of the old size,
    shown 320 px low at 500x400 and cut to 1280x720 when grown."""
    from ui_support import on_x_screen

    config = open_explorer()
    try:
        for size in ((500, 400), (1300, 900), (1280, 720)):
            config.wnd.size = size
            frames(config, 4)
            drawn = screen_after_frame(config)  # the frame as GL drew it, top row first
            shown = on_x_screen(config)
            assert shown.shape == drawn.shape == (size[1], size[0], 3)
            differ = np.abs(shown.astype(int) - drawn).max(axis=2) > 2
            assert differ.mean() < 0.001, f"at {size} {differ.mean():.1%} of the screen is not the frame"
            view = view_region(config, shown).astype(int)
            background = np.round(np.asarray(config.state.scene.background) * 255)
            assert (np.abs(view - background).max(axis=2) > 3).mean() > 0.05, f"no mesh on screen at {size}"
    finally:
        close_explorer(config)


@window_test
def test_idle_window_draws_rarely_and_wakes_on_input(tmp):
    import time

    from app.ui.window.main import IDLE_FPS, run_frames

    config = open_explorer()
    try:
        config.last_activity = time.perf_counter() - 10
        start = time.perf_counter()
        run_frames(config, 3, pace=True)
        assert time.perf_counter() - start > 1.5 / IDLE_FPS, "an idle window kept drawing at full rate"
        config.wnd.mouse_position_event_func(600, 300, 1, 1)
        start = time.perf_counter()
        run_frames(config, 6, pace=True)
        assert time.perf_counter() - start < 6 / IDLE_FPS, "input did not wake the window"
    finally:
        close_explorer(config)
