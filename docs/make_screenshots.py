"""Retake the pictures of the World view, the Sweep window and the Export
GLSL chooser in docs/ (needs a display: `xvfb-run -s "-screen 0
1600x1000x24" .venv/bin/python docs/make_screenshots.py`). Each is the real
window at 1280x720 on the default teapot, set up through UiState."""
from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

DOCS = Path(__file__).resolve().parent


def _window():
    from app.ui.window.main import initial_state, open_window, run_frames
    state, saved = initial_state(None, None, None)
    config = open_window(state.with_(show_help=False), saved, size=(1280, 720))
    run_frames(config, 2, pace=False)
    return config


def _shot(config, name: str) -> None:
    from PIL import Image
    from app.ui.window.main import run_frames
    from app.ui.view.screenshot import read_window
    captured = {}
    original = config.gui.render

    def render_and_read():
        original()
        captured["image"] = read_window(config.ctx, *config.wnd.buffer_size)
    config.gui.render = render_and_read
    run_frames(config, 1, pace=False)
    config.gui.render = original
    Image.fromarray(captured["image"]).save(DOCS / name)
    print(DOCS / name)


def _close(config) -> None:
    config.shutdown()
    config.wnd.close()
    config.wnd.destroy()


def world_view() -> None:
    import numpy as np
    from app.scene.model import Light
    from app.ui.state.analysis import ProbeTarget
    from app.ui.window.main import run_frames
    config = _window()
    state = config.state
    camera = state.scene.camera
    near_eye = np.add(camera.target, 0.55 * np.subtract(camera.eye, camera.target)) + (0.35, 0.3, 0.0)
    lights = (Light(type="spot", position=tuple(near_eye), direction=(-0.35, -0.3, -0.9), cutoff_deg=25.0,
                    edge_deg=8.0),
              Light(type="directional", direction=(1.0, -0.4, -0.3), diffuse=(0.4, 0.4, 0.5)),
              Light(space="camera", position=(-0.6, 0.5, 0.0), diffuse=(0.5, 0.5, 0.5)))
    _, _, width, height = config.layout.viewport()
    config.state = state.with_(scene=state.scene.with_(lights=lights),
                               world=state.world.with_(show=True, gizmo_in_view=True),
                               analysis=state.analysis.with_(probe_at=ProbeTarget(0, (width // 3, height // 2),
                                                                                   (width, height))))
    run_frames(config, 6, pace=False)
    _shot(config, "world_view.png")
    _close(config)


def sweep_window() -> None:
    from app.ui.sweep.panel import start
    from app.ui.window.main import run_frames
    config = _window()
    state = config.state
    config.state = start(state.with_(sweep=state.sweep.with_(show=True, rows="shading mode",
                                                             row_values="gouraud,phong")))
    deadline = time.monotonic() + 120
    while (config.state.sweep.running or config.state.sweep.command) and time.monotonic() < deadline:
        run_frames(config, 1, pace=False)
        time.sleep(0.05)
    run_frames(config, 3, pace=False)
    _shot(config, "sweep_window.png")
    _close(config)


def export_chooser() -> None:
    from app.ui.state.ui_state import CHOOSE, EXPORT_GLSL
    from app.ui.window.main import run_frames
    config = _window()
    config.state = config.state.ask(CHOOSE, EXPORT_GLSL)
    run_frames(config, 4, pace=False)
    _shot(config, "export_glsl_dialog.png")
    _close(config)


if __name__ == "__main__":
    os.environ.setdefault("LIGHTING_EXPLORER_NO_NATIVE_DIALOGS", "1")
    with tempfile.TemporaryDirectory() as home:  # never the user's own session or settings
        for make in (world_view, sweep_window, export_chooser):
            if len(sys.argv) < 2 or make.__name__ in sys.argv[1:]:
                folder = Path(home) / make.__name__ / "my-project"  # each its own first start
                folder.mkdir(parents=True)
                os.environ["XDG_CONFIG_HOME"] = str(folder.parent / "config")
                os.chdir(folder)
                make()
