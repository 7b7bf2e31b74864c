"""Carrying out an EXPORT_GLSL request: the scene's program written by
app.export.glsl into the chosen folder, asking first before replacing files
there, and whole or not at all: the files are written into a staging folder
beside them and only moved in once every one of them is complete."""
from __future__ import annotations

import os
import shutil
import tempfile
from dataclasses import replace
from pathlib import Path

from app.export.glsl import README, STAGE_FILES, export_glsl
from app.render.variant import Variant
from app.ui.state.ui_state import Confirm, Request, UiState

STAGING_PREFIX = ".lighting-explorer-export-"


def staged_export(scene, folder: Path) -> list[str]:
    """Export into a hidden folder inside `folder`, then move the files in;
    on any error the staging folder goes and `folder` is as it was."""
    folder.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=STAGING_PREFIX, dir=folder))
    try:
        names = [path.name for path in export_glsl(scene, staging)]
        for name in names:  # a rename within one folder: each file is whole or absent
            os.replace(staging / name, folder / name)
        return names
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def would_replace(scene, folder: Path) -> list[str]:
    """The files an export of `scene` writes that already exist in `folder`."""
    geometry = Variant.of(scene).has_geometry_stage
    names = [n for m, n in STAGE_FILES.items() if m != "GEOMETRY_SHADER" or geometry]
    return [name for name in (*names, README) if (folder / name).exists()]


def export_glsl_to(state: UiState, request: Request, host) -> UiState:
    """The handler for app.ui.state.actions: OSError, SceneError, MeshError
    propagate to run_requests, which reports them in red."""
    folder = Path(os.path.expanduser(request.path)).absolute()
    if folder.exists() and not folder.is_dir():
        raise NotADirectoryError(20, "not a folder", str(folder))
    existing = would_replace(state.scene, folder) if folder.is_dir() else []
    if existing and not request.confirmed:
        question = f"{folder} already holds {', '.join(existing)}. Replace them with the current program?"
        return state.with_(confirm=Confirm(question, replace(request, path=str(folder), confirmed=True)))
    names = staged_export(state.scene, folder)
    return state.report(f"Exported GLSL ({state.scene.shading}): {', '.join(names)} in {folder}")
