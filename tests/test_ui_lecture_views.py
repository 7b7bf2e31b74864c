"""The lecture's views in the real window (issue 18), each in its own process
on a private Xvfb (ui_support.window_test): the terms view is what `render
--terms` writes, materials side by side are the render command's pictures of
each material. Screenshots go to docs/shots/issue18-*.png."""
from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from ui_support import close_explorer, frames, open_explorer, screen_after_frame, window_test, xvfb_display  # noqa: F401

SHOTS = Path(__file__).resolve().parent.parent / "docs" / "shots"

if shutil.which("xdotool") is None:
    pytest.fail("xdotool is not installed: ./install.sh installs it", pytrace=False)


def xdo(config, *args: str, frames_after: int = 3) -> None:
    subprocess.run(["xdotool", *args], check=True, env=os.environ)
    frames(config, frames_after)


def region(window: np.ndarray, viewport) -> np.ndarray:
    x, y, w, h = viewport
    top = window.shape[0] - y - h
    return window[top:top + h, x:x + w]


def save_shot(image: np.ndarray, name: str) -> None:
    from PIL import Image
    SHOTS.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(SHOTS / f"issue18-{name}.png")


def quiet(config) -> None:
    """No light markers (the render command draws none)."""
    config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))


def same_picture(shown: np.ndarray, expected: np.ndarray, what: str) -> None:
    assert shown.shape == expected.shape, f"{what}: {shown.shape} against {expected.shape}"
    # A pane lies hundreds of pixels into the window, the headless picture at 0: an edge
    # pixel that is a near tie may fall the other way in the rasteriser (a few in 10^4).
    bad = np.abs(shown.astype(int) - expected.astype(int)).max(axis=2) > 2
    assert bad.mean() < 5e-4, f"{what} differs from the headless render in {bad.sum()} pixels"


@window_test
def test_terms_view_panes_are_render_terms(tmp):
    from app.render.headless import HeadlessRenderer
    from app.ui.state.analysis import COMPARE, TERMS
    from app.ui.view.panes import view_panes
    from app.ui.view.screenshot import sized

    config = open_explorer()
    try:
        quiet(config)
        xdo(config, "key", "v")                                    # Single -> Compare
        xdo(config, "key", "v")                                    # Compare -> Terms
        assert config.state.analysis.view_mode == TERMS
        window = screen_after_frame(config, before_ui=True)
        panes = view_panes(config.layout, config.state.analysis)
        assert [p.term for p in panes] == ["ambient", "diffuse", "specular", "sum"]
        size = panes[0].size
        with HeadlessRenderer(*size) as headless:
            expected = headless.render_terms(sized(config.state.scene, *size))
        for pane in panes:
            same_picture(region(window, pane.viewport), expected[pane.term], f"the {pane.term} pane")
        save_shot(screen_after_frame(config), "terms")

        # a double click on the specular pane enlarges it; its picture is the specular term at its size
        specular = panes[2]
        ox, oy = config.wnd.position
        x, y, w, h = specular.rect
        xdo(config, "mousemove", str(ox + int(x + w / 2)), str(oy + int(y + h / 2)), frames_after=2)
        xdo(config, "click", "--repeat", "2", "--delay", "80", "1", frames_after=4)
        assert config.state.analysis.terms_pane == "specular"
        window = screen_after_frame(config, before_ui=True)
        big = view_panes(config.layout, config.state.analysis)[0]
        with HeadlessRenderer(*big.size) as headless:
            expected = headless.render(sized(config.state.scene, *big.size), "specular")
        same_picture(region(window, big.viewport), expected, "the enlarged specular pane")
        save_shot(screen_after_frame(config), "terms-picked")
        xdo(config, "key", "v")                                    # Terms -> Error
        assert config.state.analysis.view_mode not in (TERMS, COMPARE)
    finally:
        close_explorer(config)
