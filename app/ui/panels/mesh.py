"""Mesh panel: open a file or pick a built-in, crease angle, normalise, and
what was loaded (triangles, vertices, where the normals came from)."""
from __future__ import annotations

import os
from dataclasses import replace

from app.mesh.builtins import PREFIX, normals_origin
from app.ui.state.ui_state import CANCEL_LOAD, CHOOSE, FRAME_MESH, OPEN_MESH, LoadProgress, UiState
from app.ui.widgets import Widgets

BUILTINS = ("teapot", "plane", "cube", "torus", "icosphere")
MAX_ICOSPHERE_LEVEL = 8
DEFAULT_ICOSPHERE_LEVEL = 4
FILE = "(file)"


def released_slider(state: UiState, ui: Widgets, key: str, label: str, value: float,
                    lo: float, hi: float, fmt: str) -> tuple[UiState, float | None]:
    """A slider whose value is applied only when released: each step of a
    crease angle or a subdivision level reloads the mesh. Returns the value
    to apply, or None while it is dragged or untouched."""
    shown = state.draft(key, value)
    moved = ui.slider(label, shown, lo, hi, fmt)
    if ui.committed():
        return state.with_draft(key, None), moved
    return (state.with_draft(key, moved) if moved != shown else state), None


def builtin_picker(state: UiState, ui: Widgets) -> UiState:
    source = state.scene.mesh.source
    name = source[len(PREFIX):].split(":")[0] if source.startswith(PREFIX) else FILE
    options = BUILTINS if name != FILE else (FILE, *BUILTINS)
    chosen = ui.combo("Built-in", options, name)
    if chosen != name and chosen != FILE:
        level = f":{DEFAULT_ICOSPHERE_LEVEL}" if chosen == "icosphere" else ""
        source = f"{PREFIX}{chosen}{level}"
    if source.startswith(PREFIX + "icosphere:"):
        level = int(source.rsplit(":", 1)[1])
        state, picked = released_slider(state, ui, "icosphere", "Subdivision", level, 0,
                                        MAX_ICOSPHERE_LEVEL, "%.0f")
        if picked is not None:
            source = f"{PREFIX}icosphere:{int(round(picked))}"
    if source == state.scene.mesh.source:
        return state
    return state.with_(scene=replace(state.scene, mesh=replace(state.scene.mesh, source=source)))


def preparation(state: UiState, ui: Widgets) -> UiState:
    spec = state.scene.mesh
    state, crease = released_slider(state, ui, "crease", "Crease angle", spec.crease_angle_deg,
                                    0.0, 180.0, "%.0f°")
    ui.tooltip("Where the file has no normals: faces meeting above this angle are not smoothed")
    normalize = ui.checkbox("Normalise (centre, radius 1)", spec.normalize)
    changes = {"normalize": normalize} if normalize != spec.normalize else {}
    if crease is not None and crease != spec.crease_angle_deg:
        changes["crease_angle_deg"] = max(0.0, min(180.0, float(crease)))
    if not changes:
        return state
    state = state.with_(scene=replace(state.scene, mesh=replace(spec, **changes)))
    # Normalising moves and scales the mesh by its own size: frame it where it now is.
    return state.ask(FRAME_MESH) if "normalize" in changes else state


def mesh_facts(state: UiState, ui: Widgets) -> None:
    source = state.scene.mesh.source
    ui.text(source if source.startswith(PREFIX) else os.path.basename(source))
    ui.tooltip(source)
    info = state.mesh
    if info is None:
        ui.text("(not loaded)", dim=True)
        return
    origin = normals_origin(info.name) if info.name.startswith(PREFIX) else \
        "from the file" if info.normals_from_file else "computed"
    ui.text(f"{info.triangles:,} triangles, {info.vertices:,} vertices; normals {origin}", dim=True)


def size_text(size_bytes: int | None) -> str:
    return "" if size_bytes is None else f" ({size_bytes / 1e6:.1f} MB)"


def loading_text(progress: LoadProgress) -> str:
    """e.g. 'Loading bunny.obj (48.2 MB): preparing, 3.4 s'."""
    return f"Loading {progress.name}{size_text(progress.size_bytes)}: {progress.stage}, {progress.elapsed_s:.1f} s"


def loading_rows(state: UiState, ui: Widgets) -> UiState:
    """The load in progress: its steps done so far, and a way to stop it."""
    progress = state.loading
    ui.text(loading_text(progress))
    ui.progress((progress.step - 1) / progress.steps, f"step {progress.step} of {progress.steps}: {progress.stage}")
    if ui.button("Stop loading"):
        state = state.ask(CANCEL_LOAD)
    ui.tooltip("Esc also stops it; the mesh shown stays until a new one is ready")
    return state


def mesh_panel(state: UiState, ui: Widgets) -> UiState:
    if not ui.header("Mesh"):
        return state
    mesh_facts(state, ui)
    if state.loading is not None:
        state = loading_rows(state, ui)
    if ui.button("Open mesh..."):
        state = state.ask(CHOOSE, OPEN_MESH)
    ui.tooltip("OBJ, PLY, STL, OFF, glTF/GLB (or drop a file on the window)")
    state = builtin_picker(state, ui)
    return preparation(state, ui)
