"""The World view's state, plain data kept in UiState.world: whether its
window is open, its own camera's orbit (around the main camera's target),
and the light gizmo's operation and whether it also shows in the 3D view."""
from __future__ import annotations

from dataclasses import dataclass, replace

MOVE, TURN = "move", "turn"   # the gizmo: translate a light's position, or rotate its direction


@dataclass(frozen=True)
class WorldState:
    show: bool = False
    yaw_deg: float = 35.0      # around the world's y axis, from +z
    pitch_deg: float = 25.0    # above the horizontal
    zoom: float = 1.0          # × the distance that frames the camera and every light
    operation: str = MOVE
    gizmo_in_view: bool = False  # the gizmo in the main 3D view too

    def with_(self, **changes) -> "WorldState":
        return replace(self, **changes)
