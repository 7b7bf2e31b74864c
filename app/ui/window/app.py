"""The Lighting Explorer window: a moderngl-window WindowConfig drawing the
scene with the shared Renderer, the ImGui panels beside it, and routing
input to the camera only when ImGui does not want it."""
from __future__ import annotations

import os
import time
from dataclasses import dataclass, replace

import moderngl_window
from imgui_bundle import imgui

from app.ui.state.actions import apply_mesh_change, describe, run_requests, use_mesh
from app.ui.state.session_mesh import standing_in
from app.ui.analysis.input import AnalysisGesture
from app.ui.analysis.draw import AnalysisView
from app.ui.window.code_tools import CodeTools
from app.ui.state.commands import run_command
from app.ui.sweep.controller import SweepController
from app.ui.world.controller import WorldController, settled_light
from app.ui.lobe.controller import LobeController
from app.ui.figures.controller import FiguresController
from app.ui.window import features  # noqa: F401  (registers every feature before the first frame)
from app.ui.window.compose import bar_heights, draw_ui
from app.ui.window.frame_clock import FrameClock
from app.ui.files.layout_ini import set_aside_message
from app.ui.files.opened import USER_ERRORS
from app.ui.window.host import WindowHost
from app.ui.window.imgui_window import ImguiWindow
from app.ui.view.input import MouseDrag, scroll
from app.ui.docking import dock_area
from app.ui.layout import Layout
from app.ui.plots import ImguiAnalysisWidgets, PlotContext
from app.ui.files.session import Autosaver
from app.ui.state.keys import key_command
from app.ui.state.history import recorded
from app.ui.state.ui_state import OPEN, FrameStats, UiState
from app.ui.window.style import apply_style
from app.ui.window.ui_layer import UiLayer
from app.ui.window.partial_redraw import PartialRedraw
from app.ui.window.persistence import Persistence
from app.ui.window.present import CopyPresenter
from app.ui.window.still_panels import StillPanels, panels_read_camera
from app.ui.state.analysis import SINGLE
from app.ui.view.draw import View3D, view_key
from app.ui.window.level_builder import LevelBuilder

CLEAR_COLOUR = (0.16, 0.16, 0.17)
IDLE_AFTER_S = 1.0  # no input and no change for this long: the window may draw less often
# The frame time shown changes at most this often: readable, and between
# changes the panels stay byte for byte the same, so their cached picture is
# shown instead of rasterising them again every frame.
STATS_EVERY_S = 0.5
CAMERA_DRAGS = ("orbit", "pan")   # MouseDrag modes that move only the camera


def level_of_detail(view: View3D) -> tuple[int, float] | None:
    """(triangles, bound in 8-bit levels) of the level of detail the view's
    last frame drew, None for the full mesh (FrameStats.level)."""
    choice = view.last_choice
    if choice is None or choice.level is None:
        return None
    return choice.triangles, round(choice.bound, 1)


def moved(shown: FrameStats, measured: FrameStats, by: float = 0.25) -> bool:
    """A number the status line shows appeared, or changed by more than `by`
    (shown at once; smaller changes wait for STATS_EVERY_S)."""
    pairs = [(shown.wall_ms, measured.wall_ms)] if measured.partial else \
        [(shown.scene_ms, measured.scene_ms), (shown.ui_ms, measured.ui_ms)]
    for old, new in pairs:
        if (old is None) != (new is None) or (old is not None and abs(new - old) > by * max(old, 1.0)):
            return True
    return False


def window_title(scene_path: str | None, unsaved: bool = False) -> str:
    """The scene file's name, marked with * while the scene has unsaved changes."""
    mark = "*" if unsaved else ""
    return f"{mark}{os.path.basename(scene_path)} - Lighting Explorer" if scene_path else f"{mark}Lighting Explorer"


@dataclass
class Startup:
    """What the window starts with (built by app.ui.window.main before it opens)."""
    state: UiState
    session: Autosaver
    settings: Autosaver
    lab: Autosaver   # the shader lab's text (app.ui.lab.kept)
    layout: Autosaver | None = None   # ImGui's ini: the tool windows' places (app.ui.files.layout_ini)
    layout_text: str | None = None    # as read at start; None: the default layout


class ExplorerWindow(moderngl_window.WindowConfig):
    title = "Lighting Explorer"
    window_size = (1280, 720)
    aspect_ratio = None          # the default 16/9 would letterbox the viewport
    resizable = True
    vsync = True
    gl_version = (3, 3)
    clear_color = (*CLEAR_COLOUR, 1.0)
    startup: Startup             # set on a subclass by app.ui.window.main.window_class

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.gui = self._imgui_window()
        self.still = StillPanels()  # frames of a camera drag that leave ImGui out
        self.frame_clock = FrameClock()  # fed by app.ui.window.main.run_frames, around render and swap
        self.plot_context = PlotContext()
        apply_style()
        self.view = View3D(self.ctx, CLEAR_COLOUR)
        # Levels of detail for drags, built in a worker process when first wanted.
        self.levels = LevelBuilder()
        self.view.renderer.levels_wanted = self.levels.want
        self.presenter = None  # app.ui.window.present.CopyPresenter, under software GL
        if self.view.cached:
            self.gui.layer = UiLayer(self.gui.renderer, self.view.blitter, CLEAR_COLOUR, self.view.window_order)
            self.presenter = CopyPresenter.for_window(self.wnd) if self.view.software else None
        self._stats_at = None
        self._frames_finished = 0
        self.analysis = AnalysisView(self.view, background=True)
        self.code_tools = CodeTools(self.view, self.gui.renderer)  # code view and shader lab
        self.gesture = AnalysisGesture()
        self.host = WindowHost(self.view, lambda: self.layout.viewport())
        self.drag = MouseDrag()
        self.widgets = ImguiAnalysisWidgets()
        self.sweeps = SweepController(self.ctx, self.gui.renderer)
        self.world = WorldController(self.view, self.gui.renderer)
        self.lobes = LobeController(self.view, self.gui.renderer)
        self.figures = FiguresController(self.view, self.gui.renderer)
        self.pointer = (0.0, 0.0)
        self.redraw = PartialRedraw()  # which boxes a frame without ImGui writes (software GL)
        self._pending_press = None  # (button, ctrl, shift) of a press the gizmo may take, decided next frame
        self.persistence = Persistence(self.startup.session, self.startup.settings, self.startup.lab,
                                       self.startup.layout)
        self.layout = self._layout(self.startup.state.settings.side_width)
        self.state = self._with_mesh(self.startup.state)
        self.last_activity = time.perf_counter()
        self.wnd.title = window_title(self.state.scene_path, self.state.unsaved)
        self.wnd.exit_key = None  # moderngl-window quits on Escape; here Escape cancels (a dialog, an edit, a load)
        native = getattr(self.wnd, "_window", None)  # pyglet's: its close button asks first
        if native is not None:
            native.push_handlers(on_close=self._close_requested)

    def _imgui_window(self) -> ImguiWindow:
        """The ImGui bridge, starting from the saved layout; one ImGui will
        not take is set aside (app.ui.files.layout_ini) and the default built."""
        gui = ImguiWindow(self.wnd, ini_text=self.startup.layout_text)
        if gui.ini_problem is not None and self.startup.layout is not None:
            problem = set_aside_message(self.startup.layout.path, gui.ini_problem)
            self.startup.state = self.startup.state.report_startup(problem)
            self.startup.layout.saved = None
        return gui

    def _close_requested(self) -> bool:
        """The window's close button: quit as File > Quit does (asking first if needed)."""
        self._active()
        self.state = run_command(self.state.with_(dialog=None), "quit")  # one question at a time
        return True  # handled: pyglet's own handler would close at once

    def idle(self, now: float) -> bool:
        """Nothing to show that the last frame did not (app.ui.window.main paces by it)."""
        # A mesh loading is not busy: 4 frames a second show its progress and
        # leave the cores (llvmpipe draws on them too) to the loader.
        busy = self.host.native is not None or self.host.pending_capture is not None
        return not busy and now - self.last_activity > IDLE_AFTER_S

    def _active(self) -> None:
        self.last_activity = time.perf_counter()

    def _input(self) -> None:
        """An event ImGui must take in: the window is active, and the next
        frame builds the panels (StillPanels)."""
        self._active()
        self.still.input()

    def _with_mesh(self, state: UiState) -> UiState:
        """The starting mesh: a built-in at once; a file is read off the UI
        thread (cancellable like any load) with the teapot shown meanwhile,
        and a missing or bad one leaves the teapot shown while the session
        keeps naming it (app.ui.state.session_mesh)."""
        spec = state.scene.mesh
        if spec.source.startswith("builtin:"):
            try:
                return state.with_(mesh=self.host.mesh_info(spec))
            except USER_ERRORS as exc:
                state = state.report(f"{describe(exc)}; showing the teapot instead", True)
        state = standing_in(state, spec)
        state = state.with_(mesh=self.host.mesh_info(state.scene.mesh))
        if spec.source.startswith("builtin:"):
            return state
        try:
            return use_mesh(state, spec, self.host, f"Mesh: {spec.source}")
        except USER_ERRORS as exc:
            return state.report(f"{describe(exc)}; showing the teapot instead", True)

    def _layout(self, side_width: float) -> Layout:
        width, height = self.wnd.size
        buffer_width, buffer_height = self.wnd.buffer_size
        menu, status = bar_heights()
        return Layout(width, height, menu, status, (buffer_width / width, buffer_height / height), side_width)

    # -- one frame ------------------------------------------------------------

    def on_render(self, time_s: float, frame_time: float) -> None:
        self.view.max_error = self._drag_max_error()
        self.redraw.view_only = self._panels_may_wait()
        if self.redraw.view_only:
            self._view_only_frame(frame_time)
            return
        self.still.building()
        self.gui.new_frame(frame_time)
        self.layout = dock_area(self._layout(self.state.settings.side_width))  # the view: the central node
        self.widgets.area, self.widgets.view_rect = self.layout.float_area, self.layout.view_rect
        self.widgets.hide_tooltips = self.host.pending_capture is not None  # not in a whole-window shot
        before = self.state = self.host.poll_loading(self.state)
        state = draw_ui(before, self.layout, self.widgets)
        state = self.sweeps.frame(state, self.layout)
        state = self.world.frame(state, self.layout)
        state = self.lobes.frame(state, self.layout)
        state = self.figures.frame(state, self.layout)
        self._decide_pending_press()
        state = self.code_tools.draw(state, self.layout)
        state = apply_mesh_change(before, state, self.host)
        state = run_requests(self.host.poll_dialogs(state), self.host)
        if (state.scene, state.settings, state.dialog, state.confirm) != \
                (before.scene, before.settings, before.dialog, before.confirm):
            self._active()
        title = window_title(state.scene_path, state.unsaved)  # keys change the state between frames too
        if title != self.wnd.title:
            self.wnd.title = title
        if state.quit:
            self.wnd.is_closing = True
        self.state = self._record_step(state)
        self._draw_scene()
        self._capture(before_ui=True)
        with self.view.timer.span("ui"):
            self.gui.render()
        if self.gui.layer is not None:
            if self.presenter is not None:  # only a kept buffer lets a frame leave ImGui out
                self.still.built(before, self.state, self.gui.layer.unchanged)
            if self.gui.layer.over_view:
                self.redraw.window_holds_anything()  # the window's view holds ImGui's pixels too
        self._finish_frame()

    def _drag_max_error(self) -> float:
        """While the camera or a light is dragged, the View panel's setting; else exact."""
        settings = self.state.settings
        if self.drag.mode is None or settings.exact_while_dragging:
            return 0.0
        return settings.drag_max_error

    def _record_step(self, state: UiState) -> UiState:
        """The scene as an undo step, once no drag or load is under way (a whole
        drag is one step: it is recorded at the release)."""
        dragging = (imgui.is_any_item_active() or self.drag.mode is not None or self.gesture.mode is not None
                    or any(self.world.widgets.gizmo_using.values()) or self.host.loading)
        return state if dragging else state.with_(history=recorded(state.history, state.scene, time.monotonic()))

    def _panels_may_wait(self) -> bool:
        """This frame's panels would be the last frame's (app.ui.window.still_panels):
        only under a kept window buffer, with nothing going on that changes them by itself."""
        # Only while the camera is dragged: ImGui shows no hover then, where a
        # pointer at rest over a panel would wait for its tooltip's frames.
        if self.drag.mode not in CAMERA_DRAGS or self.gui.io.want_text_input:
            return False
        if self.presenter is None or not self.gui.screen_kept or not self._frames_finished:
            return False
        busy = (self.host.native is not None or self.host.loading or self.host.pending_capture is not None
                or self.sweeps.run is not None or self._pending_press is not None
                or self.gesture.mode is not None)
        return self.still.may_skip(self.state, busy) and self.gui.only_pointer_moves_queued()

    def _view_only_frame(self, frame_time: float) -> None:
        """The 3D view drawn again, the panels left as the kept buffer holds them."""
        self.gui.leave_out(frame_time)
        self._draw_scene()
        self.gui.render()  # draws nothing: kept for callers that wrap it (tests read the frame there)
        self._finish_frame()

    def _draw_scene(self) -> None:
        try:
            # The first frame is drawn straight into the window: on screen
            # sooner, without first compiling the copies the caches need.
            if self.view.cached and self._frames_finished:
                self._present_scene()
            else:
                self.state = self.analysis.draw(self.state, self.wnd.fbo, self.layout)
                self.redraw.window_holds_anything()
        except USER_ERRORS as exc:  # e.g. the mesh file vanished while dropped from the GPU
            lost = self.state.scene.mesh
            self.state = standing_in(self.state, lost)
            self.state = self.state.with_(mesh=self.host.mesh_info(self.state.scene.mesh))
            self.state = self.state.report(f"{describe(exc)}; showing the teapot instead", True)

    def _view_key(self, state: UiState, viewport) -> tuple:
        # While the error view shows the scene in place of a reference still
        # being built, the picture is drawn again once the build is done.
        return view_key(state, self.view.renderer, viewport, self.analysis.awaiting_reference())

    def _update_picture(self, state: UiState, key) -> bool:
        """The view's picture of `state`, drawn again only when `key` changed;
        self.state takes what drawing adds (the error view's numbers)."""
        viewport = self.layout.viewport()
        # Compare and error panes share one target: MSAA is the single view's.
        samples = state.settings.msaa_samples if state.analysis.view_mode == SINGLE else 0

        def draw(framebuffer) -> None:
            nonlocal state
            state = self.analysis.draw(state, framebuffer, self.layout, viewport[:2], view_target=True)
        drawn = self.view.update(key, viewport[2:], samples, draw)
        self.state = state
        return drawn

    def _present_scene(self) -> None:
        """The view's picture, drawn again only when what it shows changed."""
        viewport = self.layout.viewport()
        drawn = self._update_picture(self.state, self._view_key(self.state, viewport))
        if drawn:
            # The probe, the panes and the gizmo draw more than scene_box holds.
            self.redraw.picture_drawn(None if panels_read_camera(self.state) else self.view.last_scene_box())
        if self.redraw.must_show(drawn, self.gui.screen_kept, self.gui.layer.over_view):
            self.view.show(self.wnd.fbo, viewport, self.redraw.damage)
            self.redraw.shown()
        self.gui.view_viewport = viewport

    def present(self) -> None:
        """Put the frame on screen (run_frames calls this instead of a swap)."""
        if self.presenter is None:
            self.wnd.swap_buffers()
            return
        # A frame that drew only the view shows only what it wrote of the view.
        box = self.redraw.shown_box(self.layout.viewport()) if self.redraw.view_only else None
        self.presenter.present(self.wnd.buffer_size, box)
        self.gui.screen_kept = True

    def _capture(self, before_ui: bool) -> None:
        """Write a pending screenshot read from the window, when due."""
        try:
            path = self.host.finish_capture(self.wnd.buffer_size, before_ui)
            if path:
                self.state = self.state.report(f"Screenshot: {path}")
        except OSError as exc:
            self.state = self.state.report(describe(exc), True)

    def _finish_frame(self) -> None:
        self._capture(before_ui=False)
        self.view.timer.end_frame()
        self._update_stats(time.monotonic())
        if self._frames_finished:  # the first frame saves nothing: it goes on screen first
            self._persist(time.monotonic())
        self._frames_finished += 1

    def _update_stats(self, now: float) -> None:
        timer = self.view.timer
        stats = FrameStats(timer.ms("scene"), timer.ms("ui"), self.view.software, self.frame_clock.ms(),
                           level_of_detail(self.view))
        if self._stats_at is None or now - self._stats_at >= STATS_EVERY_S or moved(self.state.stats, stats) \
                or stats.level != self.state.stats.level:
            self.state, self._stats_at = self.state.with_(stats=stats), now

    def _persist(self, now: float | None = None) -> None:
        """Autosave the scene, the settings and the lab's text when changed
        (every few seconds; now=None: at once)."""
        self.state = self.persistence.save(self.state, now, self.gui.layout_text(now=now is None))

    def shutdown(self) -> None:
        """Save the session and settings (with the window's size and place), release GL objects."""
        self.state = Persistence.window_placed(self.state, self.wnd.size, self.wnd.position)
        self._persist(None)
        self.host.cancel_loading()
        self.sweeps.release()
        self.world.release()
        self.lobes.release()
        self.figures.release()
        self.analysis.release()
        self.code_tools.release()
        self.view.release()
        self.levels.close()
        self.plot_context.release()
        self.gui.release()

    # -- events ---------------------------------------------------------------

    def _modal_open(self) -> bool:
        return self.state.dialog is not None or self.state.confirm is not None

    def _decide_pending_press(self) -> None:
        """A press in the view while the gizmo is drawn there orbits unless the
        gizmo took it. Decided in the first frame whose ImGui has taken the
        press in (ImGui spreads queued events over frames), after the gizmo
        was drawn: ImGuizmo starts its drag in that very frame."""
        if self._pending_press is None or not self.gui.has_seen_down(self._pending_press[0]):
            return
        press, self._pending_press = self._pending_press, None
        if not self.world.gizmo_took_press():
            self.drag.press(*press)

    def _view_takes_pointer(self, x: float, y: float) -> bool:
        """A press or the wheel at (x, y) is the 3D view's: in the view, no
        modal open and ImGui not taking it there. ImGui is asked at (x, y),
        not by want_capture_mouse, which is the last frame's: a press in the
        same batch of events as the pointer's move onto a window would orbit
        while ImGui drags the window (and one just off a window would be lost)."""
        if not self.layout.in_view(x, y) or self._modal_open():
            return False
        if self.world.gizmo_in_view(self.state):
            # ImGuizmo's request for the mouse is from where the pointer was
            # last frame; a press here is decided next frame (_pending_press).
            return not self.gui.holds_press_at(x, y)
        return not self.gui.wants_press_at(x, y)

    def on_resize(self, width: int, height: int) -> None:
        self._input()
        self.gui.on_resize(width, height)
        self.gui.screen_kept = False  # a resized buffer holds nothing of the last frame
        self.view.drop_msaa()
        presenter = getattr(self, "presenter", None)  # a resize may come before __init__ made it
        if presenter is not None:
            presenter.refit()

    def on_close(self) -> None:
        self._persist(None)

    def _keys_to_view(self) -> bool:
        """The pointer is over the 3D view, on no ImGui window, no modal open:
        a key there is the view's shortcut, never text for an editor (the
        Shader lab's) that kept the focus."""
        return (self.layout.in_view(*self.pointer) and not self._modal_open()
                and not self.gui.holds_press_at(*self.pointer))

    def on_key_event(self, key, action, modifiers) -> None:
        self._input()
        to_view = action == self.wnd.keys.ACTION_PRESS and self._keys_to_view()
        if to_view:
            self.gui.drop_focus()
        self.gui.on_key_event(key, action, modifiers)
        if action != self.wnd.keys.ACTION_PRESS or self._modal_open() or (
                self.gui.want_capture_keyboard and not to_view):
            return
        command = key_command(self.wnd.keys, key, modifiers)
        if command:
            before = self.state  # undo may bring back another mesh: loaded as a panel's change would be
            self.state = apply_mesh_change(before, run_command(before, command), self.host)

    def on_unicode_char_entered(self, char: str) -> None:
        self._input()
        if not self._keys_to_view():  # over the view a character is a shortcut's, typed into nothing
            self.gui.on_unicode_char_entered(char)

    def on_mouse_position_event(self, x, y, dx, dy) -> None:
        self._input()
        self.gui.on_mouse_position_event(x, y, dx, dy)
        self.pointer = (x, y)

    def on_mouse_press_event(self, x, y, button) -> None:
        self._input()
        self.gui.on_mouse_press_event(x, y, button)
        self.pointer = (x, y)
        if self._view_takes_pointer(x, y):
            taken = self.gesture.press(self.state, self.layout, x, y, button, bool(self.wnd.modifiers.alt))
            press = (button, bool(self.wnd.modifiers.ctrl), bool(self.wnd.modifiers.shift))
            if taken is not None:  # a probe or the wipe's divider, not the camera
                self.state = taken
            elif self.world.gizmo_in_view(self.state):
                # ImGuizmo is no ImGui window: whether the pointer, maybe just
                # moved onto the gizmo, is on it is known after the next frame.
                self._pending_press = press
            else:
                self.drag.press(*press)

    def on_mouse_drag_event(self, x, y, dx, dy) -> None:
        self._active()
        self.gui.on_mouse_drag_event(x, y, dx, dy)
        self.pointer = (x, y)
        self.state = self.gesture.move(self.state, self.layout, x, y)
        self.state = self.drag.move(self.state, dx, dy, round(self.layout.view_rect[3]))
        if self.drag.mode not in CAMERA_DRAGS:  # a camera's drag changes nothing ImGui draws
            self.still.input()

    def on_mouse_release_event(self, x, y, button) -> None:
        self._input()
        self.gui.on_mouse_release_event(x, y, button)
        if self._pending_press is not None and self._pending_press[0] == button:
            self._pending_press = None  # released before it was decided: a click, no orbit to start
        self.gesture.release(button)
        if self.drag.mode == "light" and button == self.drag.button:  # a Ctrl+drag of the light ends
            self.state = settled_light(self.state)
        self.drag.release(button)

    def on_mouse_scroll_event(self, x_offset, y_offset) -> None:
        self._input()
        self.gui.on_mouse_scroll_event(x_offset, y_offset)
        if self._view_takes_pointer(*self.pointer):
            self.state = scroll(self.state, y_offset)

    def on_files_dropped_event(self, x, y, paths) -> None:
        self._input()
        for path in paths:
            self.state = self.state.ask(OPEN, str(path))
