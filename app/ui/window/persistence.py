"""What the window keeps between runs: the scene (the session), the settings,
the shader lab's text and the tool windows' layout (ImGui's ini), each
autosaved every few seconds when changed and at once on closing, with the
window's size and place."""
from __future__ import annotations

from dataclasses import replace

from app.ui.lab.kept import kept_text
from app.ui.files.session import Autosaver
from app.ui.state.session_mesh import session_scene, settled
from app.ui.state.ui_state import UiState
from app.ui.tour.steps import kept_scene


class Persistence:
    def __init__(self, session: Autosaver, settings: Autosaver, lab: Autosaver, layout: Autosaver | None = None):
        self.session, self.settings, self.lab, self.layout = session, settings, lab, layout

    def save(self, state: UiState, now: float | None = None, layout_text: str | None = None) -> UiState:
        """Save what changed (now=None: at once); a failure is a red status
        line. `layout_text`: ImGui's ini, when it asked to be saved."""
        state = settled(state)  # the session's own mesh, while the teapot stands in (session_mesh)
        # while the tour shows its steps, the user's own scene (app.ui.tour.steps.kept_scene)
        kept = ((self.session, session_scene(state.with_(scene=kept_scene(state)))), (self.settings, state.settings),
                (self.lab, kept_text(state.lab)))
        if self.layout is not None and layout_text is not None:
            kept += ((self.layout, layout_text),)
        for saver, value in kept:
            error = saver.maybe_save(value, now) if now is not None else saver.flush(value)
            if error:
                state = state.report(error, True)
        return state

    @staticmethod
    def window_placed(state: UiState, size: tuple, position: tuple) -> UiState:
        """`state` remembering the window's size and place, for the next start."""
        return state.with_(settings=replace(state.settings, window_size=tuple(size), window_position=tuple(position)))
