"""Carrying out an EXPORT_GLSL request: the scene's program written by
app.export.glsl into the chosen folder, asking first before replacing files
there, and whole or not at all (app.export.folder stages every file and only
then moves them in)."""
from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

from app.export.folder import InTheWay
from app.export.glsl import EXPORT_FILES, export_glsl
from app.ui.state.ui_state import Confirm, Request, UiState


def would_replace(folder: Path) -> list[str]:
    """The files of an earlier export in `folder`: an export replaces each, or
    removes it when this scene's program has no such file (a flat export's
    mesh.geom under a Phong one)."""
    return [name for name in EXPORT_FILES if (folder / name).exists()]


def export_glsl_to(state: UiState, request: Request, host) -> UiState:
    """The handler for app.ui.state.actions: OSError, SceneError, MeshError
    propagate to run_requests, which reports them in red."""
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
