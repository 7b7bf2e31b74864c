"""Starting the window: `lighting-explorer [SCENE] [--mesh M] [--material P]`.

With no scene the last session is restored (or the default scene on a first
start); the command-line flags apply on top. The frame loop is our own (not
run_window_config's) so the session is saved however the loop ends and tests
can run a given number of frames.
"""
from __future__ import annotations

import logging
import os
import signal
import sys
import time

from app.overrides import apply_overrides
from app.render.context import ContextError
from app.render.current import release_headless_current
from app.scene.model import Scene
from app.ui.lab.kept import kept_text, read_kept, restored, write_kept
from app.ui.state.lab import LabState
from app.ui.state.actions import with_presets
from app.ui.files.layout_ini import read_layout, write_layout
from app.ui.files.paths import lab_text_path, layout_path, session_path, settings_path
from app.ui.files.session import Autosaver, load_session
from app.ui.files.settings import load_settings_reporting, save_settings
from app.ui.state.keys import key_of
from app.ui.state.ui_state import Status, UiState

log = logging.getLogger(__name__)
FRAME_BUDGET_S = 1.0 / 60.0  # without working vsync (Xvfb, llvmpipe) idle frames would spin a core
IDLE_FPS = 4.0  # enough for ImGui's text cursor to blink
# A first start shows the teapot, not a help window over it; the status line says where help is.
FIRST_HINT = f"{key_of('help')}: keys and mouse (left drag orbits, wheel zooms, Ctrl+drag moves the light)"


def initial_state(scene_path: str | None, mesh: str | None, material: str | None) -> tuple[UiState, Scene | None]:
    """(the starting state, the scene the session file holds). A bad scene
    named on the command line raises SceneError (the CLI exits 2); a bad
    session file is set aside and reported in the window."""
    from app.api import load_scene

    saved, message = load_session(session_path())
    scene = load_scene(scene_path) if scene_path else (saved or Scene())
    scene = apply_overrides(scene, mesh=mesh, material=material)
    lab_text, lab_message = read_kept(lab_text_path())
    settings, settings_message = load_settings_reporting(settings_path())
    own_file = scene_path and scene_path.lower().endswith(".json")
    problems = [m for m in (message, lab_message, settings_message) if m]
    status = Status(FIRST_HINT if saved is None and not problems else "")  # a problem says more than the hint
    state = UiState(scene=scene, saved_scene=scene, settings=settings,
                    scene_path=os.path.abspath(scene_path) if own_file else None, status=status,
                    messages=(status,) if status.text else (), lab=restored(LabState(), lab_text))
    for problem in problems:
        state = state.report_startup(problem)
    return with_presets(state, at_start=True), saved


def window_class(startup):
    """An ExplorerWindow subclass carrying `startup` (moderngl-window makes the instance)."""
    from app.ui.window.app import ExplorerWindow
    return type("LightingExplorer", (ExplorerWindow,), {"startup": startup})


DEFAULT_SIZE = (1280, 720)


def on_a_screen(wnd, position) -> bool:
    """Whether a window's top left corner at `position` is on the display (a
    screen that has gone away would hide the window)."""
    native = getattr(wnd, "_window", None)
    screen = getattr(native, "screen", None)
    if screen is None:
        return False
    x, y = position
    return screen.x <= x < screen.x + screen.width - 50 and screen.y <= y < screen.y + screen.height - 50


def needs_a_display(platform: str = sys.platform) -> bool:
    """Windows and macOS always have a desktop to open on; X11 systems need DISPLAY."""
    return platform not in ("win32", "darwin")


MOD_COMMAND = 1 << 6  # pyglet.window.key.MOD_COMMAND (macOS's Cmd)


def command_as_ctrl(wnd) -> None:
    """macOS: Cmd counts as Ctrl, so Cmd+O opens (keys.py shows Cmd there).
    moderngl-window's pyglet backend keeps only shift, ctrl and alt of
    pyglet's modifiers; its one modifier hook is wrapped to keep Cmd too."""
    handle = wnd._handle_modifiers

    def with_command(mods: int) -> None:
        handle(mods)
        if mods & MOD_COMMAND:
            wnd._modifiers.ctrl = True
    wnd._handle_modifiers = with_command


def open_window(state: UiState, saved: Scene | None, size=None, visible: bool = True):
    """Create the window (pyglet backend) and its config instance, at the
    given size or the one it had when it last closed, where it was then."""
    if needs_a_display() and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise ContextError("no display to open a window on (DISPLAY is not set); "
                           "use `lighting-explorer render` without one")
    import pyglet
    # pyglet would make a hidden 1x1 window with a GL context of its own to
    # share objects with: never used here, and about a tenth of the start-up.
    pyglet.options["shadow_window"] = False
    import moderngl_window

    from app.ui.window.app import Startup

    settings = state.settings
    layout_text, problem = read_layout(layout_path())
    if problem:
        state = state.report_startup(problem)
    startup = Startup(state, Autosaver(session_path(), saved=saved, backup=True),
                      Autosaver(settings_path(), write=save_settings, saved=settings),
                      Autosaver(lab_text_path(), write=write_kept, saved=kept_text(state.lab)),
                      Autosaver(layout_path(), write=write_layout, saved=layout_text), layout_text)
    cls = window_class(startup)
    cls.window_size, cls.visible = tuple(size or settings.window_size or DEFAULT_SIZE), visible
    release_headless_current()  # a window's GLX context cannot become current over an EGL one
    config = moderngl_window.create_window_config_instance(
        cls, args=["--window", "pyglet", "--vsync", "true"])
    if sys.platform == "darwin":
        command_as_ctrl(config.wnd)
    if size is None and settings.window_position and on_a_screen(config.wnd, settings.window_position):
        config.wnd.position = settings.window_position
    return config


def dispatch_events(wnd) -> bool:
    """Let pyglet deliver pending input without drawing; False if it cannot."""
    native = getattr(wnd, "_window", None)  # moderngl-window has no public poll
    if native is None or not hasattr(native, "dispatch_events"):
        return False
    native.dispatch_events()
    return True


def _work_counts(view) -> tuple[int, int, int]:
    """(3D view draws, program compiles, mesh uploads) so far."""
    renderer = view.renderer
    return view.redraw_count, renderer.programs.compile_count, renderer.upload_count


def run_frames(config, frames: int | None = None, pace: bool = True) -> None:
    """Run the frame loop until the window closes (or `frames` frames).

    With `pace`, frames are at most 60 a second, and an idle window (no input
    or change for a second) draws only IDLE_FPS frames a second while still
    taking events at once: the last picture stays on screen meanwhile.
    """
    wnd, count, last = config.wnd, 0, time.perf_counter()
    while not wnd.is_closing and (frames is None or count < frames):
        now = time.perf_counter()
        if pace and config.idle(now) and now - last < 1.0 / IDLE_FPS and dispatch_events(wnd):
            time.sleep(0.01)
            continue
        # No whole-window clear: the 3D pass clears its viewport and the
        # opaque menu bar, panel column and status line cover the rest (a
        # 1280x720 clear costs 2.5 ms under llvmpipe, a quarter of a frame).
        wnd.use()
        before = _work_counts(config.view)
        wnd.render(now, now - last)
        config.present()  # a swap, or under software GL a copy that keeps the buffer
        drawn, compiled, uploaded = (b != a for a, b in zip(before, _work_counts(config.view)))
        # A frame that compiled a program or uploaded a mesh times that, not drawing.
        config.frame_clock.add(time.perf_counter() - now,
                               (drawn or not config.view.cached) and not (compiled or uploaded))
        count, last = count + 1, now
        spare = FRAME_BUDGET_S - (time.perf_counter() - now)
        if pace and spare > 0:
            time.sleep(spare)


def run_window(scene_path: str | None = None, *, mesh: str | None = None,
               material: str | None = None) -> int:
    """The GUI entry point of app.cli; returns the exit status."""
    state, saved = initial_state(scene_path, mesh, material)
    config = open_window(state, saved)
    # A desktop session ending (SIGTERM) closes the window like its close
    # button, so the loop ends and the session is saved.
    # Only a flag here: closing the pyglet window inside the handler would
    # pull it from under the frame being drawn.
    previous = signal.signal(signal.SIGTERM, lambda *_: setattr(config.wnd, "is_closing", True))
    try:
        run_frames(config)
    finally:
        signal.signal(signal.SIGTERM, previous)
        config.shutdown()
        config.wnd.close()
        config.wnd.destroy()
    return 0
