"""Saving and loading the shader lab's lighting function as a .glsl file:
the Requests the lab's buttons queue (through the file dialogs) and how
app.ui.state.actions carries them out. A file that cannot be read, is not
UTF-8 or is too big is one red status line, and the editor keeps its text."""
from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

from app.scene.jsonfile import write_atomic
from app.ui.state.actions import save_waits, with_suffix
from app.ui.state.lab import replaced
from app.ui.state.ui_state import Request, UiState

SAVE_LIGHTING = "save_lighting"
LOAD_LIGHTING = "load_lighting"
SUFFIX = ".glsl"
MAX_BYTES = 1 << 20   # a lighting function is a few kilobytes; anything this big is the wrong file


def read_lighting(path: str) -> str:
    """The text of a .glsl file; OSError naming the file and what is wrong."""
    size = os.path.getsize(path)
    if size > MAX_BYTES:
        raise OSError(f"{path}: {size} bytes is too big for a lighting function (at most {MAX_BYTES})")
    data = Path(path).read_bytes()
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise OSError(f"{path}: not UTF-8 text (byte {exc.start})") from None


def load_lighting(state: UiState, request: Request, host) -> UiState:
    text = read_lighting(request.path)  # raises before anything changes
    lab = replaced(state.lab, text, file=request.path).with_(show=True)
    return state.with_(lab=lab).report(f"Lighting function: {request.path}")


def save_lighting(state: UiState, request: Request, host) -> UiState:
    request = replace(request, path=with_suffix(request.path, SUFFIX))
    pending = save_waits(state, request, host, SAVE_LIGHTING, "lighting function")
    if pending:
        return pending
    write_atomic(request.path, state.lab.current_text)
    return state.with_(lab=state.lab.with_(file=request.path)).report(f"Saved {request.path}")


LAB_HANDLERS = {SAVE_LIGHTING: save_lighting, LOAD_LIGHTING: load_lighting}
