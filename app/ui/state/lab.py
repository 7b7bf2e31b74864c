"""The code view's and the shader lab's state. The lab as plain data, and what an edit, a compile and Reset do to
it. The editor's text is `text`; `good` is the last text that compiled,
the one drawing (None: the exact function draws). An edit waits DEBOUNCE_S
of quiet before it is compiled, so typing does not compile every key."""
from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

from app.accuracy.error_stats import ErrorStats

if TYPE_CHECKING:  # UiState holds this: importing it must not load moderngl (panels are tested without GL)
    from app.render.lab import CompileMessage

DEBOUNCE_S = 0.35


@functools.cache
def exact_lighting() -> str:
    """The exact lighting function, app/shaders/phong.glsl (read once: panels compare with it every frame)."""
    from app.render.programs import LIGHTING_INCLUDE, shader_source
    return shader_source(LIGHTING_INCLUDE)


@dataclass(frozen=True)
class CodeState:
    """The code view: whether it is shown."""
    show: bool = False

    def with_(self, **changes) -> "CodeState":
        return replace(self, **changes)


@dataclass(frozen=True)
class LabState:
    show: bool = False
    text: str | None = None                 # the editor's text; None: the exact function, not yet opened
    edited_at: float | None = None          # when the text last changed without being compiled since
    good: str | None = None                 # the last text that compiled (drawing while the lab is open)
    messages: tuple["CompileMessage", ...] = ()   # of the last compile of `text`
    error: ErrorStats | None = None         # edited against exact, of the last measured picture
    file: str | None = None                 # the .glsl file last saved or loaded
    revision: int = 0                       # bumped when the text is replaced from outside the editor

    def with_(self, **changes) -> "LabState":
        return replace(self, **changes)

    @property
    def current_text(self) -> str:
        return exact_lighting() if self.text is None else self.text

    @property
    def failed(self) -> bool:
        return any(m.error for m in self.messages)


def edited(lab: LabState, text: str, now: float) -> LabState:
    """The editor's text after the user typed: compiled once it has been quiet."""
    if text == lab.current_text:
        return lab
    return lab.with_(text=text, edited_at=now)


def replaced(lab: LabState, text: str, file: str | None = None) -> LabState:
    """Text put in from outside the editor (Load, Reset): compiled at once."""
    return lab.with_(text=text, edited_at=0.0, file=file if file is not None else lab.file,
                     revision=lab.revision + 1)


def reset(lab: LabState) -> LabState:
    return replaced(lab, exact_lighting())


def due(lab: LabState, now: float) -> bool:
    """The text waits for a compile and has been quiet long enough."""
    return lab.edited_at is not None and now - lab.edited_at >= DEBOUNCE_S


def compiled(lab: LabState, ok: bool, messages: tuple["CompileMessage", ...]) -> LabState:
    """After compiling `text`: it draws when it compiled, else the last good one keeps drawing."""
    good = lab.current_text if ok else lab.good
    return lab.with_(edited_at=None, messages=messages, good=good)


def drawing_text(lab: LabState) -> str | None:
    """The lighting function the lab draws with (None: the exact one)."""
    if not lab.show or lab.good is None or lab.good == exact_lighting():
        return None
    return lab.good
