"""The analysis views drawn by AnalysisView on a headless context into a
window-sized framebuffer: each compare pane is the renderer's picture of that
mode at the pane's size, the wipe shows its two modes either side of the
divider, the error view measures once per scene, the probe is found once per
scene and pixel, and its arrows are drawn."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.scene.model import Light, Material, MeshSpec, Scene
from app.ui.state.analysis import COMPARE, ERROR, WIPE, ProbeTarget
from app.ui.analysis.draw import pane_scene
from app.ui.layout import Layout
from app.ui.view.panes import view_panes
from app.ui.files.settings import Settings
from analysis_support import analysis_state, analysis_views

LAYOUT = Layout(640.0, 360.0, 20.0, 22.0, side_width=190.0)
SCENE = Scene(mesh=MeshSpec("builtin:icosphere:2"), lights=(Light(position=(1.5, 1.0, 2.5)),),
              material=Material((0.05, 0.05, 0.1), (0.3, 0.5, 0.8), (1.0, 1.0, 1.0), 60.0, None))
CLEAR = (0.16, 0.16, 0.17)


@pytest.fixture(scope="module")
def views(gl_context):
    with analysis_views(gl_context, CLEAR, 640, 360) as made:
        yield made


def state_for(**analysis):
    state = analysis_state(SCENE, **analysis)
    return state.with_(settings=Settings(show_light=False, screenshot_dir="/tmp"))


def region(image: np.ndarray, viewport) -> np.ndarray:
    x, y, w, h = viewport
    top = image.shape[0] - y - h
    return image[top:top + h, x:x + w]


def draw(views, state):
    analysis, screen = views
    screen.framebuffer.clear(1.0, 0.0, 1.0, 1.0)        # magenta: anything left undrawn shows
    state = analysis.draw(state, screen.framebuffer, LAYOUT)
    return state, screen.read()


def test_compare_panes_are_each_modes_render(views, pool, monkeypatch):
    finishes = []
    monkeypatch.setattr(views[0].ctx, "finish", lambda: finishes.append(1), raising=False)
    state, image = draw(views, state_for(view_mode=COMPARE))
    monkeypatch.undo()
    panes = view_panes(LAYOUT, state.analysis)
    for pane in panes:
        # Each pane is its mode, the camera stepped back to frame the pane's own aspect.
        expected = pool.render(pane_scene(SCENE, pane, LAYOUT.viewport()[2:]), *pane.size, float_target=False)
        shown = region(image, pane.viewport)
        assert np.abs(shown.astype(int) - expected).max() <= 2, pane.shading
    gap = region(image, (panes[0].viewport[0] + panes[0].viewport[2], 22, 1, 318))
    assert np.all(np.abs(gap.astype(int) - np.round(np.array(CLEAR) * 255)) <= 1)
    assert finishes == []     # the panes are not timed one by one (a finish each stalls the frame)
    flat, gouraud = (region(image, p.viewport) for p in panes[:2])
    assert len(np.unique(flat.reshape(-1, 3), axis=0)) < len(np.unique(gouraud.reshape(-1, 3), axis=0))


def test_wipe_shows_two_modes_split_at_the_divider(views, pool):
    analysis, _ = views
    state = state_for(view_mode=COMPARE, compare_layout=WIPE, wipe_modes=("flat", "phong"), wipe_split=0.4)
    state, image = draw(views, state)
    viewport = LAYOUT.viewport()
    shown = region(image, viewport).astype(int)
    split = round(0.4 * viewport[2])
    left = pool.render(SCENE.with_(shading="flat"), *viewport[2:], float_target=False)
    right = pool.render(SCENE.with_(shading="phong"), *viewport[2:], float_target=False)
    assert np.abs(shown[:, :split - 1] - left[:, :split - 1]).max() <= 2
    assert np.abs(shown[:, split + 1:] - right[:, split + 1:]).max() <= 2
    assert np.all(shown[:, split - 1:split + 1] == 242)          # the divider line
    renders = analysis.wipe.render_count
    draw(views, state.with_(analysis=state.analysis.with_(wipe_split=0.7)))
    assert analysis.wipe.render_count == renders                 # moving the divider re-renders nothing


def test_error_view_measures_once_per_scene(views):
    analysis, _ = views
    state, image = draw(views, state_for(view_mode=ERROR))
    assert state.analysis.error.max_level > 0                    # Phong on icosphere:2 against the sphere
    count = analysis.error_map.update_count
    state, _ = draw(views, state)
    assert analysis.error_map.update_count == count
    gouraud = state.with_(scene=SCENE.with_(shading="gouraud"))
    gouraud, image = draw(views, gouraud)
    assert gouraud.analysis.error.max_level > 20 and analysis.error_map.update_count == count + 1
    assert not np.any(np.all(region(image, LAYOUT.viewport()) == (255, 0, 255), axis=2))


def test_probe_found_once_and_drawn(views):
    analysis, _ = views
    viewport = LAYOUT.viewport()
    centre = (viewport[2] // 2, viewport[3] // 2)
    state = state_for(probe_at=ProbeTarget(0, centre, viewport[2:]))
    plain, before = draw(views, state_for())
    state, image = draw(views, state)
    probe = state.analysis.probe
    assert probe is not None and probe.pixel == centre
    assert np.allclose(probe.normal, [0.0, 0.0, 1.0], atol=0.05)    # the sphere's centre faces the eye
    count = analysis.probe_count
    state, _ = draw(views, state)
    assert analysis.probe_count == count and state.analysis.probe is probe
    changed = ProbeTarget(0, (centre[0] + 20, centre[1]), viewport[2:])
    moved, _ = draw(views, state.with_(analysis=state.analysis.with_(probe_at=changed)))
    assert analysis.probe_count == count + 1 and moved.analysis.probe.pixel == changed.pixel
    arrows = np.any(region(image, viewport) != region(before, viewport), axis=2)
    assert arrows.sum() > 50                                       # the arrows changed pixels
    assert arrows[centre[1] - 2:centre[1] + 3, centre[0] - 2:centre[0] + 3].any()


def test_probe_follows_a_resized_pane(views):
    viewport = LAYOUT.viewport()
    state = state_for(probe_at=ProbeTarget(0, (100, 50), (viewport[2] * 2, viewport[3] * 2)))
    state, _ = draw(views, state)
    assert state.analysis.probe_at == ProbeTarget(0, (50, 25), viewport[2:])


def test_light_markers_in_compare_panes(views):
    state = state_for(view_mode=COMPARE)
    state = state.with_(scene=SCENE.with_(lights=(Light(position=(0.05, 0.3, 2.0)),)))
    with_markers = state.with_(settings=replace(state.settings, show_light=True))
    _, plain = draw(views, state)
    _, marked = draw(views, with_markers)
    assert np.any(plain != marked)
