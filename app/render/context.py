"""The one place headless GL contexts are made.

Which kind is tried, in order (LIGHTING_EXPLORER_GL, default auto):
- egl: a standalone EGL context (Linux; Mesa's llvmpipe where there is no GPU);
- x11: the platform's own standalone context, GLX on Linux (needs an X
  display, e.g. Xvfb); moderngl's default backend, which is WGL on Windows
  and CGL on macOS;
- auto: EGL, then the platform's own.
docs/platforms.md says which path serves which system.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
import weakref
from functools import lru_cache

import moderngl

ENV = "LIGHTING_EXPLORER_GL"
# moderngl's backend names: None is the platform's default (x11 = GLX on Linux).
BACKENDS = {"egl": ("egl",), "x11": (None,), "auto": ("egl", None)}
_HEADLESS: "weakref.WeakKeyDictionary[moderngl.Context, str]" = weakref.WeakKeyDictionary()
# The GLX handle of each headless GLX context: current.py must not take one
# of them for a window's context to put back (it may be destroyed by then).
_GLX_HANDLES: "weakref.WeakKeyDictionary[moderngl.Context, int]" = weakref.WeakKeyDictionary()


class ContextError(RuntimeError):
    """No OpenGL 3.3+ context could be made (no EGL, no platform GL here)."""


def platform_gl() -> str:
    """The name of this platform's own context API (moderngl's default backend)."""
    return {"win32": "WGL", "darwin": "CGL"}.get(sys.platform, "GLX")


def backends() -> tuple[str | None, ...]:
    """The backends LIGHTING_EXPLORER_GL asks for, in the order they are tried."""
    choice = os.environ.get(ENV, "auto").strip().lower() or "auto"
    if choice not in BACKENDS:
        raise ContextError(f"{ENV}: expected one of {', '.join(BACKENDS)}, got {os.environ[ENV]!r}")
    return BACKENDS[choice]


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__


def create_headless_context() -> moderngl.Context:
    """A standalone OpenGL 3.3 core context of the first backend that works."""
    failures = []
    for backend in backends():
        try:
            chosen = {} if backend is None else {"backend": backend}  # None: left to moderngl
            ctx = moderngl.create_standalone_context(require=330, **chosen)
        except Exception as exc:  # moderngl raises plain Exception subclasses here
            failures.append(f"{'EGL' if backend == 'egl' else platform_gl()}: {_one_line(exc)}")
            continue
        _HEADLESS[ctx] = "egl" if backend == "egl" else "platform"
        if backend != "egl" and _glx_current() is not None:
            _GLX_HANDLES[ctx] = _glx_current()()  # moderngl makes a new context current
        return ctx
    raise ContextError(f"cannot create a headless OpenGL 3.3 context ({'; '.join(failures)}); "
                       "it needs a graphics driver with OpenGL 3.3, or Mesa's EGL and software GL "
                       "(see docs/platforms.md)")


def is_headless(ctx: moderngl.Context) -> bool:
    """Made by create_headless_context (a window's context is not)."""
    return ctx in _HEADLESS


def headless_kind(ctx: moderngl.Context) -> str | None:
    """"egl", "platform" (GLX, WGL or CGL) for a headless context, None for a window's."""
    return _HEADLESS.get(ctx)


def headless_glx_handles() -> set[int]:
    return {handle for handle in _GLX_HANDLES.values() if handle}


def forget(ctx: moderngl.Context) -> None:
    """A released context's handle may be reused: it is no headless one then."""
    _GLX_HANDLES.pop(ctx, None)


@lru_cache(maxsize=None)
def _glx_current():
    """glXGetCurrentContext, or None where there is no libGL with GLX."""
    path = ctypes.util.find_library("GL") if sys.platform.startswith("linux") else None
    function = getattr(ctypes.CDLL(path), "glXGetCurrentContext", None) if path else None
    if function is not None:
        function.restype, function.argtypes = ctypes.c_void_p, []
    return function


def max_framebuffer_size(ctx: moderngl.Context) -> int:
    """The largest width or height a framebuffer may have here."""
    info = ctx.info
    viewport = info.get("GL_MAX_VIEWPORT_DIMS", (16384, 16384))
    return int(min(info["GL_MAX_RENDERBUFFER_SIZE"], info["GL_MAX_TEXTURE_SIZE"], *viewport))
