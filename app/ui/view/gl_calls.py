"""The few GL entry points moderngl 5.13 does not reach, from libGL itself
(libglvnd dispatches each to the current context, GLX or EGL): blits between
rectangles, a texture's storage in another format, and a framebuffer
parameter set and read. `gl_calls()` is None where libGL or one of them is missing;
callers then keep to what moderngl does."""
from __future__ import annotations

import ctypes
import ctypes.util
from functools import lru_cache
from types import SimpleNamespace

_UINT, _INT, _POINTER = ctypes.c_uint, ctypes.c_int, ctypes.c_void_p
SIGNATURES = {
    "glBindFramebuffer": [_UINT, _UINT],
    "glBlitFramebuffer": [_INT] * 8 + [_UINT, _UINT],
    "glBindTexture": [_UINT, _UINT],
    "glTexImage2D": [_UINT, _INT, _INT, _INT, _INT, _INT, _UINT, _UINT, _POINTER],
    "glFramebufferParameteri": [_UINT, _UINT, _INT],
    "glGetFramebufferParameteriv": [_UINT, _UINT, ctypes.POINTER(_INT)],
}


@lru_cache(maxsize=1)
def gl_calls() -> SimpleNamespace | None:
    """The functions of SIGNATURES by name without the gl prefix (`calls.BlitFramebuffer`), or None."""
    name = ctypes.util.find_library("GL") or "libGL.so.1"
    try:
        lib = ctypes.CDLL(name)
        functions = {key: getattr(lib, key) for key in SIGNATURES}
    except (OSError, AttributeError):
        return None
    for key, function in functions.items():
        function.argtypes, function.restype = SIGNATURES[key], None
    return SimpleNamespace(**{key[2:]: function for key, function in functions.items()})
