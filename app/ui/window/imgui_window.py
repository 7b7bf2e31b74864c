"""Glue between a moderngl-window ``WindowConfig`` and Dear ImGui.

``ImguiWindow`` owns the ImGui context and an ``ImguiRenderer``; its
``on_*`` methods take moderngl-window's callback arguments unchanged, so a
``WindowConfig`` forwards each event and then asks ``want_capture_mouse`` /
``want_capture_keyboard`` whether the event is still its own::

    class Explorer(moderngl_window.WindowConfig):
        aspect_ratio = None        # the default 16/9 letterboxes the viewport

        def __init__(self, **kwargs):
            super().__init__(**kwargs)
            self.gui = ImguiWindow(self.wnd)

        def on_render(self, time, frame_time):
            ...                    # 3D scene first
            self.gui.new_frame(frame_time)
            imgui.text("hello")    # panels
            self.gui.render()

        def on_mouse_drag_event(self, x, y, dx, dy):
            self.gui.on_mouse_drag_event(x, y, dx, dy)
            if not self.gui.want_capture_mouse:
                ...                # orbit the camera

    (A press asks ``wants_press_at(x, y)`` instead: ``want_capture_mouse`` is
    the last frame's, from before ImGui saw the pointer arrive.)

Starting a window without ``run_window_config``'s blocking loop (tests, or
any caller that wants to run N frames), under Xvfb with the pyglet backend:

1. ``DISPLAY`` must be set before pyglet is first imported: importing
   ``pyglet.window`` (and so ``moderngl_window.context.pyglet``) opens the
   display to make its shadow window. This module never imports pyglet.
2. ``config = moderngl_window.create_window_config_instance(Cls,
   args=["--window", "pyglet", "--vsync", "false"])``. ``args`` must be a
   non-empty list: an empty one falls back to ``sys.argv`` (pytest's).
3. Per frame, as ``run_window_config_instance`` does: ``config.wnd.clear(*
   config.clear_color)``, ``config.wnd.use()``, ``config.wnd.render(t, dt)``,
   ``config.wnd.swap_buffers()`` (which also dispatches pyglet's events).
4. ``config.wnd.close()``; ``config.wnd.destroy()``.

Mouse coordinates are window coordinates, y down, as moderngl-window reports
them; ImGui draws over the whole framebuffer whatever the 3D viewport is.
"""

import moderngl_window
from imgui_bundle import imgui
from imgui_bundle.imgui import internal

from app.ui.window.imgui_renderer import ImguiRenderer
from app.ui.window.input_batches import InputBatches

# moderngl-window key names (BaseKeys) -> ImGui keys; letters and digits are added below.
_NAMED_KEYS = {
    "TAB": imgui.Key.tab, "LEFT": imgui.Key.left_arrow, "RIGHT": imgui.Key.right_arrow,
    "UP": imgui.Key.up_arrow, "DOWN": imgui.Key.down_arrow, "PAGE_UP": imgui.Key.page_up,
    "PAGE_DOWN": imgui.Key.page_down, "HOME": imgui.Key.home, "END": imgui.Key.end,
    "INSERT": imgui.Key.insert, "DELETE": imgui.Key.delete, "SPACE": imgui.Key.space,
    "BACKSPACE": imgui.Key.backspace, "ENTER": imgui.Key.enter, "ESCAPE": imgui.Key.escape,
    "LEFT_SHIFT": imgui.Key.left_shift, "RIGHT_SHIFT": imgui.Key.right_shift,
    "LEFT_CTRL": imgui.Key.left_ctrl, "CAPS_LOCK": imgui.Key.caps_lock,
    "COMMA": imgui.Key.comma, "MINUS": imgui.Key.minus, "PERIOD": imgui.Key.period,
    "SLASH": imgui.Key.slash, "SEMICOLON": imgui.Key.semicolon, "EQUAL": imgui.Key.equal,
    "LEFT_BRACKET": imgui.Key.left_bracket, "RIGHT_BRACKET": imgui.Key.right_bracket,
    "BACKSLASH": imgui.Key.backslash,
}

# moderngl-window mouse button ids (BaseWindow.mouse: left 1, right 2, middle 3)
# -> ImGui button index (ImGuiMouseButton_: left 0, right 1, middle 2).
_MOUSE_BUTTONS = {1: 0, 2: 1, 3: 2}


def imgui_key_names() -> dict[str, imgui.Key]:
    """Every moderngl-window key name this module forwards, with its ImGui key."""
    names = dict(_NAMED_KEYS)
    names.update({c: getattr(imgui.Key, c.lower()) for c in "ABCDEFGHIJKLMNOPQRSTUVWXYZ"})
    names.update({f"NUMBER_{i}": getattr(imgui.Key, f"_{i}") for i in range(10)})
    names.update({f"NUMPAD_{i}": getattr(imgui.Key, f"keypad{i}") for i in range(10)})
    names.update({f"F{i}": getattr(imgui.Key, f"f{i}") for i in range(1, 13)})
    return names


def build_key_map(keys) -> dict:
    """Map a window backend's key codes (``wnd.keys``) to ImGui keys, skipping undefined ones."""
    key_map = {}
    for name, imgui_key in imgui_key_names().items():
        code = getattr(keys, name, "undefined")
        if code != "undefined":
            key_map[code] = imgui_key
    return key_map


def window_at(x: float, y: float) -> bool:
    """Whether a window ImGui drew in the last frame takes the mouse at (x, y):
    ImGui's own hit test (FindHoveredWindowEx: the window's clipped outer
    rect, widened for a resizable one's border grip), run now, between
    frames, on the windows as the last frame left them."""
    style = imgui.get_style()
    touch = style.touch_extra_padding
    regular = (touch.x, touch.y)
    grip = (max(touch.x, style.window_border_hover_padding), max(touch.y, style.window_border_hover_padding))
    fixed_size = imgui.WindowFlags_.no_resize | imgui.WindowFlags_.always_auto_resize
    for window in imgui.get_current_context().windows:
        if not window.active or window.hidden or window.flags & imgui.WindowFlags_.no_mouse_inputs:
            continue  # not drawn last frame, or see-through (tooltips, the 3D view's gizmo layer)
        pad = regular if window.flags & fixed_size else grip
        if window.outer_rect_clipped.contains_with_pad(imgui.ImVec2(x, y), imgui.ImVec2(*pad)) \
                and not _in_hole(window, x, y):
            return True
    return False


def _in_hole(window, x: float, y: float) -> bool:
    """(x, y) is in the window's hit test hole: the dock space's host lets
    the pointer through to the 3D view over its central node."""
    size, offset = window.hit_test_hole_size, window.hit_test_hole_offset
    if size.x <= 0 or size.y <= 0:
        return False
    left, top = window.pos.x + offset.x, window.pos.y + offset.y
    return left <= x < left + size.x and top <= y < top + size.y


MODIFIER_KEYS = (imgui.Key.mod_ctrl, imgui.Key.mod_shift, imgui.Key.mod_alt, imgui.Key.left_ctrl,
                 imgui.Key.left_shift, imgui.Key.right_shift)


def _apply(io, event) -> None:
    kind = event[0]
    if kind == "key":
        io.add_key_event(event[1], event[2])
    elif kind == "text":
        io.add_input_character(event[1])
    elif kind == "pos":
        io.add_mouse_pos_event(event[1], event[2])
    elif kind == "button":
        io.add_mouse_button_event(event[1], event[2])
    else:
        io.add_mouse_wheel_event(event[1], event[2])


def modifier_codes(keys) -> dict[str, set]:
    """The key codes of each modifier's keys, those the backend has."""
    codes = {}
    for name in ("ctrl", "shift", "alt"):
        found = (getattr(keys, f"{side}_{name.upper()}", "undefined") for side in ("LEFT", "RIGHT"))
        codes[name] = {code for code in found if code not in (None, "undefined")}
    return codes


class ImguiWindow:
    """An ImGui context fed by one moderngl-window window and drawn into it."""

    def __init__(self, wnd: moderngl_window.BaseWindow, ini_filename: str | None = None,
                 ini_text: str | None = None):
        """Create the ImGui context and renderer for ``wnd``, docking on.

        ``ini_filename`` None (the default) keeps ImGui from writing imgui.ini
        into the working directory; ``ini_text`` is a saved ImGui layout
        (the docked windows' places: app.ui.files.layout_ini) to start from.
        """
        self.wnd = wnd
        self.context = imgui.create_context()
        imgui.set_current_context(self.context)
        self.io = imgui.get_io()
        self.io.set_ini_filename(ini_filename)
        self.io.config_flags |= imgui.ConfigFlags_.docking_enable
        self.ini_problem = None   # why ini_text was refused (then ImGui starts without it)
        if ini_text:
            try:
                imgui.load_ini_settings_from_memory(ini_text)
            except Exception as exc:  # noqa: BLE001  (an ImGui assert comes as RuntimeError or others)
                internal.clear_ini_settings()
                self.ini_problem = exc
        self.renderer = ImguiRenderer(wnd.ctx)
        # With a layer (ui_layer.UiLayer, the panels cached as a picture) the
        # owner sets, each frame, the 3D view's GL box and whether the
        # window's buffer still holds the last frame (then only changes are written).
        self.layer = None
        self.view_viewport = None
        self.screen_kept = False
        self.left_out = False      # this frame leaves ImGui out (app.ui.window.still_panels)
        self._time_left_out = 0.0  # seconds of the frames left out, added to the next frame's
        self.frames_left_out = 0   # for tests and the benchmark
        self._key_map = build_key_map(wnd.keys)
        self._modifier_keys = modifier_codes(wnd.keys)
        # The input queue goes in whole each frame, held back only where a
        # change must wait (app.ui.window.input_batches): not ImGui's trickle.
        self.io.config_input_trickle_event_queue = False
        self.inputs = InputBatches(modifiers=frozenset(MODIFIER_KEYS))
        self.on_resize(*wnd.buffer_size)

    @property
    def want_capture_mouse(self) -> bool:
        """True when ImGui uses the mouse (hovering or dragging a panel), as of
        the last new_frame: for a press, ask wants_press_at."""
        return self.io.want_capture_mouse

    def wants_press_at(self, x: float, y: float) -> bool:
        """Whether ImGui takes a press (or the wheel) at (x, y): what
        want_capture_mouse will say once ImGui has seen the pointer there.
        want_capture_mouse itself is the last new_frame's, from where the
        pointer was then: a press that comes in the same batch of events as
        the pointer's move onto a window (or off one) reads the old answer."""
        imgui.set_current_context(self.context)
        asked = imgui.get_current_context().want_capture_mouse_next_frame
        if asked != -1:  # a widget asked for the mouse (ImGuizmo over its handle)
            return asked == 1
        return self.holds_press_at(x, y)

    def holds_press_at(self, x: float, y: float) -> bool:
        """wants_press_at without a widget's own request, which is the last
        frame's (ImGuizmo's, from where the pointer was then): a popup, a drag
        on ImGui going on, or a window at (x, y)."""
        imgui.set_current_context(self.context)
        return self._keeps_mouse() or window_at(x, y)

    def _keeps_mouse(self) -> bool:
        """A popup is open (a click outside it only closes it), or a button
        pressed on ImGui is still down (its drag goes on wherever the pointer is)."""
        if len(imgui.get_current_context().open_popup_stack):
            return True
        return any(down and owned for down, owned in zip(self.io.mouse_down, self.io.mouse_down_owned))

    @property
    def want_capture_keyboard(self) -> bool:
        """True when ImGui uses the keyboard (a text field or navigation has focus)."""
        return self.io.want_capture_keyboard

    def new_frame(self, frame_time: float) -> None:
        """Start an ImGui frame; call before any panel function."""
        imgui.set_current_context(self.context)
        # After frames left out, ImGui's clock (double clicks, key repeat) catches up.
        frame_time, self._time_left_out = frame_time + self._time_left_out, 0.0
        self.io.delta_time = frame_time if frame_time > 0 else 1.0 / 60.0
        self.left_out = False
        for event in self.inputs.next_frame():
            _apply(self.io, event)
        imgui.new_frame()

    def leave_out(self, frame_time: float) -> None:
        """This frame builds no panels (in place of new_frame): `render` then
        draws nothing, the window's kept buffer holds the panels."""
        self._time_left_out += max(frame_time, 0.0)
        self.left_out = True
        self.frames_left_out += 1

    def only_pointer_moves_queued(self) -> bool:
        """ImGui has no input waiting but the pointer's moves."""
        imgui.set_current_context(self.context)
        moved = internal.InputEventType.mouse_pos
        held = all(event[0] == "pos" for batch in self.inputs.batches for event in batch)
        return held and all(event.type == moved for event in imgui.get_current_context().input_events_queue)

    def render(self) -> None:
        """End the ImGui frame and draw it over the window's framebuffer
        (through the cached layer when there is one and the view is known)."""
        if self.left_out:
            return
        imgui.render()
        if self.layer is not None and self.view_viewport is not None:
            self.layer.present(imgui.get_draw_data(), self.wnd.fbo, self.view_viewport, self.screen_kept)
        else:
            self.renderer.render(imgui.get_draw_data(), self.wnd.fbo)

    def layout_text(self, now: bool = False) -> str | None:
        """ImGui's layout as ini text when it asks to be saved (or `now`), else
        None; None once released (the window's on_close comes after shutdown)."""
        if self.context is None:
            return None
        imgui.set_current_context(self.context)
        if not (now or self.io.want_save_ini_settings):
            return None
        self.io.want_save_ini_settings = False
        return imgui.save_ini_settings_to_memory()

    def release(self) -> None:
        """Release GL objects and the ImGui context."""
        imgui.set_current_context(self.context)
        if self.layer is not None:
            self.layer.release()
        self.renderer.release()
        imgui.destroy_context(self.context)
        self.context = None

    # -- moderngl-window callbacks, same signatures as WindowConfig's --------

    def on_resize(self, width: int, height: int) -> None:
        """Track the window size (ImGui units) and the framebuffer scale."""
        window_width, window_height = self.wnd.size
        self.io.display_size = (window_width, window_height)
        self.io.display_framebuffer_scale = (width / window_width, height / window_height)

    def on_key_event(self, key, action, modifiers) -> None:
        """Forward a key press/release and the current modifier state."""
        down = action == self.wnd.keys.ACTION_PRESS
        # X reports the modifiers as they were before the event: pressing Ctrl
        # says "no Ctrl", releasing it says "Ctrl". For a modifier key itself,
        # the press or release is the truth.
        held = {"ctrl": bool(modifiers.ctrl), "shift": bool(modifiers.shift), "alt": bool(modifiers.alt)}
        for name, codes in self._modifier_keys.items():
            if key in codes:
                held[name] = down
        self._forward_modifiers(held)
        if key in self._key_map:
            self.inputs.key(self._key_map[key], down)

    def _forward_modifiers(self, held: dict) -> None:
        self.inputs.key(imgui.Key.mod_ctrl, held["ctrl"])
        self.inputs.key(imgui.Key.mod_shift, held["shift"])
        self.inputs.key(imgui.Key.mod_alt, held["alt"])

    def drop_focus(self) -> None:
        """No ImGui window has the keyboard any more (as a click on no window does)."""
        imgui.set_current_context(self.context)
        imgui.set_window_focus(None)  # "use None to remove focus"

    def on_unicode_char_entered(self, char: str) -> None:
        """Forward typed text."""
        for c in char:
            self.inputs.text(ord(c))

    def on_mouse_position_event(self, x: int, y: int, dx: int, dy: int) -> None:
        """Forward pointer motion with no button held."""
        self.inputs.pointer(x, y)

    def on_mouse_drag_event(self, x: int, y: int, dx: int, dy: int) -> None:
        """Forward pointer motion with a button held."""
        self.inputs.pointer(x, y)

    def has_seen_down(self, button: int) -> bool:
        """ImGui's frame has taken in a press of `button` (moderngl-window's
        number): the events queued before it are all processed by now."""
        index = _MOUSE_BUTTONS.get(button)
        return index is not None and bool(self.io.mouse_down[index])

    def on_mouse_press_event(self, x: int, y: int, button: int) -> None:
        """Forward a button press at (x, y)."""
        self._mouse_button(x, y, button, True)

    def on_mouse_release_event(self, x: int, y: int, button: int) -> None:
        """Forward a button release at (x, y)."""
        self._mouse_button(x, y, button, False)

    def on_mouse_scroll_event(self, x_offset: float, y_offset: float) -> None:
        """Forward wheel motion."""
        self.inputs.wheel(x_offset, y_offset)

    def _mouse_button(self, x: int, y: int, button: int, down: bool) -> None:
        if down:  # the press carries the modifiers held now: Ctrl+click on a slider types a value
            mods = self.wnd.modifiers
            self._forward_modifiers({"ctrl": bool(mods.ctrl), "shift": bool(mods.shift), "alt": bool(mods.alt)})
        self.inputs.pointer(x, y)
        if button in _MOUSE_BUTTONS:
            self.inputs.button(_MOUSE_BUTTONS[button], down)
