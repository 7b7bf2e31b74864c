"""The Model panel in the real window (pyglet under Xvfb, each test in its own
process, see ui_support.window_test): switched to Blinn (and the highlight
matched by a click), to OpenGL 1.x by its button, and a mistake ticked in the
checklist, the 3D view's pixels equal `lighting-explorer render` of the same
scene within 2/255 each time; the compare view's "correct | this mistake"
panes are the render command's pictures of the two scenes.

Screenshots are left in the test's tmp folder; with
LIGHTING_EXPLORER_SHOTS=docs they are also written there (docs/gui.md's)."""
from __future__ import annotations

import os
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from render_checks import colour_range_3x3
from test_ui_window import bring_into_view, render_command, view_region
from ui_support import ScriptedWidgets, close_explorer, frames, left_click, open_explorer, screen_after_frame, \
    window_test, xvfb_display  # noqa: F401


NO_MODS = type("Mods", (), {"ctrl": False, "shift": False, "alt": False})()


def keep_shot(config, tmp: Path, name: str, for_docs: bool = True) -> None:
    """A whole-window screenshot, the pointer moved off the panels first (no tooltip in it)."""
    from PIL import Image
    x, y, _, _ = config.layout.view_rect
    config.wnd.mouse_position_event_func(x + 5, y + 5, 0, 0)
    frames(config, 2)
    Image.fromarray(screen_after_frame(config)).save(tmp / name)
    folder = os.environ.get("LIGHTING_EXPLORER_SHOTS")
    if folder and for_docs:
        shutil.copy(tmp / name, Path(folder) / name)


def click(config, label: str) -> None:
    """Press and release the left button on a panel widget, through the WindowConfig callbacks."""
    x0, y0, x1, y1 = bring_into_view(config, label)
    left_click(config, (x0 + min(x1, x0 + 40)) / 2, (y0 + y1) / 2)


def assert_view_is_render(config, tmp: Path, name: str) -> np.ndarray:
    from app.ui.view.screenshot import sized
    shown = view_region(config, screen_after_frame(config, before_ui=True))
    _, _, width, height = config.layout.viewport()
    expected = render_command(sized(config.state.scene, width, height), tmp, name)
    assert shown.shape == expected.shape
    difference = np.abs(shown.astype(int) - expected).max(axis=2)
    # A pixel centre on an edge between two flat triangles may go to either
    # (the rasteriser decides, and the window's view sits at an offset); and
    # where a front and a back face meet on the silhouette (the teapot is
    # open, drawn two-sided) their fragments can tie in depth by the shared
    # edge, won by the triangle drawn first: the window draws in vertex-cache
    # order from its second frame, `render` its one frame in the file's order
    # (app/render/draw_order.py). There only, a few pixels may differ.
    edge = colour_range_3x3(expected.astype(np.float64) / 255.0) > 3.0 / 255.0
    assert not (difference > 2)[~edge].any(), f"{name}: the window differs from render inside a face"
    assert (difference > 2).sum() <= 8, f"{name}: {(difference > 2).sum()} edge pixels differ"
    difference = np.where(edge, 0, difference)
    assert difference.max() <= 2, f"{name}: the window differs from render by {difference.max()}/255"
    return expected


@window_test
def test_blinn_opengl1_and_a_mistake_show_what_render_gives(tmp):
    from app.scene.lighting import switch_to_opengl1
    from app.scene.model import Light
    from app.model.output import srgb_encode
    from app.ui.state.analysis import ProbeTarget
    from app.ui.panels.lights import light_panel
    from app.ui.panels.material import material_panel
    from app.ui.panels.model import model_panel
    from app.ui.view.screenshot import sized

    config = open_explorer(size=(1280, 800))
    try:
        # A light from the side and a broad lobe: the mistake below has something to show.
        state = config.state.with_(settings=replace(config.state.settings, show_light=False))
        scene = state.scene.with_(lights=(Light(position=(2.5, 0.6, 0.4)),),
                                  material=replace(state.scene.material, shininess=4.0))
        config.state = state.with_(scene=scene)
        config.widgets.rects = {}
        frames(config, 3)
        lecture = assert_view_is_render(config, tmp, "lecture")

        config.state = model_panel(config.state, ScriptedWidgets({"Specular": "Blinn (N·H)"}))
        frames(config, 3)
        assert config.state.scene.lighting.specular == "blinn" and config.state.scene.material.shininess == 4.0
        blinn = assert_view_is_render(config, tmp, "blinn")
        assert np.abs(blinn.astype(int) - lecture).max() > 10, "Blinn should change the highlight"
        keep_shot(config, tmp, "window_model_blinn.png", for_docs=False)
        click(config, "Match the highlight: α 4 to 16")
        assert config.state.scene.material.shininess == 16.0 and config.state.highlight_offer is None
        assert_view_is_render(config, tmp, "blinn_matched")

        before = config.state.scene
        click(config, "OpenGL 1.x")
        expected, note = switch_to_opengl1(before)
        assert config.state.scene == expected and config.state.status.text.startswith(note.removesuffix("."))
        assert config.state.scene.lights[0].ambient == (0.0, 0.0, 0.0)
        assert_view_is_render(config, tmp, "opengl1")

        # A broad lobe (typed α = 2) leaks far onto the unlit side.
        config.state = material_panel(config.state, ScriptedWidgets({"Shininess α": 2.0}))
        click(config, "Specular on the unlit side##mistake.specular_everywhere")
        assert config.state.scene.lighting.mistakes == ("specular_everywhere",)
        mistaken = assert_view_is_render(config, tmp, "specular_everywhere")
        _, _, width, height = config.layout.viewport()
        correct_scene = config.state.scene.with_(lighting=replace(config.state.scene.lighting, mistakes=()))
        correct = render_command(sized(correct_scene, width, height), tmp, "correct")
        assert np.abs(mistaken.astype(int) - correct).max() > 10, "the mistake should show on the unlit side"
        keep_shot(config, tmp, "window_model_mistake.png", for_docs=False)

        # Flat shading greys the mistakes that cannot act there; a soft spot, sRGB
        # and dither through the panels (the pattern is indexed from the view's
        # corner, wherever the view sits in the window); the probe's new rows.
        click(config, "Normal not renormalised##mistake.no_renormalize")
        config.wnd.key_event_func(config.wnd.keys.NUMBER_1, config.wnd.keys.ACTION_PRESS, NO_MODS)
        config.wnd.key_event_func(config.wnd.keys.NUMBER_1, config.wnd.keys.ACTION_RELEASE, NO_MODS)
        frames(config, 2)
        assert config.state.scene.shading == "flat"
        spot = Light(type="spot", position=(0.4, 2.0, 2.0), direction=(-0.2, -0.8, -0.8), cutoff_deg=25.0)
        config.state = config.state.with_(scene=config.state.scene.with_(lights=(spot,)))
        config.state = light_panel(config.state, ScriptedWidgets({"Soft edge##light0": 10.0}))
        config.state = model_panel(config.state, ScriptedWidgets({"Output": "sRGB", "Dither (8x8 Bayer)": True}))
        lighting = config.state.scene.lighting
        assert (lighting.output, lighting.dither, config.state.scene.lights[0].edge_deg) == ("srgb", True, 10.0)
        assert set(lighting.mistakes) == {"specular_everywhere", "no_renormalize"}   # kept while greyed
        frames(config, 3)
        assert_view_is_render(config, tmp, "flat_srgb_dither")
        x, y, w, h = config.layout.viewport()
        config.state = config.state.with_(analysis=config.state.analysis.with_(
            show_window=True, probe_at=ProbeTarget(0, (w // 2, h // 2 - 40), (w, h))))
        frames(config, 6)
        probe = config.state.analysis.probe
        assert probe is not None and probe.written == pytest.approx(srgb_encode(probe.colour))
        bring_into_view(config, "Affine (screen-space) interpolation##mistake.affine_interpolation")
        keep_shot(config, tmp, "window_model.png")
    finally:
        close_explorer(config)


@window_test
def test_compare_view_correct_against_a_mistake(tmp):
    from app.scene.model import Camera, Light, Lighting, Transform
    from app.ui.analysis.contrast import MISTAKE, mistake_pair
    from app.ui.analysis.draw import pane_scene
    from app.ui.state.analysis import COMPARE, ERROR
    from app.ui.view.panes import view_panes
    from app.ui.view.screenshot import sized

    config = open_explorer(size=(1280, 800), mesh="builtin:icosphere:3")
    try:
        # A sphere stretched along a tilted axis (docs/lighting-model.md's picture of this mistake).
        state = config.state.with_(settings=replace(config.state.settings, show_light=False))
        scene = state.scene.with_(shading="phong", camera=Camera(eye=(0.0, 0.0, 6.0)),
                                  transform=Transform(rotate_deg=(0.0, 0.0, 35.0), scale=(1.6, 0.6, 0.8)),
                                  lights=(Light(type="directional", direction=(-0.3, -1.0, -0.6)),),
                                  lighting=Lighting(mistakes=("model_view_normals",)))
        analysis = state.analysis.with_(view_mode=COMPARE, contrast=MISTAKE, contrast_mistake="model_view_normals")
        config.state = state.with_(scene=scene, analysis=analysis)
        config.widgets.rects = {}
        frames(config, 3)
        bring_into_view(config, "Mistake")          # the View panel's rows, for the screenshot
        window = screen_after_frame(config, before_ui=True)
        panes = view_panes(config.layout, config.state.analysis)
        assert len(panes) == 2
        pictures = []
        for pane, side in zip(panes, mistake_pair(scene, "model_view_normals")):
            x, y, w, h = pane.viewport
            top = window.shape[0] - y - h
            shown = window[top:top + h, x:x + w].astype(int)
            framed = pane_scene(side, pane, tuple(config.layout.viewport()[2:]))  # framed for the pane's aspect
            expected = render_command(sized(framed, w, h), tmp, f"side{pane.side}")
            assert np.abs(shown - expected).max() <= 2, f"side {pane.side} differs from the render command"
            pictures.append(shown)
        assert np.abs(pictures[0] - pictures[1]).max() > 20, "model_view_normals should move the light"
        keep_shot(config, tmp, "window_compare_mistake.png")

        config.state = config.state.with_(analysis=config.state.analysis.with_(view_mode=ERROR, error_scale="16"))
        frames(config, 4)
        bring_into_view(config, "Measure")
        stats = config.state.analysis.error
        assert stats is not None and stats.max_level > 10
        keep_shot(config, tmp, "window_error_mistake.png")
    finally:
        close_explorer(config)
