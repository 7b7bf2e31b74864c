"""The shading modes, in one table: their names (in the order every list
shows them), the label the window gives each, how a sentence names it, and
where each evaluates the lighting model. Nothing here imports the rest of
app.scene: app.scene.model takes SHADING_MODES from here."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ShadingMode:
    name: str
    label: str    # as a title: the Shading panel, the View menu, keys 1-3, the compare panes
    in_text: str  # inside a sentence: "Ignored in flat shading", "acts in Gouraud and Phong"
    hint: str     # where the model is evaluated


SHADING_MODE_TABLE = (
    ShadingMode("flat", "Flat", "flat", "once per triangle, at its centroid, with the face normal"),
    ShadingMode("gouraud", "Gouraud", "Gouraud", "once per vertex, colours interpolated"),
    ShadingMode("phong", "Phong", "Phong", "once per pixel, normals interpolated"),
)
SHADING_MODES = tuple(mode.name for mode in SHADING_MODE_TABLE)
SHADING_MODE_OF = {mode.name: mode for mode in SHADING_MODE_TABLE}
