"""The dock space: Dear ImGui's docking over the layout's `dock_rect` (what
the panel column and the bars leave), its central node the 3D view. Each
feature names where its windows dock at first (Feature.dock: "bottom",
under the view, the dock space's whole width, or "right" of the view); the
user can rearrange, float and close them, and ImGui's ini
(app.ui.files.layout_ini) keeps that for the next start. The central node is passthru and takes no docked window, so a docked
window never covers the picture; an empty place is hidden and the view
grows into it. imgui only."""
from __future__ import annotations

from dataclasses import replace

from imgui_bundle import imgui
from imgui_bundle.imgui import internal

from app.ui.layout import Layout
from app.ui.state import features

HOST = "##dock_area"
_rebuild = False   # the dock space had no central node: build the default layout
_DIRECTIONS = {"right": imgui.Dir.right, "bottom": imgui.Dir.down}
# The share of the dock space a place takes when first made: the bottom one
# of the whole height, under the view and the right place (code is wide), the
# right one of the width above it.
SHARES = {"right": 0.36, "bottom": 0.4}
DOCK_FLAGS = imgui.DockNodeFlags_.passthru_central_node | imgui.DockNodeFlags_.no_docking_over_central_node
_HOST_FLAGS = (imgui.WindowFlags_.no_title_bar | imgui.WindowFlags_.no_collapse | imgui.WindowFlags_.no_resize
               | imgui.WindowFlags_.no_move | imgui.WindowFlags_.no_docking | imgui.WindowFlags_.no_saved_settings
               | imgui.WindowFlags_.no_bring_to_front_on_focus | imgui.WindowFlags_.no_nav_focus
               | imgui.WindowFlags_.no_background | imgui.WindowFlags_.no_scrollbar)


def dock_space_id() -> int:
    return internal.im_hash_str("lighting-explorer-dock")   # fixed: the same in every frame and in the ini


def _node(node_id: int):
    return internal.dock_builder_get_node(node_id) if node_id else None


def _central(dock_id: int):
    return internal.dock_builder_get_central_node(dock_id) if _node(dock_id) is not None else None


def _split(node_id: int, place: str) -> tuple[int, int]:
    """(the new node at `place`, the rest) of splitting `node_id`; the central node stays in the rest."""
    _, at_place, rest = internal.dock_builder_split_node_py(node_id, _DIRECTIONS[place], SHARES[place])
    return at_place, rest


def build_default(dock_id: int, size) -> None:
    """The first layout: a place along the bottom, full width, and one right
    of the view above it, with every feature's window docked at its own."""
    internal.dock_builder_remove_node(dock_id)
    internal.dock_builder_add_node(dock_id, internal.DockNodeFlagsPrivate_.dock_space | DOCK_FLAGS)
    internal.dock_builder_set_node_size(dock_id, size)
    bottom, top = _split(dock_id, "bottom")
    right, _ = _split(top, "right")
    nodes = {"right": right, "bottom": bottom}
    for title, place in features.dock_places().items():
        internal.dock_builder_dock_window(title, nodes[place])
    internal.dock_builder_finish(dock_id)


def dock_area(layout: Layout) -> Layout:
    """Lay out this frame's dock space over `layout.dock_rect` (built once
    when no saved layout has one); `layout` with its view the central node."""
    x, y, w, h = layout.dock_rect
    dock_id = dock_space_id()
    global _rebuild
    if _node(dock_id) is None or _rebuild:
        build_default(dock_id, (w, h))
        _rebuild = False
    imgui.set_next_window_pos((x, y))
    imgui.set_next_window_size((w, h))
    imgui.push_style_var(imgui.StyleVar_.window_padding, (0.0, 0.0))
    imgui.push_style_var(imgui.StyleVar_.window_border_size, 0.0)
    imgui.push_style_var(imgui.StyleVar_.window_rounding, 0.0)
    imgui.begin(HOST, None, _HOST_FLAGS)
    imgui.pop_style_var(3)
    # No background behind the places: the docked windows draw their own,
    # and nothing of the host's then reaches the view (app.ui.window.ui_layer).
    imgui.push_style_color(imgui.Col_.window_bg, (0.0, 0.0, 0.0, 0.0))
    imgui.dock_space(dock_id, (0.0, 0.0), DOCK_FLAGS)
    imgui.pop_style_color()
    imgui.end()
    central = _central(dock_id)   # known once DockSpace has laid the tree out, not straight after a load
    if central is None or not central.is_central_node():
        _rebuild = True   # a saved layout without a view: the default one from the next frame
        return layout
    return replace(layout, view=(central.pos.x, central.pos.y, central.size.x, central.size.y))


def _window(title: str):
    """ImGui's window called `title`, or None."""
    return internal.find_window_by_name(title)


def _settings(title: str):
    """ImGui's saved settings of the window `title` (from the loaded layout or
    the default one's dock_builder_dock_window), or None."""
    return internal.find_window_settings_by_id(internal.im_hash_str(title))


def _dock_of(title: str) -> int:
    """The dock node `title` is docked in (or was, when closed), 0 for none."""
    window = _window(title)
    if window is not None:
        return window.dock_id
    settings = _settings(title)
    return settings.dock_id if settings is not None else 0


def first_seen(title: str) -> bool:
    """ImGui knows nothing of the window `title` yet: neither this session nor the saved layout."""
    return _window(title) is None and _settings(title) is None


def place_node(place: str) -> int:
    """The node of `place`: where another window of that place is docked,
    or one split off the central node (a layout saved before the place had
    any window)."""
    dock_id = dock_space_id()
    for title, other in features.dock_places().items():
        node = _node(_dock_of(title)) if other == place else None
        if node is not None and not node.is_central_node():
            return node.id_
    central = _central(dock_id)
    if central is None:
        return 0
    return _split(central.id_, place)[0]


def dockable(title: str) -> bool:
    """`title` is a feature's dockable window (Feature.dock)."""
    return title in features.dock_places()


def dock_first_use(title: str) -> bool:
    """Before `imgui.begin(title)` of a dockable window: one ImGui has never
    seen is docked at its place; whether it was (then the caller sets no
    position: ImGui's SetNextWindowPos would undock it again)."""
    if not first_seen(title):
        return False
    node = place_node(features.dock_places()[title])
    if node:
        imgui.set_next_window_dock_id(node, imgui.Cond_.always)
    return bool(node)


def floating(title: str) -> bool:
    """The dockable window `title` floated last frame (the user dragged it out)."""
    window = _window(title)
    return window is not None and window.dock_id == 0


def is_docked() -> bool:
    """The current window is docked (in the dock space or a floating node)."""
    return imgui.is_window_docked()
