"""The shader lab's panels as (state, widgets) functions: the toolbar
(Save…, Load…, Reset), what is drawing, the compiler's messages, and the
edited function measured against the exact one in 8-bit levels."""
from __future__ import annotations

from app.render.lab import NAN_COLOUR, CompileMessage
from app.render.lab_loops import LOOP_LIMIT, LOOP_STOPPED_COLOUR
from app.ui.lab.files import LOAD_LIGHTING, SAVE_LIGHTING
from app.ui.state.lab import drawing_text, exact_lighting, reset
from app.ui.state.ui_state import CHOOSE, UiState
from app.ui.widgets import Widgets

SAVE, LOAD, RESET = "Save .glsl...", "Load .glsl...", "Reset to exact"


def lab_toolbar(state: UiState, ui: Widgets) -> UiState:
    if ui.button(SAVE):
        state = state.ask(CHOOSE, SAVE_LIGHTING)
    ui.tooltip("Save the function in the editor as a .glsl file")
    ui.same_line()
    if ui.button(LOAD):
        state = state.ask(CHOOSE, LOAD_LIGHTING)
    ui.tooltip("Load a .glsl file into the editor (it compiles at once)")
    ui.same_line()
    if ui.button(RESET):
        state = state.with_(lab=reset(state.lab))
    ui.tooltip("Put the exact lighting function (app/shaders/phong.glsl) back")
    return state


def drawing_line(state: UiState) -> tuple[str, bool]:
    """What draws the frame, and whether that is a problem (red)."""
    lab = state.lab
    if lab.edited_at is not None:
        return "Compiling when you stop typing...", False
    if lab.failed:
        kept = "the last good edit" if drawing_text(lab) is not None else "the exact function"
        return f"Does not compile: {kept} keeps drawing.", True
    if drawing_text(lab) is None:
        return "Drawing the exact function." if lab.current_text == exact_lighting() else "Drawing.", False
    return "Compiled: your function draws the view.", False


def message_text(message: CompileMessage) -> str:
    return f"line {message.line}: {message.text}" if message.line is not None else message.text


def message_rows(ui: Widgets, messages: tuple[CompileMessage, ...]) -> int | None:
    """The messages; one at a line is a selectable: the line clicked, if any."""
    jump = None
    for k, message in enumerate(messages):
        if message.line is None:
            ui.text(message_text(message), error=message.error, dim=not message.error)
        elif ui.selectable(f"{message_text(message)}##message{k}", False):
            jump = message.line
    return jump


def lab_messages(state: UiState, ui: Widgets, variant_messages: tuple[CompileMessage, ...] = ()) -> int | None:
    """What draws and the compiler's messages; the line the user asked to see (clicked), if any."""
    text, bad = drawing_line(state)
    ui.text(text, error=bad)
    jump = message_rows(ui, state.lab.messages)
    if variant_messages and not state.lab.messages:
        ui.text(f"Your function does not compile for {state.scene.shading} shading with these lights: "
                "the exact function draws.", error=True)
        jump = message_rows(ui, variant_messages) or jump
    return jump


def lab_error(state: UiState, ui: Widgets) -> None:
    """The edited program against the exact one (same scene, same shading mode)."""
    stats = state.lab.error
    if stats is None:
        return
    ui.text("Against the exact function, same scene and shading mode (8-bit levels):")
    if stats.covered == 0:
        ui.text("The mesh covers no pixel in both pictures.", dim=True)
        return
    share = 100.0 * stats.covered / max(1, stats.pixels)
    ui.text(f"RMSE {stats.rmse:.3f}   max {stats.max_level}   over {stats.covered} pixels ({share:.0f}% of the view)")
    if stats.max_level == 0:
        ui.text("Pixel for pixel the exact picture.", dim=True)
    r, g, b = (round(255 * c) for c in NAN_COLOUR)
    ui.text(f"Where your function gives NaN or Inf the view shows ({r}, {g}, {b}).", dim=True)
    r, g, b = (round(255 * c) for c in LOOP_STOPPED_COLOUR)
    ui.text(f"Where its loops ran past {LOOP_LIMIT:,} turns in one call, they were stopped: ({r}, {g}, {b}).",
            dim=True)
