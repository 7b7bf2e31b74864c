"""Tool windows dock beside and below the 3D view, never over it (issue 21,
item 2): in the real window under Xvfb, with real X drags (xdotool), the
Code view, Shader lab, Sweep, World view and Analysis dock at their places,
none overlaps the view's rectangle, the view shows what the render command
gives for its size, a dragged splitter resizes the view, a window can be
floated and closed, and the layout comes back at the next start; an
unusable layout file is set aside. Positions are ImGui's own (its windows
and dock nodes), the view's the app's Layout."""
from __future__ import annotations

import os
import subprocess
from dataclasses import replace

import numpy as np
import pytest

from test_ui_session import User
from test_ui_window import render_command, view_region
from ui_support import close_explorer, frames, need_xdotool, open_explorer, screen_after_frame, window_box, \
    window_test, xvfb_display  # noqa: F401

TOOLS = {"Code view": "bottom", "Shader lab": "bottom", "Analysis": "right", "Sweep": "bottom", "World view": "right"}


def open_tools(config) -> None:
    s = config.state
    config.state = s.with_(code=s.code.with_(show=True), lab=s.lab.with_(show=True),
                           sweep=s.sweep.with_(show=True), world=s.world.with_(show=True),
                           analysis=s.analysis.with_(show_window=True),
                           settings=replace(s.settings, show_light=False))
    frames(config, 6)


def window(title: str):
    """ImGui's window called `title`."""
    from imgui_bundle import imgui
    found = [w for w in imgui.get_current_context().windows if w.name == title]
    assert found, f"no ImGui window {title!r}"
    return found[0]


def rect_of(found) -> tuple[float, float, float, float]:
    return found.pos.x, found.pos.y, found.size.x, found.size.y


def overlap(a, b) -> float:
    """The area two (x, y, w, h) rectangles share."""
    w = min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0])
    h = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
    return max(0.0, w) * max(0.0, h)


def drawn_textures() -> set[int]:
    """The textures the last frame's draw data samples."""
    from imgui_bundle import imgui
    return {cmd.get_tex_id() for draw_list in imgui.get_draw_data().cmd_lists for cmd in draw_list.cmd_buffer}


def central_rect() -> tuple[float, float, float, float]:
    from imgui_bundle.imgui import internal

    from app.ui.docking import dock_space_id
    node = internal.dock_builder_get_central_node(dock_space_id())
    return node.pos.x, node.pos.y, node.size.x, node.size.y


def tab_centre(found) -> tuple[float, float]:
    """The middle of a docked window's tab in its node's tab bar."""
    bar = found.dock_node.tab_bar
    tab = next(tab for tab in bar.tabs if tab.id_ == found.tab_id)
    return bar.bar_rect.min.x + tab.offset + tab.width / 2, (bar.bar_rect.min.y + bar.bar_rect.max.y) / 2


def close_button(found) -> tuple[float, float]:
    """The middle of a floating window's close button (ImGui puts it at the
    title bar's right end, a font size square inside the frame padding)."""
    from imgui_bundle import imgui
    style, title = imgui.get_style(), found.title_bar_rect()
    size = imgui.get_font_size()
    return title.max.x - style.frame_padding.x - size / 2, title.min.y + style.frame_padding.y + size / 2


def assert_docked_beside_the_view(config) -> None:
    view = config.layout.view_rect
    assert view == pytest.approx(central_rect()), "the view is not the dock space's central node"
    for title, place in TOOLS.items():
        found = window(title)
        assert found.dock_id != 0 and found.dock_node is not None, f"{title} is not docked"
        assert overlap(rect_of(found), view) == 0.0, f"{title} at {rect_of(found)} covers the view {view}"
        x, y, w, h = rect_of(found)
        if place == "right":
            assert x >= view[0] + view[2], f"{title} is not right of the view"
        else:
            assert y >= view[1] + view[3] and x < view[0] + view[2], f"{title} is not under the view"


@window_test
def test_tool_windows_dock_beside_the_view_and_the_layout_is_kept(tmp):
    """Every tool window docked, none over the view (its pixels the render
    command's); a splitter dragged 120 px narrows the view by as much; the
    Code view dragged out by its tab floats, its close button closes it; at
    the next start the view has the width the splitter left it."""
    from PIL import Image

    need_xdotool()
    config = open_explorer()
    try:
        full = config.layout.view_rect
        assert full == config.layout.dock_rect, "with no tool window open the view takes the whole dock space"
        open_tools(config)
        assert_docked_beside_the_view(config)
        view = config.layout.view_rect
        assert view[2] < full[2] and view[3] < full[3], "the right and bottom places did not open"
        assert not config.gui.layer.over_view, "ImGui drew over the view: partial redraw would be off"
        # The picture is not covered: the view's pixels are the render command's for its size.
        from app.ui.view.screenshot import sized
        screen = screen_after_frame(config)
        shown = view_region(config, screen)
        _, _, width, height = config.layout.viewport()
        expected = render_command(sized(config.state.scene, width, height), tmp, "docked")
        Image.fromarray(screen).save(tmp / "docked-window.png")   # docs/shots/issue21-docking.png
        assert shown.shape == expected.shape
        # A covering window would change thousands of pixels; llvmpipe's
        # window and EGL contexts may differ at a single edge pixel.
        differ = (np.abs(shown.astype(int) - expected).max(axis=2) > 2).sum()
        assert differ <= 4, f"{differ} of the docked view's pixels differ from the render by more than 2/255"

        # The splitter between the view and the right place, dragged 120 px left.
        config.widgets.rects = {}
        frames(config, 2)
        user = User(config)
        x, y, w, h = view
        user.drag((x + w + 1, y + h / 2), (x + w + 1 - 120, y + h / 2), steps=8)
        frames(config, 3)
        narrowed = config.layout.view_rect
        assert narrowed[2] == pytest.approx(w - 120, abs=2), f"the view is {narrowed[2]} wide, not {w - 120}"
        assert narrowed[:2] == view[:2] and narrowed[3] == pytest.approx(h)
        assert config.layout.viewport()[2] == pytest.approx(narrowed[2] * config.layout.scale[0], abs=1)
        assert_docked_beside_the_view(config)

        # The Code view floated by dragging its tab into the view, then closed.
        code = window("Code view")
        user.run("mousemove", *(str(int(c + o)) for c, o in zip(tab_centre(code), user.origin)), frames_after=2)
        user.run("mousedown", "1", frames_after=2)
        target = (narrowed[0] + narrowed[2] / 2, narrowed[1] + narrowed[3] / 2)
        start = tab_centre(code)
        for i in range(1, 9):
            user.move(start[0] + (target[0] - start[0]) * i / 8, start[1] + (target[1] - start[1]) * i / 8)
        user.run("mouseup", "1", frames_after=4)
        code = window("Code view")
        assert code.dock_id == 0, "the Code view is still docked"
        assert overlap(rect_of(code), config.layout.view_rect) > 0, "the floated Code view is not where it was dropped"
        assert config.state.code.show
        user.move(*close_button(code))
        user.run("click", "1", frames_after=4)
        assert not config.state.code.show, "the floating Code view's close button did not close it"
        kept_width = config.layout.view_rect[2]
    finally:
        close_explorer(config)
    assert (tmp / "config" / "lighting-explorer" / "layout.ini").exists()

    config = open_explorer()
    try:
        open_tools(config)
        frames(config, 2)
        assert config.layout.view_rect[2] == pytest.approx(kept_width, abs=1), \
            "the moved splitter was not restored at the next start"
        assert window("Code view").dock_id == 0, "the Code view, floated last time, came back docked"
    finally:
        close_explorer(config)


@window_test
def test_a_window_the_saved_layout_does_not_know_docks_beside_those_of_its_place(tmp):
    """A layout saved before a feature's window existed (its section taken
    out of layout.ini): the window, opened, joins a window of its place."""
    import re
    config = open_explorer()
    try:
        open_tools(config)
    finally:
        close_explorer(config)
    path = tmp / "config" / "lighting-explorer" / "layout.ini"
    text = path.read_text()
    for title in ("World view", "Sweep"):
        text = re.sub(rf"\[Window\]\[{title}\]\n(?:[^\[\n][^\n]*\n)*\n?", "", text)
    assert "[Window][Sweep]" not in text and "[Window][Analysis]" in text
    path.write_text(text)
    config = open_explorer()
    try:
        open_tools(config)
        assert_docked_beside_the_view(config)
        assert window("World view").dock_id == window("Analysis").dock_id
        assert window("Sweep").dock_id == window("Code view").dock_id
    finally:
        close_explorer(config)


@window_test
def test_an_unusable_layout_file_is_set_aside_and_the_default_built(tmp):
    folder = tmp / "config" / "lighting-explorer"
    folder.mkdir(parents=True)
    (folder / "layout.ini").write_bytes(b"\xff\xfe not a layout \x00")
    config = open_explorer()
    try:
        assert config.state.status.error and "layout" in config.state.status.text
        assert list(folder.glob("layout.ini.corrupt-*")) and not (folder / "layout.ini").exists()
        open_tools(config)
        assert_docked_beside_the_view(config)
    finally:
        close_explorer(config)


def test_layout_file_reading(tmp_path):
    from app.ui.files.layout_ini import looks_like_ini, read_layout, write_layout

    good = "[Window][Sweep]\nPos=920,21\nDockId=0x00000004,0\n\n[Docking][Data]\nDockSpace ID=0x1 Split=X\n"
    assert looks_like_ini(good)
    assert not looks_like_ini("Pos=1,2\n[Window][Sweep]\n")   # a field before any header
    assert not looks_like_ini("[Window][Sweep]\njust words\n")
    path = tmp_path / "layout.ini"
    assert read_layout(path) == (None, None)   # none yet: no message
    write_layout(good, path)
    assert read_layout(path) == (good, None)
    path.write_text("{\"not\": \"ini\"}")
    text, message = read_layout(path)
    assert text is None and "set aside" in message
    assert not path.exists() and len(list(tmp_path.glob("layout.ini.corrupt-*"))) == 1


def test_a_feature_names_a_dock_place_the_dock_space_has():
    from app.ui.state import features
    from app.ui.window import features as composed  # noqa: F401  (registers every feature)

    with pytest.raises(ValueError, match="no dock place"):
        features.register(features.Feature("odd", dock={"Odd window": "over the view"}))
    assert "odd" not in [f.name for f in features.registered()]
    assert {title: place for title, place in features.dock_places().items() if title in TOOLS} == TOOLS


def test_the_view_is_the_central_node_once_known():
    from app.ui.layout import Layout
    layout = Layout(1280, 720, 20, 24, side_width=380)
    assert layout.view_rect == layout.dock_rect == (380, 20, 900, 676)
    docked = replace(layout, view=(380.0, 20.0, 500.0, 400.0))
    assert docked.view_rect == (380.0, 20.0, 500.0, 400.0) and docked.dock_rect == layout.dock_rect
    assert docked.viewport() == (380, 720 - 420, 500, 400)   # GL: origin bottom left
    assert docked.in_view(879, 419) and not docked.in_view(881, 300) and not docked.in_view(500, 421)


@window_test
def test_the_view_resized_by_a_docking_window_keeps_the_lab_s_heat_map_drawable(tmp):
    """The Shader lab shows its heat map, measured at the view's size; the
    Analysis window docking beside the view narrows it, and the lab's new
    heat map replaces the old one in the frame whose draw data still shows
    the old: the window keeps drawing (it raised KeyError for the texture)."""
    config = open_explorer()
    try:
        s = config.state
        config.state = s.with_(lab=s.lab.with_(show=True), settings=replace(s.settings, show_light=False))
        frames(config, 6)
        x, y, w, h = window_box("Shader lab")
        for _ in range(12):   # its bottom (the heat map) into sight, the wheel below the editor
            config.wnd.mouse_position_event_func(x + w / 2, y + h - 12, 0, 0)
            frames(config, 1)
            config.wnd.mouse_scroll_event_func(0, -1)
            frames(config, 1)
        first = config.code_tools.lab_host.heat_texture()
        assert first is not None and config.state.lab.error is not None
        assert first.glo in drawn_textures(), "the heat map is not on screen: the test would prove nothing"
        wide = config.layout.viewport()[2:]
        config.state = config.state.with_(analysis=config.state.analysis.with_(show_window=True))
        frames(config, 6)
        narrow = config.layout.viewport()[2:]
        assert narrow[0] < wide[0], "the Analysis window did not narrow the view"
        heat = config.code_tools.lab_host.heat_texture()
        assert heat is not first and heat.size[1] != first.size[1], "the heat map was not remade for the new view"
        assert heat.glo in config.gui.renderer._textures and first.glo not in config.gui.renderer._textures
    finally:
        close_explorer(config)
