"""One table of key bindings (app.ui.state.keys) and one of shading labels
(app.ui.state.shading): the keyboard, the menu, the Help panel, the docs and
the panels all read them."""
from __future__ import annotations

import subprocess
import sys
from types import SimpleNamespace

from app.scene.model import SHADING_MODES, Scene
from app.ui.state.analysis import COMPARE_MODES
from app.ui.panels.help import help_panel
from app.ui.panels.menu import menu_panel
from app.ui.panels.shading import shading_panel
from app.ui.state.keys import _BY_NAME, BINDINGS, MOUSE, key_command, key_of, keys_markdown
from app.ui.state.shading import SHADING_LABELS
from app.ui.state.ui_state import RESET_CAMERA, SCREENSHOT, UiState
from ui_support import ScriptedWidgets
from repo_paths import ROOT

REPO = ROOT
PLAIN, CTRL = SimpleNamespace(ctrl=False), SimpleNamespace(ctrl=True)


def fake_keys() -> SimpleNamespace:
    """Key codes for every name the table uses, numbered in table order."""
    names = [name for binding in BINDINGS for name in binding.key_names()]
    return SimpleNamespace(**{name: code for code, name in enumerate(dict.fromkeys(names), start=100)})


def test_every_binding_is_its_key_and_only_with_its_modifier():
    keys = fake_keys()
    for binding in BINDINGS:
        wanted, other = (CTRL, PLAIN) if binding.ctrl else (PLAIN, CTRL)
        if binding.shift:
            wanted, other = SimpleNamespace(ctrl=binding.ctrl, shift=True), wanted
        for name in binding.key_names():
            assert key_command(keys, getattr(keys, name), wanted) == binding.name, binding
            # Without its Shift a Ctrl+Shift key is the plain Ctrl one's (Ctrl+Z), never its own.
            unshifted = key_command(keys, getattr(keys, name), other)
            assert (unshifted != binding.name) if binding.shift else (unshifted is None), binding
    assert key_command(keys, 1, PLAIN) is None
    assert key_command(keys, keys.NUMPAD_2, PLAIN) == key_command(keys, keys.NUMBER_2, PLAIN) == "gouraud"


def test_a_backend_without_a_key_skips_its_binding():
    keys = SimpleNamespace(F1=7)
    assert key_command(keys, 7, PLAIN) == "help" and key_command(keys, 8, PLAIN) is None


def test_menu_shows_the_tables_keys_and_runs_their_commands():
    state = UiState(scene=Scene())
    ui = ScriptedWidgets()
    menu_panel(state, ui)
    for label, name in (("Open...", "open"), ("Save scene", "save_scene"), ("Screenshot", "screenshot"),
                        ("Reset camera", "reset_camera"), ("Frame mesh", "frame_mesh"),
                        ("Keys and mouse", "help"), ("Probe tool", "probe_tool")):
        assert ui.shortcuts[label] == key_of(name), label
    for mode in SHADING_MODES:
        assert ui.shortcuts[f"{SHADING_LABELS[mode]} shading"] == key_of(mode)
    assert menu_panel(state, ScriptedWidgets(clicks={"Flat shading"})).scene.shading == "flat"
    clicked = menu_panel(state, ScriptedWidgets(clicks={"Reset camera", "Screenshot"}))
    assert [r.kind for r in clicked.requests] == [SCREENSHOT, RESET_CAMERA]
    assert menu_panel(state, ScriptedWidgets(clicks={"Keys and mouse"})).show_help


WINDOW_ITEMS = {  # the View menu's item for each window: whether the state shows it
    "Analysis window": lambda s: s.analysis.show_window,
    "World view": lambda s: s.world.show,
    "Sweep...": lambda s: s.sweep.show,
    "Code view": lambda s: s.code.show,
    "Shader lab": lambda s: s.lab.show,
}


def test_window_menu_items_toggle():
    """Each windows menu item is checked while it is open and closes it."""
    state = UiState(scene=Scene())
    for label, shown in WINDOW_ITEMS.items():
        ui = ScriptedWidgets(clicks={label})
        opened = menu_panel(state, ui)
        assert shown(opened) and label not in ui.selected_items, label
        ui = ScriptedWidgets(clicks={label})
        closed = menu_panel(opened, ui)
        assert label in ui.selected_items, f"{label} is not checked while its window is open"
        assert not shown(closed), f"{label} does not close its window ({ui.seen[-12:]})"


def test_help_lists_every_binding_and_gesture():
    ui = ScriptedWidgets()
    help_panel(UiState(scene=Scene(), show_help=True), ui)
    rows = [(key, text) for kind, key, text in (s for s in ui.seen if s[0] == "key")]
    assert rows == [(b.key, b.description) for b in BINDINGS] + list(MOUSE)


def test_readme_and_gui_doc_carry_the_tables_keys():
    table = keys_markdown()
    assert table.count("\n|") == 2 + len(BINDINGS) + len(MOUSE)  # header, rule, one row each
    for doc in ("README.md", "docs/gui.md"):
        assert table in (REPO / doc).read_text(), f"{doc}: paste the output of app.ui.state.keys.keys_markdown()"


def test_shading_labels_are_one_table_in_the_scenes_order():
    assert tuple(SHADING_LABELS) == SHADING_MODES == COMPARE_MODES
    ui = ScriptedWidgets({"shading": "Gouraud"})
    assert shading_panel(UiState(scene=Scene()), ui).scene.shading == "gouraud"
    assert [key_of(mode) for mode in SHADING_MODES] == ["1", "2", "3"]


def test_the_view_labels_and_probe_arrows_need_no_gl():
    code = ("import sys, app.ui.analysis.labels, app.model.probe_arrows; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'moderngl' or m.startswith('app.render')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=REPO)
    assert out.stdout.strip() == "[]"


def test_undo_and_redo_keys_tell_shift_apart():
    keys = SimpleNamespace(Z=26, Y=25)
    ctrl_shift = SimpleNamespace(ctrl=True, shift=True)
    assert key_command(keys, 26, SimpleNamespace(ctrl=True, shift=False)) == "undo"
    assert key_command(keys, 26, ctrl_shift) == "redo"
    assert key_command(keys, 25, CTRL) == "redo"
    assert key_command(keys, 26, PLAIN) is None
    assert _BY_NAME["redo"].key == "Ctrl+Shift+Z"  # the first of its keys, shown in the Edit menu
