"""Which GL context this thread draws with.

moderngl sends every call to the thread's *current* context, whichever
Context object it is made through, and a standalone EGL context stays current
after it is made. So two HeadlessRenderers alive at once drew into whichever
was made last (the first one's 160×120 clear hit the second's 128×96
framebuffer), and a window's GLX context could not be made or detected while
an EGL context was current (glvnd keeps one current context a thread, of one
API). Every headless call therefore makes its own context current and puts
back a window's GLX context that was current before it.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import sys
from contextlib import contextmanager
from functools import lru_cache

import moderngl

from app.render.context import (ContextError, create_headless_context, forget, headless_glx_handles,
                                headless_kind, is_headless)


class _Library:
    """A C library's functions with their ctypes signatures, or none where the
    library is missing (a machine without GLX has no window to put back)."""

    def __init__(self, name: str, signatures: dict[str, tuple]):
        path = ctypes.util.find_library(name)
        self.lib = ctypes.CDLL(path) if path else None
        for function, (restype, *argtypes) in signatures.items():
            entry = getattr(self.lib, function, None) if self.lib is not None else None
            if entry is not None:
                entry.restype, entry.argtypes = restype, argtypes
            setattr(self, function, entry)


_P = ctypes.c_void_p
_GLX = {"glXGetCurrentContext": (_P,), "glXGetCurrentDisplay": (_P,),
        "glXGetCurrentDrawable": (ctypes.c_ulong,), "glXGetCurrentReadDrawable": (ctypes.c_ulong,),
        "glXMakeContextCurrent": (ctypes.c_int, _P, ctypes.c_ulong, ctypes.c_ulong, _P)}
_EGL = {"eglGetCurrentContext": (_P,), "eglGetCurrentDisplay": (_P,),
        "eglMakeCurrent": (ctypes.c_uint, _P, _P, _P, _P)}


@lru_cache(maxsize=None)
def _glx() -> _Library:
    return _Library("GL", _GLX)


@lru_cache(maxsize=None)
def _egl() -> _Library:
    return _Library("EGL", _EGL)


def _current_glx() -> tuple | None:
    """(display, draw, read, context) of the thread's current GLX context, or None."""
    glx = _glx()
    if glx.glXGetCurrentContext is None or not glx.glXGetCurrentContext():
        return None
    if glx.glXGetCurrentContext() in headless_glx_handles():  # a headless GLX context is no window's
        return None
    return (glx.glXGetCurrentDisplay(), glx.glXGetCurrentDrawable(), glx.glXGetCurrentReadDrawable(),
            glx.glXGetCurrentContext())


def release_headless_current() -> None:
    """Make no EGL context current on this thread, so that a window can make
    its GLX context current (the window calls this before it opens)."""
    egl = _egl()
    if egl.eglGetCurrentContext is None or not egl.eglGetCurrentContext():
        return
    egl.eglMakeCurrent(egl.eglGetCurrentDisplay(), None, None, None)


def release_window_current() -> None:
    """Make no GLX context current on this thread. After a pyglet window
    closes, pyglet makes its hidden shadow window's context current: code
    that then uses an EGL context directly (not through made_current) calls
    this first."""
    window = _current_glx()
    if window is not None:
        _glx().glXMakeContextCurrent(window[0], 0, 0, None)


def _release_glx_current() -> None:
    """Make no GLX context current on this thread, whichever is."""
    glx = _glx()
    if glx.glXGetCurrentContext is not None and glx.glXGetCurrentContext():
        glx.glXMakeContextCurrent(glx.glXGetCurrentDisplay(), 0, 0, None)


@contextmanager
def window_set_aside():
    """Run the block with no GLX context current (EGL cannot be made current
    over one); the window's context, if one was current, is current again after."""
    window = _current_glx()
    release_window_current()
    try:
        yield
    finally:
        if window is not None:
            release_headless_current()
            _glx().glXMakeContextCurrent(*window)


@contextmanager
def made_current(ctx: moderngl.Context):
    """Run the block with `ctx` (a standalone EGL or platform context) current. A window's
    GLX context current before is current again after; otherwise `ctx` stays
    current, so code that uses it directly (as tests do) keeps working. A
    window's own context (not headless) is left to its window: the block runs as is."""
    if not is_headless(ctx):
        yield ctx
        return
    with window_set_aside():
        ctx.__enter__()  # glcontext's enter: eglMakeCurrent (or glXMakeCurrent…) for this context
        if _nothing_current(headless_kind(ctx)):
            raise ContextError("cannot make the headless OpenGL context current on this thread")
        yield ctx


def _nothing_current(kind: str) -> bool:
    """Whether the API of a headless context of `kind` has none current (where
    it can tell: WGL and CGL are not asked)."""
    if kind == "egl":
        egl = _egl()
        return egl.eglGetCurrentContext is not None and not egl.eglGetCurrentContext()
    glx = _glx()
    return sys.platform.startswith("linux") and glx.glXGetCurrentContext is not None \
        and not glx.glXGetCurrentContext()


def release_all(ctx: moderngl.Context, resources, owns_ctx: bool) -> None:
    """Release `resources` (in order) with `ctx` current, then `ctx` itself
    where its holder made it."""
    with made_current(ctx):
        for resource in resources:
            resource.release()
        if owns_ctx:
            kind = headless_kind(ctx)
            ctx.release()
            forget(ctx)
            # A destroyed context stays current until unbound.
            release_headless_current() if kind == "egl" else _release_glx_current()


def new_headless_context() -> moderngl.Context:
    """A headless context (context.py's order), made with a window's context
    set aside (EGL cannot become current over GLX); it is current when this returns unless a
    window's context was, which is current again."""
    with window_set_aside():
        return create_headless_context()
