"""File dialogs: the desktop's own through imgui-bundle's portable_file_dialogs
(on Windows the Win32 dialogs, on macOS osascript's, both always there; on
Linux it runs zenity, kdialog, qarma or matedialog where one is installed),
else the in-window chooser (panels/dialogs.py), for which this module lists
folders."""
from __future__ import annotations

import os
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path

from app.scene.materials import presets_dir
from app.ui.lab.files import LOAD_LIGHTING, SAVE_LIGHTING, SUFFIX as LIGHTING_SUFFIX
from app.ui.files.opened import MESH_SUFFIXES, SCENE_SUFFIXES
from app.ui.files.paths import user_presets_dir
from app.ui.figures.state import WRITE_FIGURES
from app.ui.state.ui_state import EXPORT_GLSL
from app.ui.state.sweep import SAVE_SHEET
from app.ui.state.ui_state import (LOAD_PRESET, OPEN, OPEN_MESH, SAVE_PRESET, SAVE_SCENE, SET_SCREENSHOT_DIR,
                          DialogEntry, PathDialog, UiState)

NATIVE_TOOLS = ("zenity", "kdialog", "qarma", "matedialog")
NO_NATIVE_ENV = "LIGHTING_EXPLORER_NO_NATIVE_DIALOGS"  # tests force the in-window chooser


@dataclass(frozen=True)
class Purpose:
    title: str
    mode: str                      # "open", "save" or "folder"
    extensions: tuple[str, ...]


PURPOSES = {
    OPEN: Purpose("Open a scene, mesh, preset or screenshot", "open", (*SCENE_SUFFIXES, *MESH_SUFFIXES)),
    OPEN_MESH: Purpose("Open a mesh", "open", MESH_SUFFIXES),
    LOAD_PRESET: Purpose("Load a material preset", "open", (".json",)),
    SAVE_SCENE: Purpose("Save the scene", "save", (".json",)),
    SAVE_PRESET: Purpose("Save the material as a preset", "save", (".json",)),
    SET_SCREENSHOT_DIR: Purpose("Folder for screenshots", "folder", ()),
    EXPORT_GLSL: Purpose("Folder for the exported GLSL", "folder", ()),
    WRITE_FIGURES: Purpose("Folder for the lecture's figures", "folder", ()),
    SAVE_SHEET: Purpose("Save the sweep sheet", "save", (".png",)),
    SAVE_LIGHTING: Purpose("Save the lighting function", "save", (LIGHTING_SUFFIX,)),
    LOAD_LIGHTING: Purpose("Load a lighting function", "open", (LIGHTING_SUFFIX,)),
}


NATIVE_ALWAYS = ("win32", "darwin")  # platforms whose dialogs need no tool installed


def native_available(platform: str = sys.platform) -> bool:
    if os.environ.get(NO_NATIVE_ENV):
        return False
    return platform in NATIVE_ALWAYS or any(shutil.which(t) for t in NATIVE_TOOLS)


def _recent_folder(state: UiState) -> str:
    for path in state.settings.recent:
        if os.path.isdir(os.path.dirname(path)):
            return os.path.dirname(path)
    return os.getcwd()


def starting_point(state: UiState, purpose: str) -> tuple[str, str]:
    """(folder, file name) a dialog opens at."""
    if purpose == SAVE_SCENE:
        path = state.scene_path or os.path.join(_recent_folder(state), "scene.json")
        return os.path.dirname(path), os.path.basename(path)
    if purpose == SAVE_PRESET:
        user_presets_dir().mkdir(parents=True, exist_ok=True)  # the user's own presets live here
        return str(user_presets_dir()), f"{state.scene.material.name or 'my_material'}.json"
    if purpose == LOAD_PRESET:
        folder = user_presets_dir() if user_presets_dir().is_dir() else presets_dir()
        return str(folder), ""
    if purpose == SAVE_LIGHTING:
        path = state.lab.file or os.path.join(_recent_folder(state), "my_lighting.glsl")
        return os.path.dirname(path), os.path.basename(path)
    if purpose == SET_SCREENSHOT_DIR:
        current = Path(state.settings.screenshot_dir)
        return str(current.parent), current.name
    if purpose == EXPORT_GLSL:  # a new folder named for the variant, inside the usual one
        return _recent_folder(state), f"glsl-{state.scene.shading}"
    if purpose == WRITE_FIGURES:
        return _recent_folder(state), "lecture-figures"
    if purpose == SAVE_SHEET:
        return _recent_folder(state), "sweep.png"
    return _recent_folder(state), ""


def list_folder(folder: str, extensions: tuple[str, ...]) -> tuple[tuple[DialogEntry, ...], str]:
    """(entries, error): folders then matching files, sorted, hidden ones left out."""
    try:
        items = sorted(os.scandir(folder), key=lambda e: e.name.lower())
    except OSError as exc:
        return (), f"cannot list {folder}: {exc.strerror or exc}"
    visible = [e for e in items if not e.name.startswith(".")]
    folders = [DialogEntry(e.name, True) for e in visible if e.is_dir()]
    files = [DialogEntry(e.name, False) for e in visible if e.is_file()
             and (not extensions or e.name.lower().endswith(extensions))]
    return tuple(folders + files), ""


def in_window_dialog(state: UiState, purpose: str) -> PathDialog:
    spec = PURPOSES[purpose]
    folder, name = starting_point(state, purpose)
    return relisted(PathDialog(purpose, spec.mode, spec.title, folder, name, spec.extensions))


def relisted(dialog: PathDialog) -> PathDialog:
    """The dialog with `entries` for its current folder."""
    if dialog.listed == dialog.folder:
        return dialog
    entries, error = list_folder(dialog.folder, dialog.extensions if dialog.mode != "folder" else ())
    if dialog.mode == "folder":
        entries = tuple(e for e in entries if e.is_dir)
    return PathDialog(dialog.purpose, dialog.mode, dialog.title, dialog.folder, dialog.name,
                      dialog.extensions, entries, dialog.folder, error)


class NativeDialog:
    """A running desktop dialog; `poll()` each frame until it answers."""

    def __init__(self, state: UiState, purpose: str):
        from imgui_bundle import portable_file_dialogs as pfd

        spec = PURPOSES[purpose]
        folder, name = starting_point(state, purpose)
        self.purpose = purpose
        filters = [spec.title, " ".join(f"*{e}" for e in spec.extensions)] if spec.extensions else None
        if spec.mode == "folder":
            self._dialog = pfd.select_folder(spec.title, folder)
        elif spec.mode == "save":  # the desktop dialog asks before replacing a file itself
            self._dialog = pfd.save_file(spec.title, os.path.join(folder, name), filters)
        else:
            self._dialog = pfd.open_file(spec.title, folder, filters)

    def poll(self) -> tuple[bool, str | None]:
        """(answered, chosen path or None when cancelled)."""
        if not self._dialog.ready(0):
            return False, None
        result = self._dialog.result()
        if isinstance(result, list):
            result = result[0] if result else ""
        return True, result or None
