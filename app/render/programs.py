"""GLSL sources from app/shaders, assembled per variant and compiled once.

Each program file holds all its stages behind `#if defined VERTEX_SHADER …`;
a small prelude of #defines goes right after `#version`, followed by `#line 1`
so compiler messages point at the file's own lines.
"""
from __future__ import annotations

from importlib import resources

import moderngl

GLSL_VERSION = "#version 330 core"
# moderngl's stage argument -> the macro that selects that stage's code in a program file
STAGES = {"vertex_shader": "VERTEX_SHADER", "geometry_shader": "GEOMETRY_SHADER",
           "fragment_shader": "FRAGMENT_SHADER"}


def shader_source(name: str) -> str:
    """The text of app/shaders/<name>.glsl."""
    return resources.files("app.shaders").joinpath(f"{name}.glsl").read_text(encoding="utf-8")


LIGHTING_INCLUDE = "phong"  # the lighting function every mesh program includes (app/shaders/phong.glsl)
STAGE_OF_SHADING = {"flat": "GEOMETRY_SHADER", "gouraud": "VERTEX_SHADER", "phong": "FRAGMENT_SHADER"}


def prelude(stage: str, defines: dict[str, str]) -> list[str]:
    """The lines a stage's source starts with, up to and including `#line 1`."""
    lines = [GLSL_VERSION, f"#define {stage} 1"]
    lines += [f"#define {key} {value}" for key, value in sorted(defines.items())]
    return lines + ["#line 1"]


def stage_source(body: str, stage: str, defines: dict[str, str]) -> str:
    return "\n".join(prelude(stage, defines) + [body])


def stage_defines(stage: str, defines: dict[str, str]) -> list[tuple[str, str]]:
    """(key, value) of each #define of `prelude(stage, defines)`, in its order."""
    return [(stage, "1"), *sorted(defines.items())]


class ProgramCache:
    """Programs compiled once per (file, defines) and kept for the context's life."""

    def __init__(self, ctx: moderngl.Context, includes: tuple[str, ...] = ("phong", "face", "fullscreen", "output")):
        self.ctx = ctx
        self._programs: dict[tuple, moderngl.Program] = {}
        for name in includes:
            ctx.includes[name] = shader_source(name)
        self.compile_count = 0  # for tests: sliders must never recompile

    def get(self, name: str, defines: dict[str, str], geometry: bool = False) -> moderngl.Program:
        key = (name, tuple(sorted(defines.items())), geometry)
        program = self._programs.get(key)
        if program is None:
            program = self._compile(name, defines, geometry)
            self._programs[key] = program
        return program

    def _compile(self, name: str, defines: dict[str, str], geometry: bool) -> moderngl.Program:
        body = shader_source(name)
        stages = {arg: stage_source(body, macro, defines) for arg, macro in STAGES.items()
                  if geometry or arg != "geometry_shader"}
        self.compile_count += 1
        return self.ctx.program(**stages)

    def release(self) -> None:
        for program in self._programs.values():
            program.release()
        self._programs.clear()
