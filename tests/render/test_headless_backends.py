"""Headless rendering without EGL: LIGHTING_EXPLORER_GL=x11 makes the
platform's own standalone context (GLX here, under a private Xvfb), which
draws the same pixels as EGL; a bad value or a missing display is one line."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from ui_support import xvfb_display  # noqa: F401

SCENE = {"image": {"width": 96, "height": 72}, "mesh": {"source": "builtin:torus"}, "shading": "gouraud",
         "lights": [{"type": "spot", "position": [1.5, 2, 2.5], "direction": [-0.5, -0.7, -1], "cutoff_deg": 35}]}

# Two renderers alive at once and one drawing twice (its mesh reordered before
# the second draw): what made_current and release_all must get right for GLX.
TWICE = """
import sys, numpy as np
import app
from app.render.context import headless_kind
scene = app.load_scene(sys.argv[1])
with app.HeadlessRenderer(96, 72) as first, app.HeadlessRenderer(64, 48) as other:
    assert headless_kind(first.ctx) == sys.argv[2], headless_kind(first.ctx)
    a, small, b = first.render(scene), other.render(scene), first.render(scene)
assert np.array_equal(a, b) and small.shape == (48, 64, 3)
np.save(sys.argv[3], a)
"""


def env(gl: str, display: str | None) -> dict:
    out = {key: value for key, value in os.environ.items() if key != "DISPLAY"}
    out["LIGHTING_EXPLORER_GL"] = gl
    if display is not None:
        out["DISPLAY"] = display
    return out


def render(tmp_path, gl, display, name):
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps(SCENE))
    out = tmp_path / f"{name}.png"
    done = subprocess.run([sys.executable, "-m", "app", "render", str(scene), "--out", str(out)],
                          env=env(gl, display), capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return np.asarray(Image.open(out).convert("RGB"))


def test_x11_under_xvfb_renders_the_pixels_of_egl(tmp_path, xvfb_display):
    egl = render(tmp_path, "egl", None, "egl")
    glx = render(tmp_path, "x11", xvfb_display, "glx")
    covered = np.any(egl != np.round(np.array([0.1, 0.1, 0.1]) * 255), axis=2)
    assert 0.05 < covered.mean() < 0.9
    assert np.array_equal(egl, glx)


@pytest.mark.parametrize("gl, kind", [("x11", "platform"), ("egl", "egl"), ("auto", "egl")])
def test_one_renderer_draws_twice_beside_another(tmp_path, xvfb_display, gl, kind):
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps(SCENE))
    done = subprocess.run([sys.executable, "-c", TWICE, str(scene), kind, str(tmp_path / f"{gl}.npy")],
                          env=env(gl, xvfb_display), capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    if gl == "x11":
        egl = render(tmp_path, "egl", None, "egl")
        assert np.array_equal(np.load(tmp_path / "x11.npy"), egl)


@pytest.mark.parametrize("gl, display, expected", [
    ("vulkan", None, "lighting-explorer: LIGHTING_EXPLORER_GL: expected one of egl, x11, auto, got 'vulkan'\n"),
    ("x11", None, "lighting-explorer: cannot create a headless OpenGL 3.3 context (GLX: "),
])
def test_no_context_is_one_line_and_no_file(tmp_path, gl, display, expected):
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps(SCENE))
    done = subprocess.run([sys.executable, "-m", "app", "render", str(scene), "--out", str(tmp_path / "o.png")],
                          env=env(gl, display), capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and done.stderr.count("\n") == 1, done.stderr
    assert done.stderr.startswith(expected), done.stderr
    assert "docs/platforms.md" in done.stderr or gl == "vulkan"
    assert sorted(os.listdir(tmp_path)) == ["scene.json"]
