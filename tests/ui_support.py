"""Shared helpers for the window tests (tests/ui/): a private Xvfb
display, a config folder in a temporary directory, the real window with a
given number of frames, and a scripted Widgets for testing panels as
functions. Import the fixtures into a test module with
`from ui_support import xvfb_display  # noqa: F401`."""
from __future__ import annotations

import importlib
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

SCREEN = "1600x1000x24"


def _free_display() -> int | None:
    for number in range(99, 140):
        if not (Path(f"/tmp/.X11-unix/X{number}").exists() or Path(f"/tmp/.X{number}-lock").exists()):
            return number
    return None


@pytest.fixture(scope="module")
def xvfb_display():
    """Start Xvfb on a free display for this module's windows; stop it afterwards.

    The display is handed to child processes only: pyglet binds to the
    display it first sees and dies (XIO fatal error) once that server is gone,
    so a window never opens inside the pytest process itself (see window_test).
    """
    if shutil.which("Xvfb") is None:
        pytest.fail("Xvfb is not installed: ./install.sh --dev installs it")
    number = _free_display()
    if number is None:
        pytest.fail("no free X display number")
    server = subprocess.Popen(["Xvfb", f":{number}", "-nolisten", "tcp", "-screen", "0", SCREEN],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    socket, deadline = Path(f"/tmp/.X11-unix/X{number}"), time.monotonic() + 10
    while not socket.exists() and server.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    if not socket.exists():
        server.kill()
        pytest.fail(f"Xvfb :{number} did not start")
    yield f":{number}"
    server.terminate()
    server.wait(timeout=10)


def window_test(body):
    """Turn `body(tmp: Path)` into a test that runs it in a fresh Python
    process on the module's Xvfb, with XDG_CONFIG_HOME and XDG_PICTURES_DIR
    in `tmp` and the in-window file chooser. The child's assertion traceback
    fails the test; a traceback or ERROR anywhere in its log fails it too."""
    def test(xvfb_display, tmp_path):
        run_in_child(body.__module__, body.__name__, xvfb_display, tmp_path, _folder_of(body.__module__))
    test.__name__, test.__doc__, test.body = body.__name__, body.__doc__, body
    return test


def _folder_of(module: str) -> str | None:
    """The folder of a test module (tests/ui/window/, say): the child imports it by name."""
    file = getattr(sys.modules.get(module), "__file__", None)
    return str(Path(file).resolve().parent) if file else None


def child_env(display: str, tmp: Path, test_folder: str | None = None) -> dict:
    tests = str(Path(__file__).resolve().parent)
    return {**os.environ, "DISPLAY": display, "XDG_CONFIG_HOME": str(tmp / "config"),
            "XDG_PICTURES_DIR": str(tmp / "pictures"), "LIGHTING_EXPLORER_NO_NATIVE_DIALOGS": "1",
            "PYTHONPATH": os.pathsep.join(filter(None, (test_folder, tests, os.environ.get("PYTHONPATH"))))}


def run_in_child(module: str, name: str, display: str, tmp: Path, test_folder: str | None = None,
                 timeout: float = 300) -> str:
    proc = subprocess.run([sys.executable, __file__, module, name, str(tmp)],
                          env=child_env(display, tmp, test_folder), capture_output=True, text=True, timeout=timeout)
    log = proc.stdout + proc.stderr
    (tmp / "child.log").write_text(log)
    if proc.returncode != 0:
        pytest.fail(f"{name} failed in its window process (exit {proc.returncode}):\n{log[-6000:]}")
    bad = [line for line in log.splitlines() if "Traceback" in line or " ERROR " in line]
    assert not bad, f"the window's log has errors:\n{log[-6000:]}"
    return log


def open_explorer(scene_path=None, size=(1280, 720), show_help=False, **overrides):
    """The real window (pyglet, on the current DISPLAY), past two frames; the
    first-start Help window is hidden unless asked for (it covers the view)."""
    from app.ui.window.main import initial_state, open_window, run_frames

    state, saved = initial_state(scene_path, overrides.get("mesh"), overrides.get("material"))
    config = open_window(state.with_(show_help=show_help), saved, size=size)
    run_frames(config, 2, pace=False)
    return config


def close_explorer(config) -> None:
    config.shutdown()
    config.wnd.close()
    config.wnd.destroy()


def frames(config, count: int = 1) -> None:
    from app.ui.window.main import run_frames
    run_frames(config, count, pace=False)
    assert config.ctx.error == "GL_NO_ERROR"


def frames_until(config, done, timeout_s: float = 120.0) -> int:
    """Run frames until `done()` (a mesh loads off the UI thread); how many it took."""
    deadline, count = time.monotonic() + timeout_s, 0
    while not done():
        assert time.monotonic() < deadline, "gave up waiting"
        frames(config, 1)
        count += 1
    return count


def loaded(config) -> int:
    """Frames (at least one: a dropped file is opened in the next) until no mesh is loading."""
    frames(config, 1)
    return 1 + frames_until(config, lambda: config.state.loading is None and not config.host.loading)


def need_xdotool() -> None:
    """Fail (in a window test's child process) where real X input cannot be sent."""
    if shutil.which("xdotool") is None:
        raise AssertionError("xdotool is not installed: ./install.sh --dev installs it")


def x_click(config, rect, frames_after: int = 4) -> None:
    """A real X click (xdotool) at the middle of a widget's recorded rectangle
    (x0, y0, x1, y1, window units), then `frames_after` frames."""
    ox, oy = config.wnd.position
    x0, y0, x1, y1 = rect
    subprocess.run(["xdotool", "mousemove", str(ox + int((x0 + x1) / 2)), str(oy + int((y0 + y1) / 2)),
                    "click", "1"], check=True, env=os.environ)
    frames(config, frames_after)


def left_click(config, x: float, y: float, hold: int = 1, settle: int = 3, run=frames) -> None:
    """Press and release the left button at (x, y), window units, through the
    WindowConfig's callbacks: `run(config, n)` runs the frames between (two to
    see the pointer, `hold` with the button down, `settle` after)."""
    wnd = config.wnd
    wnd.mouse_position_event_func(x, y, 0, 0)
    run(config, 2)
    wnd.mouse_press_event_func(x, y, wnd.mouse.left)
    run(config, hold)
    wnd.mouse_release_event_func(x, y, wnd.mouse.left)
    run(config, settle)


class TextureBook:
    """The imgui renderer's texture registry, as the window's tools use it:
    `textures` holds the registered ones by GL name; forgetting one twice fails."""

    def __init__(self):
        self.textures = {}

    def register_texture(self, texture):
        self.textures[texture.glo] = texture
        return texture.glo

    def forget_texture(self, texture):
        del self.textures[texture.glo]


def screen_after_frame(config, before_ui: bool = False) -> np.ndarray:
    """Run one frame and return the window's pixels (read before the swap):
    after the UI pass, or with `before_ui` after the 3D pass only, before the
    panels and labels are drawn over it."""
    from app.ui.view.screenshot import read_window

    captured = {}
    original = config.gui.render

    def read():
        captured["image"] = read_window(config.ctx, *config.wnd.buffer_size)

    def render_with_read():
        if before_ui:
            read()
        original()
        if not before_ui:
            read()
    config.gui.render = render_with_read
    try:
        frames(config, 1)
    finally:
        config.gui.render = original
    return captured["image"]


class Track:
    """A slider dragged to a place on its track: 0.0 the left end, 1.0 the
    right end. ScriptedWidgets turns it into the value ImGui would give, through
    the slider's range and (logarithmic) mapping; a plain number in `edits` is
    a value typed with ctrl+click, which ImGui takes even outside the range."""

    def __init__(self, at: float):
        self.at = at

    def value(self, lo: float, hi: float, fmt: str, log: bool) -> float:
        t = min(max(self.at, 0.0), 1.0)
        if t in (0.0, 1.0) or not log:
            return lo + t * (hi - lo)
        # ImGui's ScaleValueFromRatioT for a logarithmic slider from lo >= 0: a
        # zero end is moved to 10^-(decimals of fmt) so the log is defined.
        decimals = int(fmt.split(".")[1][0]) if "." in fmt else 3
        epsilon = 0.1 ** decimals
        lo_fudged, hi_fudged = max(lo, epsilon), max(hi, epsilon)
        return lo_fudged * (hi_fudged / lo_fudged) ** t


class ScriptedWidgets:
    """Widgets that play a user's edit: `edits` maps a label to the value the
    widget returns this frame (for a slider, a Track position or a typed value), `clicks` names the buttons (and selectables,
    menu items) pressed; "double:" + a selectable's label is the second click of
    a double click on it (the first is a plain click, a frame before). Everything else returns its input unchanged.
    `seen` lists every label drawn, in order."""

    def __init__(self, edits=None, clicks=()):
        self.edits, self.clicks, self.seen = dict(edits or {}), set(clicks), []
        self.shortcuts = {}  # menu item label -> the shortcut shown beside it
        self.width = 1000.0  # what avail_width reports
        self.selected_items = []  # menu items drawn checked
        self.combos = {}  # combo label -> (the option shown, the options listed)
        self._last_edited = False
        self._double_clicked = False

    def _value(self, label, value):
        self.seen.append(label)
        self._last_edited = label in self.edits
        return self.edits.get(label, value)

    def header(self, label, default_open=True): self.seen.append(label); return True
    def text(self, text, error=False, dim=False): self.seen.append(("text", text, error))
    def line(self, text, error=False, dim=False): self.seen.append(("text", text, error))
    def text_width(self, text): return 7.0 * len(text)  # a monospaced font, 7 units a character
    def avail_width(self): return self.width
    def item_clicked(self): return "clicked" in self.clicks  # plain items (a text) clicked
    def separator(self): pass
    def key_row(self, key, text): self.seen.append(("key", key, text))
    def same_line(self): pass
    def tooltip(self, text): self.seen.append(("tooltip", text))
    def radio(self, label, options, current): return self._value(label, current)
    def combo(self, label, options, current):
        self.combos[label] = (current, list(options))  # what the closed combo shows, and its list
        return self._value(label, current)

    def slider(self, label, value, lo, hi, fmt="%.3f", log=False):
        new = self._value(label, value)
        return new.value(lo, hi, fmt, log) if isinstance(new, Track) else new

    def slider_int(self, label, value, lo, hi):
        new = self._value(label, value)
        return round(new.value(lo, hi, "%.0f", False)) if isinstance(new, Track) else new

    def drag(self, label, value, speed, lo=0.0, hi=0.0, fmt="%.3f"): return self._value(label, value)
    def drag3(self, label, value, speed, fmt="%.3f"): return tuple(self._value(label, value))
    def colour(self, label, rgb, hdr=False): return tuple(self._value(label, rgb))
    def checkbox(self, label, value, enabled=True):
        if not enabled:  # drawn greyed: an edit cannot reach it
            self.seen.append(("disabled", label))
            return value
        return self._value(label, value)
    def input_text(self, label, text): return self._value(label, text)
    def focus_on_appearing(self): self.seen.append("focus on appearing")
    def submitted(self): return "enter" in self.clicks  # Enter in the text field just drawn
    def input_int2(self, label, value): return tuple(self._value(label, value))
    def committed(self): return self._last_edited  # a scripted edit is a whole drag and release
    def active(self): return False
    def button(self, label): self.seen.append(label); return label in self.clicks
    def selectable(self, label, selected):
        self.seen.append(label)
        self._double_clicked = "double:" + label in self.clicks  # the second click of a double click
        return label in self.clicks or self._double_clicked

    def double_clicked(self): return self._double_clicked
    def begin_modal(self, title): self.seen.append(title); return True
    def close_modal(self): pass
    def escape_pressed(self): return "escape" in self.clicks
    def end_modal(self): pass
    def begin_window(self, title): self.seen.append(title); return True, "close:" + title not in self.clicks
    def begin_float(self, title, rect): return self.begin_window(title)
    def end_window(self): pass
    def begin_menu(self, label): self.seen.append(label); return True
    def end_menu(self): pass
    def menu_item(self, label, shortcut="", enabled=True, selected=False):
        if not enabled:  # drawn greyed: a click cannot reach it
            self.seen.append(("disabled", label))
            return False
        self.seen.append(label)
        if selected:
            self.selected_items.append(label)
        self.shortcuts[label] = shortcut
        return label in self.clicks

    def progress(self, fraction, text): self.seen.append(("progress", fraction, text))
    def point_at(self, labels): self.pointed = tuple(labels)
    def begin_list(self, label, rows): return True
    def end_list(self): pass

def window_box(title: str) -> tuple[float, float, float, float]:
    """(x, y, w, h) where ImGui drew the window `title` (window units)."""
    from imgui_bundle import imgui
    found = [w for w in imgui.get_current_context().windows if w.name == title]
    assert found, f"no ImGui window {title!r}"
    return found[0].pos.x, found[0].pos.y, found[0].size.x, found[0].size.y


def scroll_into_view(config, rects: dict, label: str, title: str, margin: float = 4.0) -> tuple:
    """Turn the wheel over the window `title` (a docked tool window is often
    smaller than its contents) until the widget `label`, as `rects` records
    it, lies inside the window; its rect (x0, y0, x1, y1)."""
    for _ in range(60):
        x0, y0, x1, y1 = rects[label]
        wx, wy, ww, wh = window_box(title)
        top, bottom = wy + 2 * margin + 20, wy + wh - margin   # below the title bar or tabs
        if y0 >= top and y1 <= bottom:
            return x0, y0, x1, y1
        # Over the widget, or the window's edge nearest it: the scrolling part that holds it.
        x = min(max((x0 + x1) / 2, wx + margin), wx + ww - margin)
        y = min(max((y0 + y1) / 2, top + margin), bottom - 4 * margin)   # inside the window's padding
        config.wnd.mouse_position_event_func(x, y, 0, 0)
        frames(config, 1)
        config.wnd.mouse_scroll_event_func(0, 1 if y0 < top else -1)
        frames(config, 2)
    raise AssertionError(f"{label} never came into view in {title}: at {rects[label]}, the window at {window_box(title)}")


if __name__ == "__main__":  # the child process of window_test: module, test name, tmp folder
    module_name, test_name, folder = sys.argv[1:4]
    getattr(importlib.import_module(module_name), test_name).body(Path(folder))


def on_x_screen(config) -> np.ndarray:
    """The window as the X server shows it (row 0 at the top): what a user
    sees, not the GL buffer that screen_after_frame reads."""
    from PIL import ImageGrab
    x, y = config.wnd.position
    width, height = config.wnd.buffer_size
    with ImageGrab.grab(xdisplay=os.environ["DISPLAY"]) as screen:
        return np.asarray(screen.convert("RGB").crop((x, y, x + width, y + height)))
