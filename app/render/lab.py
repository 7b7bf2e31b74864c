"""The shader lab's programs: the mesh program with a user's lighting function
in place of app/shaders/phong.glsl, compiled per variant like the exact one.

The user's text goes where `#include "phong"` stands, numbered as GLSL
source string 1 (`#line 1 1`), so the compiler's messages name its own lines.
A guard wraps it: the user's `phong` is renamed and the program's `phong`
returns its clamped colour, or NAN_COLOUR where that colour is NaN or
infinite, so no NaN ever reaches a pixel whatever the user writes; every
loop of the user's text stops after LOOP_LIMIT turns in one call
(app.render.lab_loops), which then shows LOOP_STOPPED_COLOUR, so no edit can
keep a draw from ending. A bad
edit is a `LabBuild` with errors and no program; the caller keeps drawing
the last good one.
"""
from __future__ import annotations

import re
from collections import OrderedDict
from dataclasses import dataclass

import moderngl

from app.render.lab_directives import directive_problems
from app.render.lab_loops import (COUNTER, LOOP_LIMIT, LOOP_STOPPED_COLOUR, LoopGuardError, guard_loops,
                                  loop_counter_source)
from app.render.programs import STAGES, LIGHTING_INCLUDE, shader_source, stage_source
from app.render.variant import Variant

USER_SOURCE = 1        # the GLSL source-string number of the user's function
GUARD_SOURCE = 2       # and of the guard written around it
NAN_COLOUR = (1.0, 0.0, 1.0)   # magenta: where the user's function gave NaN or Inf
USER_NAME = "lab_user_phong"   # the user's `phong`, renamed so the guard can call it
USER_LECTURE_NAME = "lab_user_lecture_phong"   # and its `lecture_phong` (the lecture_interpolation mistake)
KEPT_BUILDS = 16       # programs kept (variants × recent texts) before the oldest is released

_DEFINES_PHONG = re.compile(r"\bvec3\s+phong\s*\(")
MISSING_PHONG = "the text must define vec3 phong(vec3 P, vec3 n): the mesh program calls it"
_INCLUDE_LINE = re.compile(rf'^\s*#\s*include\s+"{LIGHTING_INCLUDE}"\s*$')
# Mesa "1:12(5): error: …", NVIDIA "1(12) : error …", and "ERROR: 1:12: …" (others).
_MESSAGE_AT = (re.compile(r"^\s*(\d+):(\d+)\(\d+\):\s*(.*)$"), re.compile(r"^\s*(\d+)\((\d+)\)\s*:\s*(.*)$"),
               re.compile(r"^\s*(?:ERROR|WARNING):\s*(\d+):(\d+):\s*(.*)$"))


@dataclass(frozen=True)
class CompileMessage:
    """One compiler or linker message. `line` is 1-based in the user's
    function, None where the message is not at one of its lines (a link
    error, or a line of the program around it)."""
    line: int | None
    text: str
    error: bool = True


@dataclass(frozen=True)
class LabBuild:
    """The outcome of compiling a lighting function for one variant."""
    program: moderngl.Program | None
    messages: tuple[CompileMessage, ...] = ()

    @property
    def ok(self) -> bool:
        return self.program is not None


def guard(resume_line: int) -> str:
    """The text after the user's function: its `phong` (and, for the
    lecture_interpolation mistake, `lecture_phong`) made safe: the loop
    count reset for the call, the colour checked after it."""
    r, g, b = NAN_COLOUR
    sr, sg, sb = LOOP_STOPPED_COLOUR
    return "\n".join([
        f"#line 1 {GUARD_SOURCE}",
        "#undef phong",
        "#undef lecture_phong",
        "vec3 lab_finite(vec3 c) {",
        f"    if ({COUNTER} > {LOOP_LIMIT}) return vec3({sr:.1f}, {sg:.1f}, {sb:.1f});",
        f"    if (any(isnan(c)) || any(isinf(c))) return vec3({r:.1f}, {g:.1f}, {b:.1f});",
        "    return clamp(c, 0.0, 1.0);",
        "}",
        f"vec3 phong(vec3 P, vec3 n) {{ {COUNTER} = 0; return lab_finite({USER_NAME}(P, n)); }}",
        "#ifdef MISTAKE_LECTURE_INTERPOLATION",
        "vec3 lecture_phong(vec3 N, vec3 V, vec3 L[NUM_LIGHTS], float att_spot[NUM_LIGHTS]) {",
        f"    {COUNTER} = 0;",
        f"    return lab_finite({USER_LECTURE_NAME}(N, V, L, att_spot));",
        "}",
        "#endif",
        f"#line {resume_line} 0",
    ])


def with_lighting(body: str, lighting: str) -> str:
    """`body` (a program file) with the user's lighting function, its loops
    guarded, and its guard in place of each `#include "phong"`; the file's
    own lines keep their numbers. Raises LoopGuardError for a loop the guard
    cannot reach."""
    lines = body.split("\n")
    out = []
    for number, line in enumerate(lines, start=1):
        if not _INCLUDE_LINE.match(line):
            out.append(line)
            continue
        out += [f"#line 1 {GUARD_SOURCE}", loop_counter_source(),
                f"#define phong {USER_NAME}", f"#define lecture_phong {USER_LECTURE_NAME}",
                f"#line 1 {USER_SOURCE}", guard_loops(lighting.rstrip("\n")),
                guard(number + 1)]
    return "\n".join(out)


def lab_stage_sources(lighting: str, variant: Variant, program: str = "mesh") -> dict[str, str]:
    """{moderngl stage argument: source} of `program` with the user's lighting."""
    body = with_lighting(shader_source(program), lighting)
    defines = variant.defines()
    return {arg: stage_source(body, macro, defines) for arg, macro in STAGES.items()
            if variant.has_geometry_stage or arg != "geometry_shader"}


def parse_messages(log: str) -> tuple[CompileMessage, ...]:
    """The compiler's or linker's messages, each at its line of the user's
    function where it names one."""
    messages = []
    for raw in log.splitlines():
        line = raw.strip()
        if not line or set(line) == {"="} or line in ("GLSL Compiler failed", "GLSL Linker failed") \
                or line in ("vertex_shader", "geometry_shader", "fragment_shader", "Program"):
            continue
        messages.append(_message(line.replace(USER_LECTURE_NAME, "lecture_phong").replace(USER_NAME, "phong")))
    return tuple(dict.fromkeys(messages))  # each stage repeats the same message


def _message(line: str) -> CompileMessage:
    for pattern in _MESSAGE_AT:
        match = pattern.match(line)
        if match:
            source, number, text = int(match.group(1)), int(match.group(2)), match.group(3)
            error = not text.lower().startswith("warning")
            if source == USER_SOURCE:
                return CompileMessage(number, text, error)
            # Only an edit can break what compiles with the exact function: say so plainly.
            where = ("the lab's guard around your function" if source == GUARD_SOURCE
                     else f"line {number} outside your function")
            return CompileMessage(None, f"{text} (in {where}: the prelude was broken by the edit)", error)
    return CompileMessage(None, line, not line.lower().startswith("warning"))


class LightingLab:
    """Compiles user lighting functions for the renderer's variants and, once
    `use(source)` made one current, hands the renderer its programs
    (`Renderer.lighting_override`). Builds are cached by (text, variant)."""

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self.source: str | None = None          # the current (last good) lighting function
        self._builds: OrderedDict[tuple[str, Variant], LabBuild] = OrderedDict()
        self.compile_count = 0

    def build(self, lighting: str, variant: Variant) -> LabBuild:
        """Compile `lighting` for `variant` (once per text and variant)."""
        key = (lighting, variant)
        build = self._builds.get(key)
        if build is None:
            build = self._builds[key] = self._compile(lighting, variant)
            self._trim()
        self._builds.move_to_end(key)
        return build

    def _compile(self, lighting: str, variant: Variant) -> LabBuild:
        if not _DEFINES_PHONG.search(lighting):
            return LabBuild(None, (CompileMessage(None, MISSING_PHONG),))
        problems = directive_problems(lighting)
        if problems:  # they would break the program around the text: told at the user's lines
            return LabBuild(None, tuple(CompileMessage(line, text) for line, text in problems))
        self.compile_count += 1
        try:
            program = self.ctx.program(**lab_stage_sources(lighting, variant))
        except moderngl.Error as exc:
            return LabBuild(None, parse_messages(str(exc)) or (CompileMessage(None, str(exc)),))
        except LoopGuardError as exc:
            return LabBuild(None, (CompileMessage(exc.line, str(exc)),))
        except KeyError as exc:  # moderngl's preprocessor: an #include of a name it does not know
            return LabBuild(None, (CompileMessage(None, f"{exc.args[0]} (the lab's text can include "
                                                        f"only {', '.join(sorted(self.ctx.includes))})"),))
        return LabBuild(program)

    def _trim(self) -> None:
        """Release the oldest builds past KEPT_BUILDS, never the current text's."""
        for key in list(self._builds):
            if len(self._builds) <= KEPT_BUILDS:
                return
            if key[0] != self.source:
                released = self._builds.pop(key)
                if released.program is not None:
                    released.program.release()

    @property
    def kept(self) -> int:
        """Builds held (each a program on the GPU, or a failure)."""
        return len(self._builds)

    def use(self, lighting: str | None) -> None:
        """Draw with `lighting` from now on (None: the exact function again)."""
        self.source = lighting

    def program(self, variant: Variant) -> moderngl.Program | None:
        """The current function's program for `variant`; None when there is no
        current function or it does not compile for this variant."""
        if self.source is None:
            return None
        return self.build(self.source, variant).program

    def release(self) -> None:
        for build in self._builds.values():
            if build.program is not None:
                build.program.release()
        self._builds.clear()
