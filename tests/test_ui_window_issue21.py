"""Issue 21 in the real window under Xvfb, with real X input (xdotool):
undo and redo, panes that frame the mesh, a new light aimed at the target,
the error map's robust scale, the shader lab's editor, messages without
staging names, Lecture giving back what OpenGL 1.x took, and the smaller
things. Each test saves a picture of the fixed state (keep_shot)."""
from __future__ import annotations

import os
import shutil
from dataclasses import replace
from pathlib import Path

from test_ui_session import User
from ui_support import close_explorer, frames, need_xdotool, on_x_screen, open_explorer, window_test, xvfb_display  # noqa: F401,E501


def user_of(config) -> User:
    need_xdotool()
    config.widgets.rects = {}
    frames(config, 2)
    return User(config)


def keep_shot(config, tmp: Path, name: str) -> Path:
    """The window as the X server shows it, as tmp/name; also copied into
    $LIGHTING_EXPLORER_KEEP_SHOTS when set (docs/shots, for the issue's note)."""
    from PIL import Image
    path = tmp / name
    Image.fromarray(on_x_screen(config)).save(path)
    keep = os.environ.get("LIGHTING_EXPLORER_KEEP_SHOTS")
    if keep:
        shutil.copyfile(path, Path(keep) / name)
    return path


def view_centre(config) -> tuple[float, float]:
    x, y, w, h = config.layout.view_rect
    return x + w / 2, y + h / 2


@window_test
def test_ctrl_z_undoes_a_slider_drag_as_one_step_and_redo_keys_bring_it_back(tmp):
    from test_ui_window import bring_into_view
    config = open_explorer()
    user = user_of(config)
    try:
        start = config.state.scene
        label = "strength##light0.diffuse"
        bring_into_view(config, label)
        user.slide(label, 0.2)  # a drag over many frames
        dragged = config.state.scene
        assert dragged.lights[0].diffuse != start.lights[0].diffuse and config.state.unsaved
        assert config.state.history.undo_label == "Diffuse Ld" and len(config.state.history.steps) == 2, \
            [s.label for s in config.state.history.steps]
        user.move(*view_centre(config))
        user.run("key", "2", frames_after=3)  # Gouraud: a second step
        assert config.state.scene.shading == "gouraud" and config.state.history.undo_label == "Shading"
        user.run("key", "ctrl+z", frames_after=3)
        assert config.state.scene == dragged and config.state.status.text == "Undone: Shading"
        user.run("key", "ctrl+z", frames_after=3)
        assert config.state.scene == start and not config.state.unsaved  # back at the saved scene
        assert config.wnd.title == "Lighting Explorer"
        user.run("key", "ctrl+shift+z", frames_after=3)
        assert config.state.scene == dragged
        user.run("key", "ctrl+y", frames_after=3)
        assert config.state.scene.shading == "gouraud" and config.state.history.redo_label is None
        user.run("key", "ctrl+z", frames_after=3)
        config.widgets.rects = {}
        frames(config, 2)
        user.click("Edit")  # the menu names the next undo
        frames(config, 3)
        assert "Undo Diffuse Ld###undo" in config.widgets.rects, sorted(config.widgets.rects)[:40]
        keep_shot(config, tmp, "issue21-undo-edit-menu.png")
        user.click("Undo Diffuse Ld###undo")
        assert config.state.scene == start and config.wnd.title == "Lighting Explorer"
    finally:
        close_explorer(config)
