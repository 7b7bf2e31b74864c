"""The code view and the shader lab together, as the window uses them:
drawn after the other panels, in the same ImGui frame, before the 3D pass
(so a compile the lab finishes this frame draws this frame)."""
from __future__ import annotations

from app.ui.code.window import CodeView
from app.ui.lab.host import LabHost
from app.ui.lab.window import LabWindow
from app.ui.state.ui_state import UiState
from app.ui.view.draw import View3D
from app.ui.layout import Layout


class CodeTools:
    def __init__(self, view: View3D, imgui_renderer):
        self.lab_host = LabHost(view.renderer, imgui_renderer)
        self.lab_window = LabWindow(self.lab_host)
        self.code_view = CodeView(view.renderer, imgui_renderer)

    def draw(self, state: UiState, layout: Layout) -> UiState:
        """Edits out of the lab's editor, compiled when due, then the code view
        of the program that now draws."""
        for widgets in (self.lab_window.widgets, self.code_view.widgets):
            widgets.area = layout.float_area  # their windows stay between menu bar and status line
        state = self.lab_window.draw(state, layout)
        state = self.lab_host.update(state, layout.viewport()[2:])
        return self.code_view.draw(state, layout)

    def release(self) -> None:
        self.code_view.release()
        self.lab_host.release()
