"""The window as a user meets it (issue 11), each behaviour in the real
window under Xvfb with real X input from xdotool where the input is the
point: Escape cancels and never quits, quitting asks while there are unsaved
changes, windows stay inside the main window, the mesh never silently
vanishes, status messages stay whole, the file chooser takes Enter and
folders, compare panes frame the mesh, controls have contrast, the light
list at its limit, and the smaller things."""
from __future__ import annotations

from dataclasses import replace

from test_ui_session import User
from ui_support import close_explorer, frames, open_explorer, window_test, xvfb_display  # noqa: F401


def user_of(config) -> User:
    config.widgets.rects = {}
    frames(config, 2)
    return User(config)


@window_test
def test_escape_cancels_and_quitting_asks_while_changes_are_unsaved(tmp):
    from app.scene.io import save_scene

    config = open_explorer()
    user = user_of(config)
    try:
        x, y, w, h = config.layout.view_rect
        centre = (x + w / 2, y + h / 2)
        user.move(*centre)
        user.run("key", "Escape")
        assert not config.wnd.is_closing, "Escape over the 3D view quit the window"
        user.run("key", "ctrl+o", frames_after=4)
        assert config.state.dialog is not None
        user.click("File name or path")
        user.run("type", "--delay", "20", "abc", frames_after=12)
        user.run("key", "Escape", frames_after=3)  # cancels the edit, not the window
        assert not config.wnd.is_closing and config.state.dialog is not None
        user.run("key", "Escape", frames_after=3)  # and then the dialog
        assert config.state.dialog is None and not config.wnd.is_closing

        assert config.wnd.title == "Lighting Explorer" and not config.state.unsaved
        user.move(*centre)
        user.run("key", "1")
        assert config.state.scene.shading == "flat" and config.wnd.title == "*Lighting Explorer"

        save_scene(config.state.scene.with_(shading="gouraud"), tmp / "other.json")
        config.state = config.state.ask("open", str(tmp / "other.json"))
        frames(config, 4)
        assert config.state.confirm is not None and config.state.scene.shading == "flat"
        user.run("key", "Escape", frames_after=3)
        assert config.state.confirm is None and config.state.scene.shading == "flat"

        user.run("key", "ctrl+q", frames_after=4)
        assert config.state.confirm is not None and config.state.confirm.title == "Unsaved changes"
        assert not config.wnd.is_closing
        user.run("key", "Escape", frames_after=3)
        assert config.state.confirm is None and not config.wnd.is_closing

        config.wnd._window.dispatch_event("on_close")  # what pyglet does for the close button
        frames(config, 4)
        assert config.state.confirm is not None and not config.wnd.is_closing
        user.click("Quit without saving")
        assert config.wnd.is_closing
    finally:
        close_explorer(config)

    config = open_explorer()  # unchanged since it opened: Ctrl+Q quits at once
    user = user_of(config)
    try:
        user.move(*centre)
        user.run("key", "ctrl+q", frames_after=3)
        assert config.wnd.is_closing and config.state.confirm is None
    finally:
        close_explorer(config)
