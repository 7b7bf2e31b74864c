"""Carrying out the requests panels queue: opening, saving, screenshots,
dialogs, the GLSL export. A bad file becomes a red status line and leaves the
state as it was; nothing is replaced without the user's yes; every write is
atomic (app.scene.jsonfile.write_atomic underneath)."""
from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path
from collections.abc import Callable
from typing import Protocol

from app.export.folder import InTheWay
from app.export.glsl import EXPORT_FILES, export_glsl
from app.scene.io import list_presets, save_preset, save_scene
from app.scene.materials import load_preset_file
from app.scene.errors import SceneError
from app.scene.model import Material, MeshSpec
from app.startup_files import read_startup_file
from app.ui.files.opened import USER_ERRORS, open_file
from app.ui.state import features
from app.ui.files.paths import next_screenshot_path, user_presets_dir
from app.ui.files.settings import add_recent
from app.ui.state.ui_state import (CANCEL_LOAD, CHOOSE, EXPORT_GLSL, LOAD_PRESET, OPEN, OPEN_MESH, QUIT,
                                   SAVE_PRESET, SAVE_SCENE, SCREENSHOT, SET_SCREENSHOT_DIR, Confirm, MeshInfo,
                                   Request, UiState)


Finish = Callable[[UiState, MeshInfo], UiState]


class Host(Protocol):
    """What the window provides: everything that needs its GL context."""
    # Calls finish(state, MeshInfo) once the mesh can be drawn: at once (MeshError if it
    # cannot be read), or after loading it off the UI thread, the state meanwhile with
    # `loading` set and the old mesh shown. Any load still pending is dropped first.
    def show_mesh(self, state: UiState, spec: MeshSpec, finish: Finish) -> UiState: ...
    def cancel_loading(self) -> MeshSpec | None: ...
    def mesh_sphere(self, state: UiState) -> tuple[tuple, float]: ...  # world-space bounding sphere
    def view_aspect(self) -> float: ...
    def screenshot(self, state: UiState, path: Path, include_ui: bool) -> None: ...
    def choose(self, state: UiState, purpose: str) -> UiState: ...


def describe(exc: Exception) -> str:
    """One line for the status bar."""
    if isinstance(exc, OSError) and exc.strerror:
        return f"{exc.filename}: {exc.strerror}" if exc.filename else exc.strerror
    return str(exc)


def preset_choices() -> tuple[tuple[str, str], ...]:
    return tuple((name, str(path)) for name, path in list_presets([user_presets_dir()]))


def preset_materials(presets: tuple[tuple[str, str], ...]) -> tuple[tuple[str, Material], ...]:
    """What each listed preset holds. A file that does not read is left out:
    picking it says why."""
    return _read_presets(presets)[0]


def _read_presets(presets):
    """(what each preset that reads holds, messages): a user's preset that does
    not read is set aside through app.startup_files, as every file read at
    start is; a built-in one never is."""
    held, messages, own = [], [], Path(user_presets_dir()).resolve()
    for name, path in presets:
        if Path(path).resolve().parent != own:
            try:
                held.append((name, load_preset_file(Path(path))))
            except SceneError:
                continue
            continue
        material, message = read_startup_file(Path(path), f"preset {name!r}", load_preset_file)
        if material is not None:
            held.append((name, material))
        if message:
            messages.append(message)
    return tuple(held), messages


def with_presets(state: UiState, at_start: bool = False) -> UiState:
    """`state` listing the presets as they are on disk now, with what they hold;
    a user's preset that does not read is set aside and said (at start, each
    as one of the start-up files: UiState.report_startup)."""
    materials, messages = _read_presets(preset_choices())
    if messages:
        materials, _ = _read_presets(preset_choices())  # the list without the files set aside
        if at_start:
            for message in messages:
                state = state.report_startup(message)
        else:
            state = state.report("; ".join(messages), error=True)
    return state.with_(presets=preset_choices(), preset_materials=materials)


def with_suffix(path: str, suffix: str) -> str:
    """`path`, with `suffix` added where it names none."""
    return path if Path(path).suffix else path + suffix


def asks_first(state: UiState, request: Request, what: str) -> UiState | None:
    """The state asking to confirm, if `request` would replace a file unasked."""
    if request.confirmed or not os.path.exists(request.path):
        return None
    question = f"{request.path} exists. Replace it with the current {what}?"
    return state.with_(confirm=Confirm(question, replace(request, confirmed=True)))


def save_waits(state: UiState, request: Request, host: Host, again: str, what: str) -> UiState | None:
    """The state to return instead of saving `what` to `request.path`: a
    folder was chosen, so the chooser (purpose `again`) once more, or a file
    is there, so the question first. None: write it."""
    if os.path.isdir(request.path):
        return host.choose(state, again)
    return asks_first(state, request, what)


def use_mesh(state: UiState, spec: MeshSpec, host: Host, message: str, recent: str | None = None) -> UiState:
    """Show `spec`'s mesh once it is ready (the current one until then), then
    say `message` (and list `recent` among the recent files)."""
    def finish(state: UiState, info: MeshInfo) -> UiState:
        settings = add_recent(state.settings, recent) if recent else state.settings
        return state.with_(scene=replace(state.scene, mesh=spec), mesh=info, settings=settings).report(message)
    return host.show_mesh(state, spec, finish)  # raises before anything changes


def apply_mesh_change(before: UiState, after: UiState, host: Host) -> UiState:
    """A panel changed the mesh spec: keep showing the old mesh until the new
    one is loaded, or undo the change and say why."""
    if after.scene.mesh == before.scene.mesh:
        return after
    spec, kept = after.scene.mesh, after.with_(scene=replace(after.scene, mesh=before.scene.mesh))
    try:
        return use_mesh(kept, spec, host, f"Mesh: {spec.source}")
    except USER_ERRORS as exc:
        return kept.report(describe(exc), True)


def cancel_load(state: UiState, request: Request, host: Host) -> UiState:
    spec = host.cancel_loading()
    if spec is None:
        return state
    return state.with_(loading=None).report(f"Stopped loading {os.path.basename(spec.source)}; the mesh shown stays")


def losing_changes(state: UiState, request: Request, question: str, yes: str) -> UiState | None:
    """The state asking first, if `request` would drop unsaved changes unasked."""
    if request.confirmed or not state.unsaved:
        return None
    return state.with_(confirm=Confirm(question, replace(request, confirmed=True), "Unsaved changes", yes,
                                       "Nothing was lost: the scene is as it was.", offers_save=True))


def open_any(state: UiState, request: Request, host: Host) -> UiState:
    """A mesh, scene, preset or PNG; a file is listed as recent once it is shown."""
    opened = open_file(request.path)
    if opened.kind == "mesh":
        return open_mesh(state, replace(request, path=opened.path), host)
    if opened.kind == "preset":
        return state.with_(scene=replace(state.scene, material=opened.material),
                           settings=add_recent(state.settings, opened.path)).report(
            f"Material: {opened.material.name}")
    pending = losing_changes(state, request, f"The scene has unsaved changes. Open {opened.path} instead?",
                             "Open without saving")
    if pending:
        return pending
    is_scene_file = opened.path.lower().endswith(".json")

    def finish(state: UiState, info: MeshInfo) -> UiState:  # the whole scene, once its mesh is ready
        return state.with_(scene=opened.scene, saved_scene=opened.scene, mesh=info, selected_light=0,
                           session_mesh=None,  # a scene the user opened: its mesh is the session's now
                           settings=add_recent(state.settings, opened.path),
                           scene_path=opened.path if is_scene_file else None,
                           scene_path_confirmed=False).report(f"Opened {opened.path}")
    return host.show_mesh(state, opened.scene.mesh, finish)


def quit_window(state: UiState, request: Request, host: Host) -> UiState:
    # A feature's borrowed scene (the tour's step) is not the user's: theirs,
    # given back first, is the one asked about and saved.
    state = features.left_all(state)
    pending = losing_changes(state, request, "The scene has unsaved changes (Ctrl+S saves them). Quit anyway?",
                             "Quit without saving")
    return pending or state.with_(quit=True)


def open_mesh(state: UiState, request: Request, host: Host) -> UiState:
    path = os.path.abspath(request.path)
    return use_mesh(state, replace(state.scene.mesh, source=path), host, f"Mesh: {path}", recent=path)


def save_scene_to(state: UiState, request: Request, host: Host) -> UiState:
    request = replace(request, path=with_suffix(request.path, ".json"))
    pending = save_waits(state, request, host, SAVE_SCENE, "scene")
    if pending:
        return pending
    save_scene(state.scene, request.path)
    state = state.with_(scene_path=request.path, scene_path_confirmed=True, saved_scene=state.scene,
                        settings=add_recent(state.settings, request.path)).report(f"Saved {request.path}")
    return state if request.then is None else state.with_(requests=(*state.requests, request.then))


def save_preset_to(state: UiState, request: Request, host: Host) -> UiState:
    request = replace(request, path=with_suffix(request.path, ".json"))
    pending = asks_first(state, request, "material")
    if pending:
        return pending
    material = replace(state.scene.material, name=Path(request.path).stem)
    save_preset(material, request.path)
    return with_presets(state.with_(scene=replace(state.scene, material=material))).report(
        f"Saved preset {request.path}")


def load_preset(state: UiState, request: Request, host: Host) -> UiState:
    material = load_preset_file(Path(request.path))
    return state.with_(scene=replace(state.scene, material=material)).report(f"Material: {material.name}")


# File → Export GLSL: the scene's program written by app.export.glsl into the chosen folder, asking
# first before replacing files there, and whole or not at all (app.export.folder stages every file
# and only then moves them in).
def would_replace(folder: Path) -> list[str]:
    """The files of an earlier export in `folder`: an export replaces each, or
    removes it when this scene's program has no such file (a flat export's
    mesh.geom under a Phong one)."""
    return [name for name in EXPORT_FILES if (folder / name).exists()]


def export_glsl_to(state: UiState, request: Request, host) -> UiState:
    """OSError, SceneError, MeshError propagate to run_requests, which reports them in red."""
    folder = Path(os.path.expanduser(request.path)).absolute()
    # A file in the folder's place is refused by export_glsl (app.export.folder), as on the command line.
    existing = would_replace(folder) if folder.is_dir() else []
    if existing and not request.confirmed:
        question = f"{folder} already holds {', '.join(existing)}. Replace them with the current program?"
        return state.with_(confirm=Confirm(question, replace(request, path=str(folder), confirmed=True)))
    try:
        names = [path.name for path in export_glsl(state.scene, folder)]
    except OSError as exc:
        # What is in the way is named itself (DIR/mesh.frag); any other failure
        # names the folder chosen, not the hidden staging folder beside it.
        if not isinstance(exc, InTheWay):
            exc.filename, exc.filename2 = str(folder), None
        raise
    return state.report(f"Exported GLSL ({state.scene.shading}): {', '.join(names)} in {folder}")


def screenshot(state: UiState, request: Request, host: Host) -> UiState:
    folder = Path(state.settings.screenshot_dir)
    folder.mkdir(parents=True, exist_ok=True)
    path = Path(request.path) if request.path else next_screenshot_path(folder)
    pending = asks_first(state, replace(request, path=str(path)), "screenshot")
    if pending:
        return pending
    host.screenshot(state, path, request.include_ui)
    return state.report(f"Screenshot: {path}")


def set_screenshot_dir(state: UiState, request: Request, host: Host) -> UiState:
    Path(request.path).mkdir(parents=True, exist_ok=True)
    settings = replace(state.settings, screenshot_dir=os.path.abspath(request.path))
    return state.with_(settings=settings).report(f"Screenshots go to {settings.screenshot_dir}")


HANDLERS = {
    OPEN: open_any, OPEN_MESH: open_mesh, SAVE_SCENE: save_scene_to, SAVE_PRESET: save_preset_to,
    LOAD_PRESET: load_preset, SCREENSHOT: screenshot, SET_SCREENSHOT_DIR: set_screenshot_dir,
    CHOOSE: lambda state, request, host: host.choose(state, request.path),
    CANCEL_LOAD: cancel_load, QUIT: quit_window, EXPORT_GLSL: export_glsl_to,
}  # and each feature's (app.ui.state.features): camera framing, the lab's files, the sweep's sheet
features.reserve_base_kinds(*HANDLERS)  # a feature's handler for one of these would never run


def run_requests(state: UiState, host: Host) -> UiState:
    """Carry out the queued requests in order; each failure is reported and
    leaves the state as the request found it."""
    pending, state = state.requests, state.with_(requests=())
    for request in pending:
        try:
            state = (HANDLERS.get(request.kind) or features.handlers()[request.kind])(state, request, host)
        except USER_ERRORS as exc:
            state = state.report(describe(exc), error=True)
    return state
