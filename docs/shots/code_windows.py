"""Retake docs/code-view.png, docs/shader-lab.png and docs/shader-lab-error.png:
the Code view with a probed pixel, and the Shader lab with a student's edit
(the normal not renormalised) and with a syntax error.

Run under an X server (e.g. `xvfb-run -s "-screen 0 1600x1000x24"`) from the
repository root: `.venv/bin/python docs/shots/code_windows.py`. Formula (6)
is drawn by imgui_microtex only where the en_US.UTF-8 locale exists (MicroTeX
asks for it); elsewhere the window shows it as text."""
from __future__ import annotations

import sys
import time
from dataclasses import replace
from pathlib import Path

from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))

from ui_support import close_explorer, frames, open_explorer, screen_after_frame  # noqa: E402

from app.scene.model import Light  # noqa: E402
from app.ui.state.analysis import ProbeTarget  # noqa: E402
from app.ui.state.lab import DEBOUNCE_S, exact_lighting, replaced  # noqa: E402

SIZE = (1500, 950)
SPOT = Light(type="spot", position=(-1.5, 2.5, 1.5), direction=(0.5, -0.8, -0.5), cutoff_deg=35.0, exponent=8.0)
UNNORMALISED = exact_lighting().replace("    vec3 N = n / n_length;", "    vec3 N = n;  // forgot to normalise", 1)
BROKEN = UNNORMALISED.replace("    vec3 sum = u_ambient + LIGHT_SUM(P, N, V);",
                              "    vec3 sum = u_ambient + LIGHT_SUM(P, N, V)", 1)


def shot(config, name: str) -> None:
    Image.fromarray(screen_after_frame(config)).save(ROOT / "docs" / name)
    print("wrote", ROOT / "docs" / name)


def with_scene(config) -> None:
    state = config.state
    scene = state.scene.with_(lights=(state.scene.lights[0], SPOT))
    config.state = state.with_(scene=scene, settings=replace(state.settings, show_light=False))


def code_view(config) -> None:
    config.state = config.state.with_(code=config.state.code.with_(show=True))
    frames(config, 2)
    _, _, w, h = config.layout.viewport()
    probe = ProbeTarget(0, (int(w * 0.52), int(h * 0.45)), (w, h))
    config.state = config.state.with_(analysis=config.state.analysis.with_(probe_at=probe))
    frames(config, 6)
    shot(config, "code-view.png")
    config.state = config.state.with_(code=config.state.code.with_(show=False))


def lab(config, text: str, name: str) -> None:
    """The lab with `text`, its editor showing the first line that differs from the exact function."""
    config.state = config.state.with_(lab=replaced(config.state.lab, text).with_(show=True),
                                      analysis=config.state.analysis.cleared_probe())
    frames(config, 2)
    time.sleep(DEBOUNCE_S)
    frames(config, 2)
    edited = next(i for i, (a, b) in enumerate(zip(text.split("\n"), exact_lighting().split("\n"))) if a != b)
    config.code_tools.lab_window.editor.scroll_to_line(edited)
    frames(config, 4)
    shot(config, name)


def main() -> None:
    config = open_explorer(size=SIZE)
    try:
        with_scene(config)
        code_view(config)
        lab(config, UNNORMALISED, "shader-lab.png")
        lab(config, BROKEN, "shader-lab-error.png")
    finally:
        close_explorer(config)


if __name__ == "__main__":
    main()
