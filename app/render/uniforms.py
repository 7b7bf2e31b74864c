"""Writing uniforms: float64 values cast to float32 only here, at upload."""
from __future__ import annotations

import numpy as np
import moderngl

# float32's largest finite value: a huge attenuation coefficient must stay finite
# on the GPU (inf · 0 would be NaN).
FLOAT32_MAX = float(np.finfo(np.float32).max)


def written_values(program: moderngl.Program, values: dict) -> dict:
    """What `set_uniforms(program, values)` writes: the values of the uniforms
    the program has (the compiler optimises unused ones away; moderngl raises
    KeyError for those), per-light arrays trimmed to the program's length."""
    written = {}
    for name, value in values.items():
        try:
            # Not `name in program`: Program has no __contains__, so that walks every member.
            uniform = program[name]
        except KeyError:
            continue
        if isinstance(value, list):
            # A per-light array the compiler trimmed past its last used index.
            value = value[:uniform.array_length]
        written[name] = value
    return written


def set_uniforms(program: moderngl.Program, values: dict) -> None:
    """Write each value to the uniform of that name (see `written_values`).
    Per-light arrays are lists, one entry a light. int, bool and sampler
    uniforms (a texture unit) get int32, unsigned ones uint32, the rest float32."""
    for name, value in written_values(program, values).items():
        program[name].write(_packed(value, program[name].fmt[-1]))


def _packed(value, kind: str) -> bytes:
    """Bytes of `value` for a uniform whose moderngl format ends in `kind`."""
    if kind in "iI":
        return np.asarray(value, dtype=np.int64).astype(np.int32 if kind == "i" else np.uint32).tobytes()
    return as_float32(value)


def as_float32(value) -> bytes:
    """Bytes for a uniform (arrays row after row; see `column_major` for matrices)."""
    array = np.asarray(value, dtype=np.float64)
    return np.clip(array, -FLOAT32_MAX, FLOAT32_MAX).astype(np.float32).tobytes()


def column_major(matrix: np.ndarray) -> np.ndarray:
    """A matrix laid out the way GLSL reads a mat3/mat4 uniform."""
    return np.ascontiguousarray(np.asarray(matrix, dtype=np.float64).T)
