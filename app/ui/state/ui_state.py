"""The window's state as plain, immutable data. Panels are functions from one
UiState to the next; what needs the file system or the GPU they ask for as a
Request, which the window carries out after the frame (app.ui.state.actions)."""
from __future__ import annotations

from dataclasses import dataclass, field, replace

from app.scene.model import Material, MeshSpec, Scene
from app.ui.state import features
from app.ui.state.analysis import AnalysisState
from app.ui.state.sweep import SweepState
from app.ui.state.world import WorldState
from app.ui.state.lab import CodeState, LabState
from app.ui.state.highlight import HighlightOffer
from app.ui.state.history import History
from app.ui.files.settings import Settings

# Request kinds. Paths are absolute; `confirmed` marks a write the user agreed
# may replace an existing file.
OPEN = "open"                    # a scene, mesh, preset or PNG, by its content
OPEN_MESH = "open_mesh"
LOAD_PRESET = "load_preset"      # path of a preset file
SAVE_SCENE = "save_scene"
SAVE_PRESET = "save_preset"
SCREENSHOT = "screenshot"        # path "" = a new name in the screenshots folder
SET_SCREENSHOT_DIR = "set_screenshot_dir"
CHOOSE = "choose"                # open a file dialog; path = the dialog purpose
RESET_CAMERA = "reset_camera"
FRAME_MESH = "frame_mesh"
CANCEL_LOAD = "cancel_load"      # drop the mesh being loaded; the shown one stays
QUIT = "quit"                    # confirmed: the user agreed to lose unsaved changes
EXPORT_GLSL = "export_glsl"      # a folder for mesh.vert, mesh.frag (mesh.geom), README.txt


MAX_MESSAGES = 100  # kept for the Messages window
STARTUP_SUMMARY = "{} start-up files could not be used (set aside where possible): click for every message"


@dataclass(frozen=True)
class Request:
    kind: str
    path: str = ""
    confirmed: bool = False
    include_ui: bool = False     # screenshots: the whole window, panels included
    then: "Request | None" = None  # a scene save: what to do once it is written (quit, open)


@dataclass(frozen=True)
class Status:
    """The status line: the last thing that happened, errors in red."""
    text: str = ""
    error: bool = False


@dataclass(frozen=True)
class MeshInfo:
    """What the mesh panel reports about the loaded mesh."""
    name: str
    triangles: int
    vertices: int
    normals_from_file: bool


@dataclass(frozen=True)
class FrameStats:
    """Times of the last frames, milliseconds: GPU times of the 3D and UI
    passes (GL timer queries), and each frame's wall time from its start to
    its swap. `partial` marks a GL whose timer queries miss work (Mesa's
    llvmpipe rasterises on worker threads outside the query): the wall time
    is the honest number there."""
    scene_ms: float | None = None
    ui_ms: float | None = None
    partial: bool = False
    wall_ms: float | None = None
    level: tuple[int, float] | None = None  # (triangles, bound in levels) of a level of detail drawn; None: the full mesh


def _ms(value: float | None) -> str:
    return "…" if value is None else f"{value:.1f} ms"


def frame_time(stats: FrameStats) -> str:
    """'frame 8.9 ms (wall)' under software GL, else 'GPU 3D 4.1 ms + UI 0.6 ms'."""
    if stats.partial:
        return f"frame {_ms(stats.wall_ms)} (wall)"
    return f"GPU 3D {_ms(stats.scene_ms)} + UI {_ms(stats.ui_ms)}"


@dataclass(frozen=True)
class LoadProgress:
    """A mesh being read off the UI thread, for the status line and the Mesh
    panel: which file, how big, which of the `steps` it is on, for how long."""
    name: str
    size_bytes: int | None
    step: int          # 1-based
    steps: int
    stage: str         # "reading", "preparing", "uploading"
    elapsed_s: float


@dataclass(frozen=True)
class DialogEntry:
    name: str
    is_dir: bool


@dataclass(frozen=True)
class PathDialog:
    """The in-window file chooser, used where no native dialog exists.

    purpose: the Request kind the chosen path goes to (OPEN, SAVE_SCENE, ...).
    mode: "open", "save" or "folder". `entries` lists `listed`; the window
    re-lists when `folder` moves away from it.
    """
    purpose: str
    mode: str
    title: str
    folder: str
    name: str = ""
    extensions: tuple[str, ...] = ()
    entries: tuple[DialogEntry, ...] = ()
    listed: str = ""
    error: str = ""


@dataclass(frozen=True)
class Confirm:
    """A yes/no question; yes issues `request`, no says `cancelled`."""
    question: str
    request: Request
    title: str = "Replace file?"
    yes: str = "Replace"
    cancelled: str = "Nothing was written."
    offers_save: bool = False  # unsaved changes: a Save button saves, then goes on (app.ui.state.commands.save_then)


@dataclass(frozen=True)
class UiState:
    scene: Scene
    settings: Settings = field(default_factory=Settings)
    selected_light: int = 0
    tints: tuple[tuple[str, tuple[float, float, float]], ...] = ()  # last hue per colour, see colour.py
    presets: tuple[tuple[str, str], ...] = ()  # (name, path): shipped then the user's
    # (name, material) of each listed preset that reads: tells a preset from an edit
    preset_materials: tuple[tuple[str, Material], ...] = ()
    mesh: MeshInfo | None = None
    drafts: tuple[tuple[str, float], ...] = ()  # sliders applied on release, while dragged
    scene_path: str | None = None      # the scene file Ctrl+S writes
    scene_path_confirmed: bool = False  # the user agreed to (over)write scene_path
    saved_scene: Scene | None = None   # the scene as last opened or saved (None: the start's)
    quit: bool = False                 # the window closes after this frame
    requests: tuple[Request, ...] = ()
    dialog: PathDialog | None = None
    confirm: Confirm | None = None
    status: Status = field(default_factory=Status)
    stats: FrameStats = field(default_factory=FrameStats)
    show_help: bool = False
    loading: LoadProgress | None = None  # a mesh being loaded; scene.mesh is still the shown one
    session_mesh: MeshSpec | None = None  # the session's mesh while the teapot stands in (app.ui.state.session_mesh)
    messages: tuple[Status, ...] = ()  # every message shown, oldest first (the Messages window)
    show_messages: bool = False
    startup_problems: int = 0  # start-up files found unusable (report_startup)
    analysis: AnalysisState = field(default_factory=AnalysisState)  # compare/error views, probe
    sweep: SweepState = field(default_factory=SweepState)  # the Sweep window (app.ui.sweep)
    world: WorldState = field(default_factory=WorldState)  # the World view and light gizmo (app.ui.world)
    code: CodeState = field(default_factory=CodeState)  # the code view
    lab: LabState = field(default_factory=LabState)     # the shader lab
    highlight_offer: HighlightOffer | None = None  # α to match the highlight after a specular switch
    history: History = field(default_factory=History)  # undo and redo (app.ui.state.history)
    taken_ambients: tuple[tuple[float, float, float], ...] = ()  # lights' La before OpenGL 1.x (model_switch)
    extras: tuple[tuple[str, object], ...] = ()  # (name, state) of features registered with one (feature())

    def with_(self, **changes) -> "UiState":
        return replace(self, **changes)

    def ask(self, kind: str, path: str = "", **options) -> "UiState":
        """This state with one more request queued."""
        return replace(self, requests=(*self.requests, Request(kind, path, **options)))

    @property
    def unsaved(self) -> bool:
        """The scene differs from the one last opened, saved or started with."""
        return self.saved_scene is not None and self.scene != self.saved_scene

    def remembered_tint(self, key: str) -> tuple[float, float, float]:
        return dict(self.tints).get(key, (1.0, 1.0, 1.0))

    def remember_tint(self, key: str, tint) -> "UiState":
        tints = dict(self.tints)
        tints[key] = tuple(tint)
        return replace(self, tints=tuple(sorted(tints.items())))

    def draft(self, key: str, value: float) -> float:
        return dict(self.drafts).get(key, value)

    def with_draft(self, key: str, value: float | None) -> "UiState":
        """Remember (or, with None, forget) a slider's value while it is dragged."""
        drafts = {k: v for k, v in self.drafts if k != key}
        if value is not None:
            drafts[key] = value
        return replace(self, drafts=tuple(sorted(drafts.items())))

    def feature(self, name: str):
        """The state of the registered feature `name` (app.ui.state.features): its first until changed."""
        held = dict(self.extras)
        return held[name] if name in held else features.initial_state(name)

    def with_feature(self, name: str, value) -> "UiState":
        held = dict(self.extras)
        held[name] = value
        return replace(self, extras=tuple(sorted(held.items(), key=lambda item: item[0])))

    def report(self, text: str, error: bool = False) -> "UiState":
        status = Status(text, error)
        messages = (*self.messages, status)[-MAX_MESSAGES:] if text else self.messages
        return replace(self, status=status, messages=messages)

    def report_startup(self, text: str) -> "UiState":
        """A start-up file's problem: kept whole in Messages; once there are
        several the status line counts them, so none hides behind the last."""
        problems = self.startup_problems + 1
        state = replace(self.report(text, True), startup_problems=problems)
        if problems == 1:
            return state
        return state.with_(status=Status(STARTUP_SUMMARY.format(problems), True))
