"""The shader lab's text kept across sessions (app.ui.lab.kept): written to
the config folder when it differs from the exact function, removed when it is
the exact function again, set aside (never lost) when unreadable, and put
back in the editor at the next start, to draw once the lab is opened."""
from __future__ import annotations

import numpy as np

from app.ui.lab.kept import kept_text, read_kept, restored, write_kept
from app.ui.state.lab import LabState, exact_lighting
from ui_support import close_explorer, frames, open_explorer, window_test, xvfb_display  # noqa: F401

HALF = exact_lighting().replace("    return clamp(sum, 0.0, 1.0);\n}", "    return clamp(0.5 * sum, 0.0, 1.0);\n}", 1)


def test_only_a_text_other_than_the_exact_function_is_kept():
    assert HALF != exact_lighting()
    assert kept_text(LabState()) is None
    assert kept_text(LabState(text=exact_lighting())) is None
    assert kept_text(LabState(text=HALF)) == HALF


def test_the_kept_file_is_written_removed_and_read(tmp_path):
    path = tmp_path / "shader-lab.glsl"
    assert read_kept(path) == (None, None)  # a first start
    write_kept(HALF, path)
    assert path.read_text(encoding="utf-8") == HALF
    assert read_kept(path) == (HALF, None)
    write_kept(None, path)  # back to the exact function
    assert not path.exists()
    write_kept(None, path)  # and again: nothing to remove is no error
    lab = restored(LabState(), HALF)
    assert (lab.text, lab.show, lab.edited_at) == (HALF, False, 0.0)
    assert restored(LabState(), None) == LabState()


def test_an_unreadable_kept_file_is_set_aside_and_said(tmp_path):
    path = tmp_path / "shader-lab.glsl"
    path.write_bytes(b"vec3 lighting() { \xff }")
    text, message = read_kept(path)
    aside = [p.name for p in tmp_path.iterdir()]
    assert text is None and not path.exists() and len(aside) == 1
    assert aside[0].startswith("shader-lab.glsl.corrupt-")
    assert message.startswith(f"the shader lab's kept text was unusable and was set aside as {aside[0]}: ")
    assert "not UTF-8 text (byte 18)" in message


@window_test
def test_lab_text_kept_across_starts(tmp):
    """The lab text comes back at the next start and draws once opened."""
    from dataclasses import replace
    from test_ui_code_window import open_lab, settle_compile, view_pixels
    from app.ui.state.lab import drawing_text, replaced
    from app.userdirs import lab_text_path

    config = open_explorer()
    try:
        config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))
        exact = view_pixels(config)
        config.state = config.state.with_(lab=replaced(config.state.lab, HALF).with_(show=True))
        settle_compile(config)
        assert drawing_text(config.state.lab) == HALF
        half = view_pixels(config)
        assert not np.array_equal(half, exact)
    finally:
        close_explorer(config)
    assert lab_text_path().read_text(encoding="utf-8") == HALF

    config = open_explorer()
    try:
        assert config.state.lab.text == HALF and not config.state.lab.show
        config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))
        frames(config, 3)
        assert np.array_equal(view_pixels(config), exact), "the kept text drew before the lab was opened"
        assert config.state.lab.good is None  # not compiled while the lab is closed
        lab_window = open_lab(config)
        settle_compile(config)
        assert lab_window.editor.get_text().rstrip("\n") == HALF.rstrip("\n")
        assert drawing_text(config.state.lab) == HALF
        assert np.array_equal(view_pixels(config), half)
        # Reset: the exact function again, and nothing is kept for the next start.
        config.state = config.state.with_(lab=replaced(config.state.lab, exact_lighting()))
        settle_compile(config)
    finally:
        close_explorer(config)
    assert not lab_text_path().exists()
