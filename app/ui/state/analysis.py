"""What the speed-against-error tools show, as plain data: the view mode
(one picture, the three shading modes side by side or as a wipe, or the
error heat map), the probed pixel and what was found there, and the error
numbers. Kept in UiState.analysis; the window fills in `probe` and `error`
(they need the mesh and the GPU), panels only read them."""
from __future__ import annotations

from dataclasses import dataclass, field, replace

from app.accuracy.error_stats import ErrorStats
from app.model.probe import Probe
from app.scene.model import MISTAKES, SHADING_MODES, Scene

# What the compare and error views set side by side (app.ui.analysis.contrast).
SHADING, MISTAKE, OPTION = "shading", "mistake", "option"
CONTRASTS = (SHADING, MISTAKE, OPTION)

SINGLE, COMPARE, ERROR = "single", "compare", "error"
VIEW_MODES = (SINGLE, COMPARE, ERROR)
VIEW_LABELS = {SINGLE: "Single", COMPARE: "Compare", ERROR: "Error"}
SIDE_BY_SIDE, WIPE = "side by side", "wipe"
COMPARE_MODES = SHADING_MODES   # one pane per mode, in the scene's order


@dataclass(frozen=True)
class ProbeTarget:
    """A pixel of one pane of the 3D view: column, row (row 0 at the top) in
    a pane of `size` framebuffer pixels."""
    pane: int
    pixel: tuple[int, int]
    size: tuple[int, int]


@dataclass(frozen=True)
class AnalysisState:
    view_mode: str = SINGLE
    compare_layout: str = SIDE_BY_SIDE
    wipe_modes: tuple[str, str] = ("gouraud", "phong")   # left of the divider, right of it
    wipe_split: float = 0.5                              # divider, fraction of the view's width
    error_scale: str = "auto"                            # app.accuracy.error_stats.SCALES
    probe_tool: bool = False                             # left click probes instead of orbiting
    show_window: bool = False                            # the Analysis window (probe numbers, plots)
    probe_at: ProbeTarget | None = None
    probe: Probe | None = field(default=None, compare=False)   # found at probe_at (None: background)
    probed: Scene | None = field(default=None, compare=False)  # the scene probed (a contrast pane's own)
    error: ErrorStats | None = None                      # of the error view's last picture
    contrast: str = SHADING                              # one of CONTRASTS
    contrast_mistake: str = MISTAKES[0]                  # "correct | this mistake"
    contrast_option: str = "specular"                    # "lecture | this option"

    def with_(self, **changes) -> "AnalysisState":
        return replace(self, **changes)

    def cleared_probe(self) -> "AnalysisState":
        return replace(self, probe_at=None, probe=None, probed=None)
