"""Uniforms baked into GLSL constants, bit for bit.

Each value is cast to float32 exactly as the renderer casts it on upload
(`app.render.uniforms.as_float32`), then written as the shortest decimal that
reads back as that same float32, so the constant the compiler sees is the
value the renderer's uniform held.
"""
from __future__ import annotations

import re

import numpy as np

from app.render.uniforms import as_float32

# `uniform vec3 u_light_diffuse[NUM_LIGHTS];   // comment`
UNIFORM = re.compile(r"^(\s*)uniform\s+(\w+)\s+(\w+)\s*(?:\[\s*([^\]]+?)\s*\])?\s*;(.*)$")
_COMPONENTS = {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4, "mat2": 4, "mat3": 9, "mat4": 16}


def float_literal(x: np.float32) -> str:
    """A GLSL float literal that parses to exactly this float32."""
    text = str(np.float32(x))
    if not np.isfinite(x) or np.float32(float(text)) != np.float32(x):
        raise ValueError(f"no exact GLSL literal for {x!r}")
    return text if any(c in text for c in ".e") else text + ".0"


def value_literal(glsl_type: str, components: np.ndarray) -> str:
    """One value of a float type: `0.5`, `vec3(1.0, 0.0, 0.0)`, `mat3(…)` (column-major)."""
    parts = ", ".join(float_literal(c) for c in components)
    return parts if glsl_type == "float" else f"{glsl_type}({parts})"


def constant_declaration(glsl_type: str, name: str, size: str | None, value) -> str:
    """`const TYPE NAME = …;` (or an array `const TYPE NAME[N] = TYPE[N](…);`)."""
    if glsl_type in ("int", "bool") and size is None:
        literal = str(bool(value)).lower() if glsl_type == "bool" else str(int(value))
        return f"const {glsl_type} {name} = {literal};"
    if glsl_type not in _COMPONENTS:
        raise ValueError(f"cannot bake a uniform of type {glsl_type} ({name})")
    floats = np.frombuffer(as_float32(value), dtype=np.float32).reshape(-1, _COMPONENTS[glsl_type])
    if size is None:
        return f"const {glsl_type} {name} = {value_literal(glsl_type, floats[0])};"
    items = ", ".join(value_literal(glsl_type, row) for row in floats)
    return f"const {glsl_type} {name}[{size}] = {glsl_type}[{size}]({items});"


def bake_uniforms(source: str, values: dict, keep: frozenset[str]) -> str:
    """Every uniform not in `keep` declared as a constant holding its value."""
    lines = []
    for line in source.split("\n"):
        match = UNIFORM.match(line)
        if match is None or match.group(3) in keep:
            lines.append(line)
            continue
        indent, glsl_type, name, size, comment = match.groups()
        if name not in values:
            raise ValueError(f"the frame writes no value for uniform {name}")
        declaration = constant_declaration(glsl_type, name, size, values[name])
        lines.append(indent + declaration + (" " + comment.strip() if comment.strip() else ""))
    return "\n".join(lines)
