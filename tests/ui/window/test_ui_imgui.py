"""ImGui in a real moderngl-window (pyglet) window on a private Xvfb display.

Checks that the font atlas reaches the GPU through ImGui 1.92's texture
protocol (create, sub-rectangle update, destroy), that the panel's pixels are
ImGui's style colours blended over the clear colour, that mouse events fed
through the WindowConfig callbacks (and real X events from xdotool) move a
slider, and that the GL state the 3D pass set survives the UI pass.
"""

import ctypes
import ctypes.util
import os
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from imgui_bundle import imgui

from app.render.readback import rows_top_first

SIZE = (640, 480)
CLEAR = (0.2, 0.4, 0.6, 1.0)
PANEL_POS, PANEL_SIZE, SLIDER_WIDTH = (40, 40), (300, 150), 200
RED_SQUARE = (280, 150)
PANEL_ALPHA = 0.5  # a translucent panel body shows that blending is on
TOLERANCE = 2  # 8-bit steps: float colours are rounded once when blended into the framebuffer


@pytest.fixture(scope="module")
def xvfb_display():
    """Start Xvfb on the first free display :99..:120, export DISPLAY, stop it afterwards."""
    if shutil.which("Xvfb") is None:
        pytest.fail("Xvfb is not installed: ./install.sh --dev installs it")
    for number in range(99, 121):
        if not (Path(f"/tmp/.X11-unix/X{number}").exists() or Path(f"/tmp/.X{number}-lock").exists()):
            break
    else:
        pytest.fail("no free X display number in :99..:120")
    server = subprocess.Popen(
        ["Xvfb", f":{number}", "-nolisten", "tcp", "-screen", "0", "1024x768x24"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )
    socket = Path(f"/tmp/.X11-unix/X{number}")
    deadline = time.monotonic() + 10
    while not socket.exists() and server.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    if not socket.exists():
        server.kill()
        pytest.fail(f"Xvfb :{number} did not start")
    old_display = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = f":{number}"
    yield f":{number}"
    server.terminate()
    server.wait(timeout=10)
    if old_display is None:
        os.environ.pop("DISPLAY", None)
    else:
        os.environ["DISPLAY"] = old_display


def make_config_class():
    """A WindowConfig showing one ImGui panel with a text and a slider at a fixed place."""
    import moderngl_window

    from app.ui.window.imgui_window import ImguiWindow

    class PanelConfig(moderngl_window.WindowConfig):
        title, window_size, aspect_ratio = "imgui test", SIZE, None
        vsync, resizable, clear_color = False, False, CLEAR

        def __init__(self, **kwargs):
            super().__init__(**kwargs)
            self.gui = ImguiWindow(self.wnd)
            self.value, self.big_text, self.wide_button, self.focused = 0.5, None, False, False
            self.rect_count, self.log_range = 0, None
            self.text_rect = self.slider_rect = self.big_text_rect = None

        def on_render(self, time, frame_time):
            self.gui.new_frame(frame_time)
            imgui.set_next_window_pos(PANEL_POS)
            imgui.set_next_window_size(PANEL_SIZE)
            imgui.set_next_window_bg_alpha(PANEL_ALPHA)
            imgui.begin("Lighting")
            self.focused = imgui.is_window_focused()
            imgui.text("Hello, Phong!")
            self.text_rect = _item_rect()
            imgui.set_next_item_width(SLIDER_WIDTH)
            if self.log_range:  # the Material panel's α slider: 0 to log_range, logarithmic
                _, self.value = imgui.slider_float("shininess", self.value, 0.0, self.log_range, "%.1f",
                                                   imgui.SliderFlags_.logarithmic)
            else:
                _, self.value = imgui.slider_float("shininess", self.value, 0.0, 1.0)
            x0, y0, _, y1 = _item_rect()  # the item rect includes the label: keep the frame
            self.slider_rect = x0, y0, x0 + SLIDER_WIDTH, y1
            if self.big_text:
                imgui.push_font(None, self.big_text[1])
                imgui.text(self.big_text[0])
                self.big_text_rect = _item_rect()
                imgui.pop_font()
            if self.rect_count:
                draw_many_rects(self.rect_count)
            if self.wide_button:
                imgui.button("wide", (4 * PANEL_SIZE[0], 20))  # a filled rect only GL can clip
            imgui.end()
            self.gui.render()

        # The forwarding the application's WindowConfig does.
        def on_mouse_position_event(self, x, y, dx, dy):
            self.gui.on_mouse_position_event(x, y, dx, dy)

        def on_mouse_drag_event(self, x, y, dx, dy):
            self.gui.on_mouse_drag_event(x, y, dx, dy)

        def on_mouse_press_event(self, x, y, button):
            self.gui.on_mouse_press_event(x, y, button)

        def on_mouse_release_event(self, x, y, button):
            self.gui.on_mouse_release_event(x, y, button)

        def on_key_event(self, key, action, modifiers):
            self.gui.on_key_event(key, action, modifiers)

    return PanelConfig


def draw_many_rects(count: int) -> None:
    """``count`` grey 1-pixel rects, then one red 10x10 square at RED_SQUARE."""
    draw_list = imgui.get_window_draw_list()
    grey, red = imgui.get_color_u32((0.5, 0.5, 0.5, 1.0)), imgui.get_color_u32((1.0, 0.0, 0.0, 1.0))
    for i in range(count):
        x, y = PANEL_POS[0] + 10 + i % 200, PANEL_POS[1] + 120 + i // 200 % 10
        draw_list.add_rect_filled((x, y), (x + 1, y + 1), grey)
    x, y = RED_SQUARE
    draw_list.add_rect_filled((x, y), (x + 10, y + 10), red)


def _item_rect():
    lo, hi = imgui.get_item_rect_min(), imgui.get_item_rect_max()
    return int(lo.x), int(lo.y), int(hi.x), int(hi.y)


@pytest.fixture(scope="module")
def app(xvfb_display):
    """The config of an open 640x480 pyglet window, already past a few frames."""
    import moderngl_window

    config = moderngl_window.create_window_config_instance(
        make_config_class(), args=["--window", "pyglet", "--vsync", "false"]
    )
    run_frames(config, 3)
    yield config
    config.gui.release()
    config.wnd.close()
    config.wnd.destroy()


def run_frames(config, count: int) -> np.ndarray:
    """Run ``count`` frames as run_window_config_instance does; return the last one's pixels.

    The back buffer is read before the swap (its content after a swap is
    undefined), as (height, width, 3) uint8 with row 0 at the top.
    """
    for _ in range(count):
        config.wnd.clear(*config.clear_color)
        config.wnd.use()
        config.wnd.render(0.0, 1.0 / 60.0)
        assert config.ctx.error == "GL_NO_ERROR"
        pixels = read_screen(config)
        config.wnd.swap_buffers()
    return pixels


def read_screen(config) -> np.ndarray:
    data = config.ctx.screen.read(viewport=(0, 0, *SIZE), components=3)
    # moderngl 5.13 calls glReadBuffer(GL_COLOR_ATTACHMENT0) even on the default
    # framebuffer, which sets GL_INVALID_OPERATION and then reads GL_BACK anyway:
    # drop that error here so the check after each frame's render stays strict.
    config.ctx.error
    return rows_top_first(data, (SIZE[1], SIZE[0], 3))


def over_clear(colour, alpha=None, under=CLEAR[:3]) -> np.ndarray:
    """A style colour alpha-blended over the clear colour (or ``under``), in 8-bit steps."""
    rgb, alpha = np.array([colour.x, colour.y, colour.z]), colour.w if alpha is None else alpha
    return np.round((rgb * alpha + np.asarray(under) * (1 - alpha)) * 255)


def assert_close(pixel, expected) -> None:
    assert np.abs(pixel.astype(int) - expected).max() <= TOLERANCE, (pixel, expected)


def gl_texture_size(texture_id: int) -> tuple[int, int] | None:
    """The (width, height) of a GL texture by its name, from GL itself; None if it is none."""
    libgl = ctypes.CDLL(ctypes.util.find_library("GL"))
    gl_texture_2d, gl_width, gl_height = 0x0DE1, 0x1000, 0x1001
    if not libgl.glIsTexture(texture_id):
        return None
    width, height = ctypes.c_int(), ctypes.c_int()
    libgl.glBindTexture(gl_texture_2d, texture_id)
    libgl.glGetTexLevelParameteriv(gl_texture_2d, 0, gl_width, ctypes.byref(width))
    libgl.glGetTexLevelParameteriv(gl_texture_2d, 0, gl_height, ctypes.byref(height))
    libgl.glBindTexture(gl_texture_2d, 0)
    return width.value, height.value


def test_font_atlas_created_through_texture_protocol(app):
    textures = list(imgui.get_platform_io().textures)
    assert textures, "ImGui registered no texture"
    for tex in textures:
        assert tex.status == imgui.ImTextureStatus.ok
        assert gl_texture_size(tex.tex_id) == (tex.width, tex.height)  # ImTextureID is the GL name
    assert app.ctx.error == "GL_NO_ERROR"


def test_panel_pixels_and_screenshot(app, tmp_path):
    from PIL import Image

    pixels = run_frames(app, 2)
    Image.fromarray(np.ascontiguousarray(pixels)).save(tmp_path / "imgui_panel.png")
    if os.environ.get("UI_SCREENSHOT_DIR"):
        Image.fromarray(np.ascontiguousarray(pixels)).save(Path(os.environ["UI_SCREENSHOT_DIR"]) / "imgui_panel.png")
    style = imgui.get_style()
    (x0, y0), (w, h) = PANEL_POS, PANEL_SIZE
    clear = np.round(np.array(CLEAR[:3]) * 255)
    outside = np.ones(SIZE[::-1], bool)
    outside[y0 - 1 : y0 + h + 1, x0 - 1 : x0 + w + 1] = False
    assert np.abs(pixels[outside].astype(int) - clear).max() <= TOLERANCE
    title = imgui.Col_.title_bg_active if app.focused else imgui.Col_.title_bg
    assert_close(pixels[y0 + 4, x0 + w // 2], over_clear(style.color_(title)))
    assert_close(pixels[y0 + h - 20, x0 + w // 2], over_clear(style.color_(imgui.Col_.window_bg), PANEL_ALPHA))
    assert_has_glyphs(pixels, app.text_rect)


def assert_has_glyphs(pixels, rect) -> None:
    """White text pixels cover some, but far from all, of the item's rectangle."""
    x0, y0, x1, y1 = rect
    block = pixels[y0:y1, x0:x1].astype(int)
    bright = (block.min(axis=2) > 200).sum()
    assert 30 < bright < 0.5 * block.shape[0] * block.shape[1], bright


def test_mouse_drag_through_window_callbacks_moves_slider(app):
    wnd = app.wnd
    sx0, sy0, sx1, sy1 = app.slider_rect
    y = (sy0 + sy1) // 2
    app.value = 0.5
    wnd.mouse_position_event_func(5, 400, 0, 0)
    run_frames(app, 2)
    assert not app.gui.want_capture_mouse
    wnd.mouse_position_event_func(sx0 + 20, y, 0, 0)
    run_frames(app, 2)
    assert app.gui.want_capture_mouse
    wnd.mouse_press_event_func(sx0 + 20, y, wnd.mouse.left)
    run_frames(app, 2)
    wnd.mouse_drag_event_func(sx1 - 2, y, sx1 - sx0 - 22, 0)
    run_frames(app, 2)
    wnd.mouse_release_event_func(sx1 - 2, y, wnd.mouse.left)
    run_frames(app, 2)
    assert app.value > 0.95, app.value


def test_scripted_track_positions_match_imgui_logarithmic_slider(app):
    """tests/ui_support.Track models ImGui's slider mapping; check it against ImGui's own."""
    from ui_support import Track, left_click

    sx0, sy0, sx1, sy1 = app.slider_rect
    x, y = (sx0 + sx1) // 2, (sy0 + sy1) // 2  # the track's centre: ratio 0.5 whatever the grab size
    app.log_range, app.value = 2048.0, 1.0
    try:
        left_click(app, x, y, hold=2, settle=2, run=run_frames)
        expected = Track(0.5).value(0.0, 2048.0, "%.1f", log=True)
        assert abs(app.value - expected) < 0.05 * expected, (app.value, expected)
    finally:
        app.log_range, app.value = None, 0.5


def test_real_x_mouse_events_move_slider(app):
    if shutil.which("xdotool") is None:
        pytest.fail("xdotool is not installed: ./install.sh --dev installs it")
    wx, wy = app.wnd.position
    sx0, sy0, sx1, sy1 = app.slider_rect
    y = wy + (sy0 + sy1) // 2
    app.value = 0.5
    for step in (
        ["mousemove", str(wx + sx1 - 10), str(y)], ["mousedown", "1"],
        ["mousemove", str(wx + sx0 + 2), str(y)], ["mouseup", "1"],
    ):
        subprocess.run(["xdotool", *step], check=True, env=os.environ)
        run_frames(app, 3)
    assert app.value < 0.05, app.value


def test_key_events_reach_imgui(app):
    keys = app.wnd.keys
    modifiers = type("Mods", (), {"ctrl": False, "shift": False, "alt": False})()
    app.wnd.key_event_func(keys.A, keys.ACTION_PRESS, modifiers)
    run_frames(app, 1)
    assert imgui.is_key_down(imgui.Key.a)
    app.wnd.key_event_func(keys.A, keys.ACTION_RELEASE, modifiers)
    run_frames(app, 1)
    assert not imgui.is_key_down(imgui.Key.a)


def test_new_glyphs_update_and_grow_the_atlas(app, monkeypatch):
    renderer, calls, destroyed = app.gui.renderer, [], []
    for name in ("_create_texture", "_update_texture", "_destroy_texture"):
        original = getattr(renderer, name)
        monkeypatch.setattr(renderer, name, lambda tex, f=original, n=name: (
            calls.append(n), n == "_destroy_texture" and destroyed.append(tex.tex_id), f(tex)))
    app.big_text = ("Gouraud", 30.0)
    pixels = run_frames(app, 3)
    assert "_update_texture" in calls
    assert_has_glyphs(pixels, app.big_text_rect)  # glyphs baked at 30 px reached the GPU
    app.big_text = ("ABCDEFGHIJKLMNOPQRSTUVWXYZ abcdefghijklmnopqrstuvwxyz 0123456789", 90.0)
    run_frames(app, 6)
    assert "_create_texture" in calls and "_destroy_texture" in calls, calls
    app.big_text = None
    run_frames(app, 2)
    assert app.ctx.error == "GL_NO_ERROR"
    textures = list(imgui.get_platform_io().textures)
    live = {tex.tex_id for tex in textures if tex.status == imgui.ImTextureStatus.ok}
    assert live and all(gl_texture_size(tex.tex_id) == (tex.width, tex.height)
                        for tex in textures if tex.tex_id in live)
    # The atlas ImGui replaced was deleted in GL (unless GL reused its name for a live one).
    assert destroyed and all(gl_texture_size(i) is None for i in destroyed if i not in live)


def test_scissor_clips_wide_item_to_panel(app):
    app.wide_button = True
    pixels = run_frames(app, 2)
    app.wide_button = False
    (x0, y0), (w, h) = PANEL_POS, PANEL_SIZE
    inside = pixels[y0 : y0 + h, x0 + w - 30 : x0 + w - 10].astype(int)
    right_of_panel = pixels[y0 : y0 + h, x0 + w + 2 :].astype(int)
    clear = np.round(np.array(CLEAR[:3]) * 255)
    style = imgui.get_style()
    panel = over_clear(style.color_(imgui.Col_.window_bg), PANEL_ALPHA) / 255
    button = over_clear(style.color_(imgui.Col_.button), under=panel)
    assert (np.abs(inside - button).max(axis=2) <= TOLERANCE).any(), "the wide button is not drawn"
    assert np.abs(right_of_panel - clear).max() <= TOLERANCE


def test_draw_list_larger_than_initial_buffers(app):
    app.rect_count = 6000  # 24000 vertices, 36000 indices: past the initial reservation
    pixels = run_frames(app, 2)
    app.rect_count = 0
    # The red square comes after the 24000 vertices in the same draw list: it
    # shows only if the buffers grew to hold them all.
    assert_close(pixels[RED_SQUARE[1] + 5, RED_SQUARE[0] + 5], np.array([255, 0, 0]))
    x, y = PANEL_POS[0] + 10 + 5999 % 200, PANEL_POS[1] + 120 + 5999 // 200 % 10  # the last grey rect
    assert_close(pixels[y, x], np.array([128, 128, 128]))


def test_gl_state_of_3d_pass_survives_ui_pass(app):
    import moderngl

    libgl = ctypes.CDLL(ctypes.util.find_library("GL"))
    gl_depth_test, gl_cull_face, gl_blend, gl_scissor_test, gl_viewport = 0x0B71, 0x0B44, 0x0BE2, 0x0C11, 0x0BA2
    app.wnd.use()
    app.ctx.enable_only(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
    app.ctx.viewport = (10, 20, 300, 200)
    app.gui.new_frame(1.0 / 60.0)
    imgui.begin("Lighting")
    imgui.end()
    app.gui.render()
    assert libgl.glIsEnabled(gl_depth_test) and libgl.glIsEnabled(gl_cull_face)
    assert not libgl.glIsEnabled(gl_blend) and not libgl.glIsEnabled(gl_scissor_test)
    viewport = (ctypes.c_int * 4)()
    libgl.glGetIntegerv(gl_viewport, viewport)
    assert tuple(viewport) == (10, 20, 300, 200)
    assert app.ctx.screen.scissor == (0, 0, *app.ctx.screen.size)
    app.ctx.enable_only(moderngl.NOTHING)
    app.wnd.set_default_viewport()
