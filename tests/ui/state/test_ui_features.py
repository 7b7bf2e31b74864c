"""The features' registry (app.ui.state.features): the composition root
(app.ui.window.features, imported by conftest as by the window) registers
every feature; a new one's menu item, window, handler and command reach the
View menu, compose's window loop, run_requests and run_command without any
base module naming it."""
from __future__ import annotations

from dataclasses import dataclass, replace

import pytest

from app.scene.model import Scene
from app.ui.panels.menu import menu_panel
from app.ui.state import features
from app.ui.state.actions import run_requests
from app.ui.state.commands import run_command
from app.ui.state.features import Feature
from app.ui.state.ui_state import OPEN, UiState
from app.ui.window.features import FEATURES
from ui_support import ScriptedWidgets

TERMS = "show_terms"    # a made-up feature's request kind and command


@pytest.fixture
def registry(monkeypatch):
    """The registry as the app has it, restored after the test."""
    monkeypatch.setattr(features, "_registered", list(features.registered()))
    return features


def test_features_registered_once_in_order():
    """The composition root registers each feature once in menu order."""
    assert [f.name for f in features.registered()] == ["view", "analysis", "world", "lobe", "sweep", "code", "lab",
                                                      "figures", "tour"]
    assert features.registered() == FEATURES
    assert {"reset_camera", "frame_mesh", "save_lighting", "load_lighting", "save_sheet"} <= set(features.handlers())
    assert features.command("view_mode") is not None and features.command("quit") is None


def test_the_view_menu_lists_the_features_items_in_order():
    ui = ScriptedWidgets()
    menu_panel(UiState(scene=Scene()), ui)
    seen = [label for label in ui.seen if isinstance(label, str)]
    order = ["Frame mesh", "Probe tool", "Analysis window", "World view", "Sweep...", "Code view", "Shader lab",
             "Help"]
    assert [seen.index(label) for label in order] == sorted(seen.index(label) for label in order)


def test_a_new_feature_plugs_in_with_one_registration(registry):
    def menu(state, ui):
        return state.ask(TERMS) if ui.menu_item("Terms") else state

    def handler(state, request, host):
        return state.report("terms shown")

    registry.register(Feature("terms", handlers={TERMS: handler},
                              commands={TERMS: lambda state, name: state.report(f"ran {name}")}, menu=menu))
    state = UiState(scene=Scene())
    asked = menu_panel(state, ScriptedWidgets(clicks={"Terms"}))
    assert [r.kind for r in asked.requests] == [TERMS]
    assert run_requests(asked, host=None).status.text == "terms shown"
    assert run_command(state, TERMS).status.text == "ran show_terms"
    registry.register(Feature("terms"))           # registered again: replaced, not added
    assert [f.name for f in registry.registered()].count("terms") == 1 and TERMS not in registry.handlers()


def test_kind_claimed_twice_is_refused(registry):
    """A kind two features claim is refused and changes nothing."""
    before = registry.registered()
    with pytest.raises(ValueError, match="save_lighting already belong"):
        registry.register(Feature("other", handlers={"save_lighting": lambda s, r, h: s}))
    assert registry.registered() == before


def test_a_kind_the_base_handles_is_refused(registry):
    """run_requests asks the base's handlers first: a feature's OPEN handler would never run."""
    before = registry.registered()
    with pytest.raises(ValueError, match="open already handled by the base"):
        registry.register(Feature("other", handlers={OPEN: lambda s, r, h: s, TERMS: lambda s, r, h: s}))
    assert registry.registered() == before and TERMS not in registry.handlers()


def test_the_base_cannot_take_a_kind_a_feature_handles(registry, monkeypatch):
    monkeypatch.setattr(features, "_base_kinds", set(features._base_kinds))
    with pytest.raises(ValueError, match="save_lighting, which a feature already claims"):
        registry.reserve_base_kinds(TERMS, "save_lighting")
    assert TERMS not in features._base_kinds


@dataclass(frozen=True)
class TermsState:
    show: bool = False
    term: str = "ambient"


def test_feature_state_needs_no_field(registry):
    """A new features state lives in uistate without a field of its own."""
    registry.register(Feature("terms", state=TermsState))
    state = UiState(scene=Scene())
    assert state.feature("terms") == TermsState()                      # its first state
    shown = state.with_feature("terms", replace(state.feature("terms"), show=True))
    assert shown.feature("terms") == TermsState(show=True) and state.feature("terms") == TermsState()
    assert shown != state and shown.with_feature("terms", TermsState()) == state.with_feature("terms", TermsState())
    with pytest.raises(KeyError, match="sketch"):
        state.feature("sketch")
