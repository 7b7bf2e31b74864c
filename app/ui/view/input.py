"""Mouse and keyboard in the 3D view, as state changes. The window calls these
only for events ImGui does not want (io.want_capture_mouse / _keyboard)."""
from __future__ import annotations

from dataclasses import dataclass, replace

from app.model.transforms import view_matrix
from app.ui.view import camera as orbit
from app.ui.state.ui_state import UiState

LEFT, RIGHT, MIDDLE = 1, 2, 3  # moderngl-window's button numbers


@dataclass
class MouseDrag:
    """Which gesture the button pressed in the 3D view started: "orbit",
    "pan" or "light" (ctrl/shift + left), or None when no drag is on."""
    mode: str | None = None
    button: int | None = None

    def press(self, button: int, ctrl: bool, shift: bool) -> None:
        if self.mode is not None:
            return  # a second button during a drag changes nothing
        if button == LEFT:
            self.mode = "light" if (ctrl or shift) else "orbit"
        elif button in (RIGHT, MIDDLE):
            self.mode = "pan"
        self.button = button if self.mode else None

    def release(self, button: int) -> None:
        if button == self.button:
            self.mode = self.button = None

    def move(self, state: UiState, dx: float, dy: float, view_height: int) -> UiState:
        """The state after the pointer moved by (dx, dy) window units."""
        scene = state.scene
        if self.mode == "orbit":
            return state.with_(scene=replace(scene, camera=orbit.orbit(scene.camera, dx, dy)))
        if self.mode == "pan":
            return state.with_(scene=replace(scene, camera=orbit.pan(scene.camera, dx, dy, view_height)))
        if self.mode == "light":
            index = min(state.selected_light, len(scene.lights) - 1)
            moved = orbit.drag_light(scene.lights[index], scene.camera, view_matrix(scene.camera), dx, dy)
            lights = tuple(moved if i == index else l for i, l in enumerate(scene.lights))
            return state.with_(scene=replace(scene, lights=lights))
        return state


def scroll(state: UiState, notches: float) -> UiState:
    """Wheel up (positive) zooms in."""
    return state.with_(scene=replace(state.scene, camera=orbit.zoom(state.scene.camera, notches)))
