"""The Code view and the Shader lab in the real window (pyglet under Xvfb,
each test in its own process, see ui_support.window_test), driven through
the window's own event callbacks: menus clicked at the rectangles ImGui laid
them out at, keys and text typed into the editors, a value dragged.

imgui_test_engine does not fit here: it runs its scripts on a second thread
that needs the GIL while the main thread sits in imgui.new_frame (it only
works inside Hello ImGui / ImmApp, which hand the GIL over; this window is
moderngl-window with its own ImGui bridge). A trial script (a bare ImGui
context, one test clicking one button) hung in new_frame. So these scripts
drive the window's callbacks, as test_ui_window does.

Screenshots are left in the test's tmp folder (code-view.png, lab-*.png)."""
from __future__ import annotations

import time

import numpy as np

from ui_support import (close_explorer, frames, left_click, open_explorer, screen_after_frame,  # noqa: F401
                        scroll_into_view, window_test, xvfb_display)


class Mods:
    def __init__(self, ctrl=False, shift=False, alt=False):
        self.ctrl, self.shift, self.alt = ctrl, shift, alt


def click(config, rect, settle: int = 3) -> None:
    """A left click at the middle of rect (x0, y0, x1, y1), window units."""
    left_click(config, (rect[0] + rect[2]) / 2, (rect[1] + rect[3]) / 2, settle=settle)


def press(config, key_name: str, **mods) -> None:
    keys, wnd = config.wnd.keys, config.wnd
    key = getattr(keys, key_name)
    wnd.key_event_func(key, keys.ACTION_PRESS, Mods(**mods))
    frames(config, 2)
    wnd.key_event_func(key, keys.ACTION_RELEASE, Mods(**mods))
    frames(config, 1)


def type_text(config, text: str) -> None:
    for char in text:
        config.wnd.unicode_char_entered_func(char)
        frames(config, 2)


def menu(config, top: str, item: str) -> None:
    """Open a menu of the menu bar and click one of its items."""
    config.widgets.rects = {}
    frames(config, 1)
    click(config, config.widgets.rects[top], settle=2)
    click(config, config.widgets.rects[item])


def settle_compile(config) -> None:
    """Let the lab's debounce pass and the compile land."""
    from app.ui.state.lab import DEBOUNCE_S
    time.sleep(DEBOUNCE_S + 0.05)
    frames(config, 3)


def view_pixels(config) -> np.ndarray:
    window = screen_after_frame(config, before_ui=True)
    x, y, w, h = config.layout.viewport()
    top = window.shape[0] - y - h
    return window[top:top + h, x:x + w]


def save(image: np.ndarray, path) -> None:
    from PIL import Image
    Image.fromarray(image).save(path)


def no_markers(config):
    from dataclasses import replace
    config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))


def open_lab(config):
    """View > Shader lab, the light's marker hidden; the lab's window."""
    no_markers(config)
    menu(config, "View", "Shader lab")
    return config.code_tools.lab_window


@window_test
def test_code_view_shows_the_frames_program_and_its_values_drag(tmp):
    from app.render.programs import STAGE_OF_SHADING, prelude, stage_source, shader_source
    from app.render.variant import Variant
    from app.scene.model import Light
    from app.ui.code.listing import program_listing

    config = open_explorer(size=(1400, 900))
    try:
        scene = config.state.scene
        spot = Light(type="spot", position=(0.5, 2.0, 2.0), direction=(-0.2, -0.7, -0.7), cutoff_deg=25.0)
        config.state = config.state.with_(scene=scene.with_(lights=(scene.lights[0], spot)))
        menu(config, "View", "Code view")
        assert config.state.code.show
        view = config.code_tools.code_view
        variant = Variant.of(config.state.scene)
        text = view.editor.get_text()
        assert text.rstrip("\n") == program_listing(variant, shader_source("phong")).text
        head = prelude(STAGE_OF_SHADING[variant.shading], variant.defines())
        assert text.split("\n")[:len(head)] == head
        assert stage_source(shader_source("mesh"), head[1].split()[1], variant.defines()).startswith("\n".join(head))
        assert view.editor.has_markers() and view.editor.is_read_only_enabled()

        # Drag α in the uniform table: the scene and the uploaded uniform follow.
        view.widgets.rects = {}
        frames(config, 2)
        # Docked under the view, the window may need the wheel to show the row.
        x0, y0, x1, y1 = scroll_into_view(config, view.widgets.rects, "##u_shininess", "Code view")
        before = config.state.scene.material.shininess
        wnd, y = config.wnd, (y0 + y1) / 2
        wnd.mouse_position_event_func(x0 + 10, y, 0, 0)
        frames(config, 2)
        wnd.mouse_press_event_func(x0 + 10, y, wnd.mouse.left)
        frames(config, 1)
        for step in range(1, 6):
            wnd.mouse_drag_event_func(x0 + 10 + 12 * step, y, 12, 0)
            frames(config, 1)
        wnd.mouse_release_event_func(x0 + 70, y, wnd.mouse.left)
        frames(config, 3)
        after = config.state.scene.material.shininess
        assert after > before + 5.0, (before, after)
        program = config.view.renderer.frame_program(Variant.of(config.state.scene))
        assert np.isclose(program["u_shininess"].value, after, rtol=1e-6)
        values = config.view.renderer.frame_uniforms(config.state.scene, config.layout.viewport())
        assert values["u_shininess"] == after and len(values["u_spot_cos_cutoff"]) == 2

        save(screen_after_frame(config), tmp / "code-view.png")
        # Closing the window (its title bar's x) hides it.
        config.state = config.state.with_(code=config.state.code.with_(show=False))
        frames(config, 2)
    finally:
        close_explorer(config)


@window_test
def test_code_view_matrix_rows_fit(tmp):
    """At 1280x720 each row of u_model_view and u_projection once wrapped onto two lines."""
    from app.ui.code.editor import CODE_FONT_SIZE

    config = open_explorer()   # 1280x720, the first start's size
    try:
        assert tuple(config.wnd.size) == (1280, 720)
        config.state = config.state.with_(code=config.state.code.with_(show=True))
        frames(config, 3)
        view = config.code_tools.code_view
        view.widgets.rects = {}
        frames(config, 2)
        rects = view.widgets.rects
        column_right = rects["##u_shininess"][2] + 1.0   # a drag of width -1 fills the value column but 1 px
        for name, rows in (("u_model_view", 4), ("u_projection", 4), ("u_normal_matrix", 3)):
            x0, y0, x1, y1 = rects[name]
            assert y1 - y0 == rows * CODE_FONT_SIZE, (name, y1 - y0)   # one line per row
            assert x1 <= column_right, (name, x1, column_right)          # and none cut by the column
        save(screen_after_frame(config), tmp / "code-view-1280x720.png")
    finally:
        close_explorer(config)


NAN_EDIT = ("    float zero = sum.r - sum.r;\n"
            "    return vec3(zero / zero);")
LINK_EDIT = "float missing_helper(float x);\n"


def edit_to(config, lab_window, text: str):
    """Replace the editor's text with `text` as a user pastes it; the lab's state once compiled."""
    click(config, lab_window.editor_rect)
    paste(config, text)
    settle_compile(config)
    return config.state.lab


def paste(config, text: str) -> None:
    """Select everything in the focused editor and paste `text` over it (Ctrl+A, Ctrl+V)."""
    from imgui_bundle import imgui
    imgui.set_clipboard_text(text)
    press(config, "A", ctrl=True)
    press(config, "V", ctrl=True)


@window_test
def test_lab_survives_bad_edits(tmp):
    """Shader lab survives bad edits and the last good program draws."""
    from app.render.lab import NAN_COLOUR
    from app.render.lab_loops import LOOP_STOPPED_COLOUR
    from app.ui.state.lab import drawing_text, exact_lighting

    config = open_explorer()
    try:
        lab_window = open_lab(config)
        assert config.state.lab.show
        assert lab_window.editor.get_text().rstrip("\n") == exact_lighting().rstrip("\n")
        exact = view_pixels(config)
        background = exact[0, 0]
        covered = (exact != background).any(axis=2)
        assert covered.mean() > 0.05
        assert config.state.lab.error is not None and config.state.lab.error.max_level == 0

        # A syntax error typed at the end: its message at its line, the view unchanged,
        # and the "1" typed into the editor is text, not the flat-shading key.
        click(config, lab_window.editor_rect)
        press(config, "END", ctrl=True)
        config.wnd.key_event_func(config.wnd.keys.NUMBER_1, config.wnd.keys.ACTION_PRESS, Mods())
        type_text(config, "1x")
        config.wnd.key_event_func(config.wnd.keys.NUMBER_1, config.wnd.keys.ACTION_RELEASE, Mods())
        settle_compile(config)
        assert config.state.scene.shading == "phong", "a key typed into the editor reached the view"
        lab = config.state.lab
        errors = [m for m in lab.messages if m.error]
        assert errors and lab.failed, lab.messages
        last_line = lab_window.editor.get_line_count()
        assert errors[0].line in (last_line - 1, last_line), (errors[0], last_line)
        assert lab_window.editor.has_markers()
        assert drawing_text(lab) is None           # nothing good yet: the exact function draws
        assert np.array_equal(view_pixels(config), exact)
        save(screen_after_frame(config), tmp / "lab-syntax-error.png")

        # A function that returns NaN: it compiles and draws, and the guard paints it NAN_COLOUR.
        nan_text = exact_lighting().replace("    return clamp(sum, 0.0, 1.0);\n}", NAN_EDIT + "\n}", 1)
        assert nan_text != exact_lighting()
        lab = edit_to(config, lab_window, nan_text)
        assert not lab.failed, lab.messages
        assert drawing_text(lab) is not None and "zero / zero" in drawing_text(lab)
        shown = view_pixels(config)
        magenta = np.array([round(255 * c) for c in NAN_COLOUR])
        assert (shown[covered] == magenta).all(axis=1).mean() > 0.99
        assert lab.error.max_level > 100
        save(screen_after_frame(config), tmp / "lab-nan.png")

        # A link error (a helper declared, called, never defined): no line, and the
        # last good program (the NaN one) keeps drawing.
        link_text = nan_text.replace("float pow0(float x, float a) {",
                                     LINK_EDIT + "float pow0(float x, float a) {\n"
                                     "    if (x > 2.0) return missing_helper(x);", 1)
        lab = edit_to(config, lab_window, link_text)
        assert lab.failed and any("missing_helper" in m.text and m.line is None for m in lab.messages), lab.messages
        assert "zero / zero" in drawing_text(lab)
        assert np.array_equal(view_pixels(config), shown)

        # A loop whose exit never comes: stopped after LOOP_LIMIT turns in each
        # call, shown cyan, and the window goes on (llvmpipe alone: seconds a frame).
        spin_text = exact_lighting().replace(
            "    return clamp(sum, 0.0, 1.0);\n}",
            "    for (float x = 0.0; x >= 0.0; x += 1.0) sum.r += 1e-9;\n    return clamp(sum, 0.0, 1.0);\n}", 1)
        assert spin_text != exact_lighting()
        lab = edit_to(config, lab_window, spin_text)
        assert not lab.failed, lab.messages
        cyan = np.array([round(255 * c) for c in LOOP_STOPPED_COLOUR])
        assert (view_pixels(config)[covered] == cyan).all(axis=1).mean() > 0.99

        # Reset puts the exact function back and the exact picture with it.
        lab_window.widgets.rects = {}
        frames(config, 1)
        click(config, lab_window.widgets.rects["Reset to exact"])
        settle_compile(config)
        assert config.state.lab.text == exact_lighting() and not config.state.lab.messages
        assert lab_window.editor.get_text().rstrip("\n") == exact_lighting().rstrip("\n")
        assert np.array_equal(view_pixels(config), exact)
    finally:
        close_explorer(config)


@window_test
def test_shader_lab_saves_and_loads_glsl_files(tmp):
    from app.ui.lab.files import LOAD_LIGHTING, SAVE_LIGHTING
    from app.ui.state.lab import exact_lighting

    config = open_explorer()
    try:
        lab_window = open_lab(config)
        exact = view_pixels(config)
        lab_window.widgets.rects = {}
        frames(config, 1)
        click(config, lab_window.widgets.rects["Save .glsl..."])
        assert config.state.dialog is not None and config.state.dialog.purpose == SAVE_LIGHTING
        assert config.state.dialog.extensions == (".glsl",)
        config.state = config.state.with_(dialog=None)

        half = exact_lighting().replace("return clamp(sum, 0.0, 1.0);", "return clamp(0.5 * sum, 0.0, 1.0);", 1)
        (tmp / "half.glsl").write_text(half)
        (tmp / "binary.glsl").write_bytes(b"\x89PNG\r\n\x1a\n\xff\xff")
        config.state = config.state.ask(LOAD_LIGHTING, str(tmp / "binary.glsl"))
        frames(config, 2)
        assert config.state.status.error and "binary.glsl" in config.state.status.text
        assert lab_window.editor.get_text().rstrip("\n") == exact_lighting().rstrip("\n")

        config.state = config.state.ask(LOAD_LIGHTING, str(tmp / "half.glsl"))
        frames(config, 2)
        settle_compile(config)
        assert lab_window.editor.get_text().rstrip("\n") == half.rstrip("\n")
        darker = view_pixels(config)
        assert darker.astype(int).sum() < exact.astype(int).sum()
        assert config.state.lab.error.max_level > 10
        # The code view lists the program that draws: now the lab's.
        config.state = config.state.with_(code=config.state.code.with_(show=True))
        frames(config, 2)
        listed = config.code_tools.code_view.editor.get_text().rstrip("\n")
        assert listed.endswith(half.rstrip("\n")) and "0.5 * sum" in listed

        config.state = config.state.ask(SAVE_LIGHTING, str(tmp / "mine"))
        frames(config, 2)
        assert (tmp / "mine.glsl").read_text() == config.state.lab.text
        assert "0.5 * sum" in (tmp / "mine.glsl").read_text()
        save(screen_after_frame(config), tmp / "lab-loaded.png")
    finally:
        close_explorer(config)
