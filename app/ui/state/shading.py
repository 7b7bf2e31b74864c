"""The shading modes' labels and hints as the window's Shading panel, View
menu, keys 1-3, compare panes and the labels over them use them, by mode
name: views of the one table, app.scene.shading_modes."""
from __future__ import annotations

from app.scene.shading_modes import SHADING_MODE_TABLE

SHADING_LABELS = {mode.name: mode.label for mode in SHADING_MODE_TABLE}
SHADING_HINTS = {mode.name: mode.hint for mode in SHADING_MODE_TABLE}
