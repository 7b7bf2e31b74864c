"""Scripted widgets for the World window's panel (tests/ui/world/test_ui_world.py)."""
from __future__ import annotations

import numpy as np

from analysis_support import ScriptedAnalysisWidgets


class ScriptedWorldWidgets(ScriptedAnalysisWidgets):
    """`moves` {gizmo label: the matrix it returns (a drag of the gizmo)},
    `drag` and `wheel` what the picture reports; records each gizmo call
    (label, view, projection, rect, matrix, operation) and the labels."""

    def __init__(self, edits=None, clicks=(), moves=None, drag=(0.0, 0.0), wheel=0.0, size=(400, 300)):
        super().__init__(edits, clicks)
        self.moves, self.drag, self.wheel, self.size = dict(moves or {}), drag, wheel, size
        self.gizmos, self.world_labels, self.overlays = [], [], []

    def begin_world(self, title, rect): return self.begin_window(title)
    def picture_size(self): return self.size

    def picture(self, label, texture, size):
        self.texture = texture
        return (10.0, 20.0, float(size[0]), float(size[1])), self.drag, self.wheel

    def gizmo(self, label, view, projection, rect, matrix, operation):
        self.gizmos.append((label, view, projection, rect, matrix, operation))
        return self.moves.get(label)

    def world_label(self, x, y, text, colour): self.world_labels.append((x, y, text))
    def begin_overlay(self, rect): self.overlays.append(rect)
    def end_overlay(self): pass


def screen_point(point, view, projection, rect) -> np.ndarray:
    """Where a world point lands in a window rect (x, y, w, h; y down), under view and projection:
    shared by the World window's tests and the user session's gizmo drag (tests/ui/window/)."""
    x, y, w, h = rect
    clip = projection @ view @ np.append(point, 1.0)
    return np.array([x + (clip[0] / clip[3] + 1) * 0.5 * w, y + (1 - clip[1] / clip[3]) * 0.5 * h])
