"""What the code view lists: the prelude of the stage where the lighting
runs, exactly as the render core assembles it (app.render.programs.prelude
of Variant.defines), each #define with its reason (app.render.variant
DEFINE_REASONS), then the lighting function the frame's program includes."""
from __future__ import annotations

from dataclasses import dataclass

from app.render.programs import LIGHTING_INCLUDE, STAGE_OF_SHADING, prelude, stage_defines
from app.render.variant import Variant, define_reason


@dataclass(frozen=True)
class DefineLine:
    line: int          # 0-based line of the listing
    key: str           # as in the prelude: NUM_LIGHTS, LIGHT_SUM(P, N, V)…
    value: str
    reason: str


@dataclass(frozen=True)
class Listing:
    text: str
    stage: str                        # VERTEX_SHADER, GEOMETRY_SHADER or FRAGMENT_SHADER
    defines: tuple[DefineLine, ...]
    lighting_line: int                # 0-based line where the lighting function starts


def include_marker(stage: str) -> str:
    """The one line of the listing that is not the program's: it stands for
    the program file's text up to its `#include` of the lighting function."""
    return f'// ... app/shaders/mesh.glsl ({stage}) up to #include "{LIGHTING_INCLUDE}", which is:'


def program_listing(variant: Variant, lighting: str) -> Listing:
    """The listing of the program drawing `variant` with `lighting` as its
    lighting function (app/shaders/phong.glsl, or the shader lab's)."""
    stage = STAGE_OF_SHADING[variant.shading]
    head = prelude(stage, variant.defines())
    pairs = stage_defines(stage, variant.defines())
    # prelude(): "#version", then one "#define" line per pair in this order, then "#line 1"
    defines = tuple(DefineLine(1 + i, key, value, define_reason(key, value)) for i, (key, value) in enumerate(pairs))
    lines = [*head, include_marker(stage)]
    return Listing("\n".join(lines + [lighting.rstrip("\n")]), stage, defines, len(lines))
