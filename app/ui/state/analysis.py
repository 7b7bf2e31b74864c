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

# What the compare and error views set side by side (app.ui.analysis.contrast):
# VARY is 2–4 panes, one per value of one scene key (materials side by side, α = 3, 10, 100).
SHADING, MISTAKE, OPTION, VARY = "shading", "mistake", "option", "vary"
CONTRASTS = (SHADING, MISTAKE, OPTION, VARY)
VARY_PANES = (2, 3, 4)
CURRENT = "current"   # a material pane showing the scene's own material

# TERMS: the picture as ambient | diffuse | specular | sum (app.model.lighting.TERMS).
SINGLE, COMPARE, TERMS, ERROR = "single", "compare", "terms", "error"
VIEW_MODES = (SINGLE, COMPARE, TERMS, ERROR)
VIEW_LABELS = {SINGLE: "Single", COMPARE: "Compare", TERMS: "Terms", ERROR: "Error"}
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
    vary_key: str = "material"                           # VARY: the scene key each pane sets
    vary_values: tuple = (CURRENT, "emerald", "gold", "chrome")   # one pane each (2–4)
    terms_pane: str | None = None                        # TERMS: the pane enlarged (None: four equal)

    def with_(self, **changes) -> "AnalysisState":
        return replace(self, **changes)

    def cleared_probe(self) -> "AnalysisState":
        return replace(self, probe_at=None, probe=None, probed=None)
