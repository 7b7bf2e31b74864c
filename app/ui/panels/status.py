"""The status line: GPU frame time and triangle count, always visible, then
the last message (errors in red)."""
from __future__ import annotations

from app.ui.panels.mesh import loading_text
from app.ui.panels.messages import status_message
from app.ui.state.shading import SHADING_LABELS
from app.ui.state.ui_state import UiState, frame_time
from app.ui.widgets import Widgets


WALL_HINT = ("Software GL: timer queries miss the rasterisation (done on worker threads), so this is "
             "the wall time from a frame's start to its swap, averaged over the last 20 frames that drew "
             "the 3D view (an unchanged view is not drawn again)")
GPU_HINT = "GPU time of the 3D and UI passes from GL timer queries, averaged over 20 frames"


def frame_summary(state: UiState) -> str:
    """e.g. 'frame 8.9 ms (wall) | 16,256 triangles | Phong', or while a drag
    draws a level of detail '… | 20,480 of 1,310,720 triangles (within 1.9 levels) | …'."""
    triangles = f"{state.mesh.triangles:,} triangles" if state.mesh else "no mesh"
    if state.stats.level is not None and state.mesh:
        drawn, bound = state.stats.level
        triangles = f"{drawn:,} of {state.mesh.triangles:,} triangles (within {bound:.1f} levels)"
    msaa = f" | MSAA {state.settings.msaa_samples}x" if state.settings.msaa_samples else ""
    return f"{frame_time(state.stats)} | {triangles} | {SHADING_LABELS[state.scene.shading]}{msaa}"


def status_panel(state: UiState, ui: Widgets) -> UiState:
    ui.line(frame_summary(state), dim=True)
    ui.tooltip(WALL_HINT if state.stats.partial else GPU_HINT)
    if state.loading is not None:  # until it is done, the load is the news
        ui.same_line()
        ui.text(f"  {loading_text(state.loading)} (Esc stops)")
    elif state.status.text:
        ui.same_line()
        state = status_message(state, ui)  # whole, or cut with the rest a hover and a click away
    return state
