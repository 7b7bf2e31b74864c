"""Every key binding and mouse gesture, once. The keyboard handling
(app.ui.view.input), the menu bar's shortcut hints, the Help panel and the key
tables in README.md and docs/gui.md (checked by a test) all read these."""
from __future__ import annotations

import sys
from dataclasses import dataclass

from app.ui.state.shading import SHADING_LABELS

# Which modifier the Ctrl+ shortcuts take: Cmd on macOS, as its users expect
# (the window reports Cmd as Ctrl there: app/ui/window/main.py), Ctrl elsewhere.
SHORTCUT_MODIFIERS = {"darwin": "Cmd"}
PLATFORM_NAMES = {"darwin": "macOS"}
SHORTCUT_MODIFIER = SHORTCUT_MODIFIERS.get(sys.platform, "Ctrl")


@dataclass(frozen=True)
class Binding:
    name: str          # the command it runs (app.ui.state.commands.run_command)
    key: str           # "F12", "Ctrl+O" (Cmd+O on macOS: `shown`), "1"
    description: str

    @property
    def ctrl(self) -> bool:
        return self.key.startswith("Ctrl+")

    @property
    def shift(self) -> bool:
        return "Shift+" in self.key

    def shown(self, modifier: str = SHORTCUT_MODIFIER) -> str:
        """The key as this platform's user presses it."""
        return f"{modifier}+{self.key.removeprefix('Ctrl+')}" if self.ctrl else self.key

    def key_names(self) -> tuple[str, ...]:
        """moderngl-window's key attribute names for it (a digit: the row and the keypad)."""
        bare = self.key.removeprefix("Ctrl+").removeprefix("Shift+")
        return (f"NUMBER_{bare}", f"NUMPAD_{bare}") if bare.isdigit() else (bare.upper(),)


BINDINGS = (
    *(Binding(mode, str(i + 1), f"{label} shading") for i, (mode, label) in enumerate(SHADING_LABELS.items())),
    Binding("screenshot", "F12", "Screenshot of the 3D view (scene embedded)"),
    Binding("reset_camera", "R", "Reset the camera (default view, framed on the mesh)"),
    Binding("frame_mesh", "F", "Frame the mesh from the current direction"),
    Binding("open", "Ctrl+O", "Open a scene, mesh, preset or screenshot"),
    Binding("save_scene", "Ctrl+S", "Save the scene"),
    Binding("undo", "Ctrl+Z", "Undo the last change to the scene (Edit menu: which one)"),
    Binding("redo", "Ctrl+Shift+Z", "Redo the change undone last"),
    Binding("redo", "Ctrl+Y", "Redo (as Ctrl+Shift+Z)"),
    Binding("quit", "Ctrl+Q", "Quit (asks first while the scene has unsaved changes)"),
    Binding("help", "F1", "Show or hide the help (keys and mouse)"),
    Binding("view_mode", "V", "Next view: single, compare (flat | Gouraud | Phong), terms (ambient | diffuse | specular | sum), error map"),
    Binding("probe_tool", "P", "Probe tool on/off: left click probes a point instead of orbiting"),
    Binding("cancel_load", "Escape", "Stop loading a mesh (the one shown stays)"),
)
MOUSE = (
    ("Left drag", "orbit the camera around its target"),
    ("Right or middle drag", "pan"),
    ("Wheel", "zoom"),
    ("Ctrl or Shift + left drag", "move the selected light around the target"),
    ("Alt + left click", "probe the point under the pointer (see the Analysis window)"),
    ("Drag the wipe's divider", "move it (View: Compare as Wipe)"),
    ("Drop a file", "open it (OBJ/PLY/STL/OFF/GLB, scene or preset JSON, our PNGs)"),
)
_BY_NAME = {b.name: b for b in reversed(BINDINGS)}  # a command's first key is the one shown
KEYS_BEGIN, KEYS_END = "<!-- keys: from app/ui/state/keys.py -->", "<!-- end of keys -->"


def key_of(name: str) -> str:
    """The key shown beside a command (in the menu), as this platform says it."""
    return _BY_NAME[name].shown()


def key_command(keys, key, modifiers) -> str | None:
    """The command a key press stands for, or None. keys: the backend's key
    codes (a key it lacks is skipped); Ctrl must match exactly; Shift is ignored
    unless the binding names it (those are tried first: Ctrl+Shift+Z is not Ctrl+Z)."""
    for binding in sorted(BINDINGS, key=lambda b: not b.shift):
        if binding.shift and not getattr(modifiers, "shift", False):
            continue
        if binding.ctrl == bool(modifiers.ctrl) and any(
                getattr(keys, name, None) == key for name in binding.key_names()):
            return binding.name
    return None


def _both_keys(binding: Binding) -> str:
    """`Ctrl+O` (`Cmd+O` on macOS): the docs serve every platform."""
    others = [f"`{binding.shown(modifier)}` on {PLATFORM_NAMES[platform]}"
              for platform, modifier in SHORTCUT_MODIFIERS.items()] if binding.ctrl else []
    return f"`{binding.key}`" + (f" ({', '.join(others)})" if others else "")


def keys_markdown() -> str:
    """The table README.md and docs/gui.md carry between their keys markers."""
    rows = [(_both_keys(b), b.description) for b in BINDINGS] + list(MOUSE)
    cell = lambda text: text.replace("|", "\\|")  # a bare | would split the cell
    return "\n".join([KEYS_BEGIN, "| Input | Action |", "|---|---|",
                      *(f"| {cell(i)} | {cell(a)} |" for i, a in rows), KEYS_END])
