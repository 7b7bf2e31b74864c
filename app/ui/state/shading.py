"""The shading modes as the window shows them: one table for the Shading
panel, the View menu, keys 1-3, the compare panes and the labels over them.
The modes themselves (and their order) are app.scene.model.SHADING_MODES."""
from __future__ import annotations

from app.scene.model import SHADING_MODES

SHADING_LABELS = {"flat": "Flat", "gouraud": "Gouraud", "phong": "Phong"}
SHADING_HINTS = {
    "flat": "once per triangle, at its centroid, with the face normal",
    "gouraud": "once per vertex, colours interpolated",
    "phong": "once per pixel, normals interpolated",
}
assert tuple(SHADING_LABELS) == SHADING_MODES == tuple(SHADING_HINTS), "a shading mode without its label"
