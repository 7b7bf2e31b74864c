"""The features' sockets in the base: what a feature (a folder of app/ui beside
state/, such as analysis or lab) hands the window, so that nothing in the base
imports a feature. A feature's state is plain data: the older features' in
app.ui.state (a UiState field each), a new one's from its Feature.state,
kept in UiState.extras (state.feature(name), state.with_feature(name, value)).
The rest it registers here as a Feature: handlers for its Request
kinds (run by app.ui.state.actions.run_requests), commands (run_command's
names its keys and menu items run), its View-menu items and a window drawn
each frame. app.ui.window.features, the one composition root, registers them
all before the window opens."""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from app.ui.layout import Layout
    from app.ui.state.ui_state import Request, UiState
    from app.ui.widgets import Widgets

Handler = Callable[["UiState", "Request", Any], "UiState"]   # (state, request, host) -> state
Command = Callable[["UiState", str], "UiState"]                # (state, command name) -> state
MenuItems = Callable[["UiState", "Widgets"], "UiState"]
Window = Callable[["UiState", "Widgets", "Layout"], "UiState"]


@dataclass(frozen=True)
class Feature:
    name: str
    state: Callable[[], Any] | None = None   # its state's first value (frozen data): UiState.feature(name)
    handlers: Mapping[str, Handler] = field(default_factory=dict)   # Request kind -> handler
    commands: Mapping[str, Command] = field(default_factory=dict)   # command name -> what it does
    menu: MenuItems | None = None         # its items in the View menu
    menu_separator: bool = False          # a line in the View menu before its items
    window: Window | None = None          # drawn each frame after the status line, before the popups
    help_menu: MenuItems | None = None    # its items in the Help menu (the lecture's figures and tour)
    # The state with the feature left, what it borrowed given back (the tour:
    # the user's own scene): quitting asks about that scene, not a borrowed one.
    leave: Callable[["UiState"], "UiState"] | None = None
    # Where each of its windows docks at first (window title -> "right" or
    # "bottom" of the 3D view: app.ui.docking.PLACES); the user moves them after.
    dock: Mapping[str, str] = field(default_factory=dict)


DOCK_PLACES = ("right", "bottom")   # beside the 3D view, or below it (the dock space's width)
_registered: list[Feature] = []
# The Request kinds the base's own handlers carry out (app.ui.state.actions
# reserves them): run_requests asks the base first, so a feature's handler
# for one of them would never run.
_base_kinds: set[str] = set()


def reserve_base_kinds(*kinds: str) -> None:
    """The base's Request kinds, which no feature may handle (one a feature
    already handles is refused, and nothing is reserved)."""
    claimed = sorted({*kinds} & {kind for feature in _registered for kind in feature.handlers})
    if claimed:
        raise ValueError(f"the base handles {', '.join(claimed)}, which a feature already claims")
    _base_kinds.update(kinds)


def register(*features: Feature) -> None:
    """Add features in the order their menu items and windows appear; one
    registered again under its name replaces the earlier (a re-import)."""
    for feature in features:
        base = sorted(_base_kinds & {*feature.handlers})
        if base:  # the base's handler would shadow it
            raise ValueError(f"feature {feature.name!r}: {', '.join(base)} already handled by the base")
        others = [known for known in _registered if known.name != feature.name]
        taken = {kind for other in others for kind in (*other.handlers, *other.commands)}
        clashes = sorted(taken & {*feature.handlers, *feature.commands})
        if clashes:  # checked before anything changes: one kind, one feature
            raise ValueError(f"feature {feature.name!r}: {', '.join(clashes)} already belong to another feature")
        odd = sorted(f"{title}: {place!r}" for title, place in feature.dock.items() if place not in DOCK_PLACES)
        if odd:
            raise ValueError(f"feature {feature.name!r}: no dock place {', '.join(odd)} (one of {DOCK_PLACES})")
        names = [known.name for known in _registered]
        if feature.name in names:
            _registered[names.index(feature.name)] = feature
        else:
            _registered.append(feature)


def registered() -> tuple[Feature, ...]:
    return tuple(_registered)


def handlers() -> dict[str, Handler]:
    """Every feature's Request handlers, by kind."""
    return {kind: handler for feature in _registered for kind, handler in feature.handlers.items()}


def left_all(state: "UiState") -> "UiState":
    """`state` with every feature that borrows the scene left (Feature.leave)."""
    for feature in _registered:
        state = feature.leave(state) if feature.leave is not None else state
    return state


def dock_places() -> dict[str, str]:
    """Every feature's dockable windows: title -> the place it docks at first."""
    return {title: place for feature in _registered for title, place in feature.dock.items()}


def initial_state(name: str) -> Any:
    """The first state of the feature called `name` (KeyError: none such, or it keeps none)."""
    for feature in _registered:
        if feature.name == name and feature.state is not None:
            return feature.state()
    raise KeyError(f"no registered feature {name!r} keeps a state")


def command(name: str) -> Command | None:
    """The feature command called `name`, if a feature has one."""
    for feature in _registered:
        if name in feature.commands:
            return feature.commands[name]
    return None
