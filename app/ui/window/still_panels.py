"""Frames without ImGui: while the camera is dragged and nothing the panels
show has changed, the panels' picture that the window keeps in its buffer
(app.ui.window.present) is already this frame's, so the frame draws the 3D
view alone and does not build the panels (about 1 ms of Python a frame, a
tenth of the teapot's orbit frame under llvmpipe).

ImGui's output is a function of what the panels read of the state, of the
input it has queued and of its own state. A frame may leave ImGui out only
when all three are known not to have moved since a frame that built the
panels and found them unchanged:
- the state as the panels read it is the same but for the camera's eye,
  target and up, and no window that shows what those change is open
  (`panels_read_camera`; tests/ui/window/test_ui_still_panels.py checks every side
  panel, each section open, against orbited and panned cameras);
- the only input since then is the pointer moving while the camera is
  dragged (ImGui clears its hover while a button pressed outside its
  windows is held, so the pointer's place changes nothing it draws);
- that frame's draw data equalled the frame's before (no text cursor
  blinking, no layout settling) and drew nothing over the view.
Anything else (a key, a click, a message, the frame time shown changing, a
load or a sweep going on) builds the panels again, and with them every
queued event and the time that passed.
"""
from __future__ import annotations

from dataclasses import fields

from app.scene.model import Camera, Scene
from app.ui.state.analysis import SINGLE
from app.ui.state.ui_state import UiState

# The fields read field by field: a dataclasses.replace of the whole state
# every frame cost a tenth of a millisecond.
_STATE_FIELDS = tuple(f.name for f in fields(UiState) if f.name != "scene")
_SCENE_FIELDS = tuple(f.name for f in fields(Scene) if f.name != "camera")
_CAMERA_FIELDS = tuple(f.name for f in fields(Camera) if f.name not in ("eye", "target", "up"))


def panels_view(state: UiState) -> tuple:
    """What the panels read of `state`, with where the camera is left out
    (its field of view and depth range are kept: the View panel shows them;
    its eye, target and up no side panel shows)."""
    scene, camera = state.scene, state.scene.camera
    return (tuple(getattr(state, name) for name in _STATE_FIELDS),
            tuple(getattr(scene, name) for name in _SCENE_FIELDS),
            tuple(getattr(camera, name) for name in _CAMERA_FIELDS), state.unsaved)


def panels_read_camera(state: UiState) -> bool:
    """A window shows what moving the camera changes: the probe's eye-space
    numbers and labels, the compare and error panes, the World view, the
    light's gizmo, the code view's matrices, the lab's error map, a sweep's
    pictures; or a modal or a mesh load whose look is not the state's alone."""
    analysis = state.analysis
    return (analysis.view_mode != SINGLE or analysis.show_window or analysis.probe_at is not None
            or state.world.show or state.world.gizmo_in_view or state.code.show or state.lab.show
            or state.sweep.show or state.sweep.running or state.dialog is not None
            or state.confirm is not None or state.loading is not None or state.highlight_offer is not None)


class StillPanels:
    """Decides, frame by frame, whether ImGui may be left out (module doc)."""

    def __init__(self):
        self._seen: tuple | None = None  # panels_view of the last frame that built unchanged panels
        self._input = True               # input other than the camera's drag since that frame

    def input(self) -> None:
        """An event ImGui must take in (all but the pointer's move in a camera drag)."""
        self._input = True

    def building(self) -> None:
        """A frame builds the panels: it takes in every event queued so far."""
        self._input = False

    def built(self, before: UiState, after: UiState, unchanged: bool) -> None:
        """The panels were built from `before` and left `after`; `unchanged`:
        their draw data equalled the last frame's and drew nothing over the view."""
        self._seen = None
        if unchanged and not panels_read_camera(before):
            seen = panels_view(before)
            self._seen = seen if panels_view(after) == seen else None

    def may_skip(self, state: UiState, busy: bool) -> bool:
        """This frame's panels would be the last frame's, as far as the state
        and the input seen here tell (the window also asks ImGui's own queue)."""
        return self._seen is not None and not self._input and not busy and panels_view(state) == self._seen
