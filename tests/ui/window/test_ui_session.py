"""A scripted user session against the real window with real X events from
xdotool: orbit by dragging, zoom with the wheel, drag a slider, switch
shading and take a screenshot by keys, open a mesh by dropping it, save a
preset through the in-window file chooser and load it back, then quit and
find the session saved. The window's log must hold no traceback or error."""
from __future__ import annotations

import os
import shutil
import subprocess

import numpy as np
import pytest

from ui_support import close_explorer, frames, loaded, open_explorer, window_test, xvfb_display  # noqa: F401

if shutil.which("xdotool") is None:
    pytest.fail("xdotool is not installed: ./install.sh --dev installs it", pytrace=False)

OBJ = """v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0 0 1\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\nf 1 4 3 2\n"""


class User:
    """xdotool on the window, with frames run between steps so pyglet sees them."""

    def __init__(self, config):
        self.config = config
        self.origin = config.wnd.position

    def run(self, *args: str, frames_after: int = 2) -> None:
        subprocess.run(["xdotool", *args], check=True, env=os.environ)
        frames(self.config, frames_after)

    def move(self, x: float, y: float) -> None:
        self.run("mousemove", str(int(self.origin[0] + x)), str(int(self.origin[1] + y)))

    def drag(self, start, end, button: str = "1", steps: int = 6) -> None:
        self.move(*start)
        self.run("mousedown", button)
        for i in range(1, steps + 1):
            self.move(start[0] + (end[0] - start[0]) * i / steps, start[1] + (end[1] - start[1]) * i / steps)
        self.run("mouseup", button)

    def click(self, label: str) -> None:
        x0, y0, x1, y1 = self.config.widgets.rects[label]
        self.move((x0 + x1) / 2, (y0 + y1) / 2)
        # ImGui sees the press and the release in separate frames, and a
        # popup opened by the click is drawn two frames after it.
        self.run("click", "1", frames_after=5)

    def slide(self, label: str, fraction: float) -> None:
        x0, y0, x1, y1 = self.config.widgets.rects[label]
        y = (y0 + y1) / 2
        self.drag((x0 + 3, y), (x0 + 3 + (x1 - x0 - 6) * fraction, y))


def distance(camera) -> float:
    return float(np.linalg.norm(np.subtract(camera.eye, camera.target)))


@window_test
def test_scripted_user_session(tmp):
    from app.scene.io import load_scene

    config = open_explorer()
    config.widgets.rects = {}
    frames(config, 2)
    user = User(config)
    try:
        x, y, w, h = config.layout.view_rect
        centre = (x + w / 2, y + h / 2)
        camera = config.state.scene.camera
        user.drag(centre, (centre[0] + 150, centre[1] + 40))
        orbited = config.state.scene.camera
        assert orbited.eye != camera.eye and distance(orbited) == pytest.approx(distance(camera))
        user.run("click", "4")  # wheel up over the view: zoom in
        assert distance(config.state.scene.camera) < distance(orbited)
        user.drag(centre, (centre[0] + 60, centre[1]), button="3")  # right drag pans
        assert config.state.scene.camera.target != orbited.target

        user.slide("Shininess α", 0.95)
        assert config.state.scene.material.shininess > 500
        user.move(*centre)
        user.run("key", "2")
        assert config.state.scene.shading == "gouraud"
        user.run("key", "F12")
        assert len(list((tmp / "pictures/lighting-explorer").glob("*.png"))) == 1

        (tmp / "pyramid.obj").write_text(OBJ)
        config.wnd.files_dropped_event_func(int(centre[0]), int(centre[1]), [str(tmp / "pyramid.obj")])
        frames(config, 2)
        loaded(config)  # read off the UI thread
        assert config.state.scene.mesh.source == str(tmp / "pyramid.obj")
        assert config.state.mesh.triangles == 6 and not config.state.status.error

        saved_material = config.state.scene.material
        user.click("Save preset...")
        assert config.state.dialog is not None
        user.click("File name or path")
        user.run("key", "ctrl+a")
        user.run("type", "--delay", "20", "session_preset", frames_after=3 * len("session_preset") + 5)
        user.click("Save")
        preset = tmp / "config/lighting-explorer/presets/session_preset.json"
        assert preset.exists() and config.state.dialog is None, config.state.status
        user.slide("Shininess α", 0.1)
        assert config.state.scene.material.shininess < 100
        user.click("Load preset...")
        user.click("session_preset.json##entry")
        user.click("Open")
        material = config.state.scene.material
        assert (material.shininess, material.name) == (saved_material.shininess, "session_preset")

        scene = config.state.scene
        user.move(*centre)
        user.run("keydown", "shift")
        user.drag(centre, (centre[0] - 120, centre[1] + 30))
        user.run("keyup", "shift")
        moved = config.state.scene.lights[0].position
        assert moved != scene.lights[0].position and config.state.scene.camera == scene.camera
        radius = lambda p: float(np.linalg.norm(np.subtract(p, scene.camera.target)))  # noqa: E731
        # On the sphere around the target, to the position's three typed decimals (a finished drag
        # is rounded as a typed value: each coordinate by at most 0.0005, the radius by 0.0005·√3).
        assert radius(moved) == pytest.approx(radius(scene.lights[0].position), abs=0.0005 * 3 ** 0.5)

        user.run("key", "ctrl+s")
        assert config.state.dialog is not None and config.state.dialog.purpose == "save_scene"
        user.click("File name or path")
        user.run("key", "ctrl+a")
        user.run("type", "--delay", "20", "my_scene", frames_after=3 * len("my_scene") + 5)
        user.click("Save")
        assert load_scene(tmp / "my_scene.json") == config.state.scene
        user.move(*centre)
        user.run("key", "1")
        user.run("key", "ctrl+s")  # the user has chosen this file: Save now writes it at once
        assert config.state.dialog is None and config.state.confirm is None
        assert load_scene(tmp / "my_scene.json").shading == "flat"
        final = config.state.scene
    finally:
        close_explorer(config)
    assert load_scene(tmp / "config/lighting-explorer/session.json") == final
