"""The one place headless GL contexts are made."""
from __future__ import annotations

import weakref

import moderngl

_HEADLESS: "weakref.WeakSet[moderngl.Context]" = weakref.WeakSet()


class ContextError(RuntimeError):
    """No OpenGL 3.3+ context could be made (no EGL / Mesa on this machine)."""


def create_headless_context() -> moderngl.Context:
    """A standalone EGL context (Mesa's llvmpipe where there is no GPU)."""
    try:
        ctx = moderngl.create_standalone_context(backend="egl", require=330)
    except Exception as exc:  # moderngl raises plain Exception subclasses here
        raise ContextError(f"cannot create a headless OpenGL context through EGL: {exc} "
                           "(install Mesa's EGL and software GL: libegl1 libgl1-mesa-dri)") from exc
    _HEADLESS.add(ctx)
    return ctx


def is_headless(ctx: moderngl.Context) -> bool:
    """Made by create_headless_context (a window's context is not)."""
    return ctx in _HEADLESS


def max_framebuffer_size(ctx: moderngl.Context) -> int:
    """The largest width or height a framebuffer may have here."""
    info = ctx.info
    viewport = info.get("GL_MAX_VIEWPORT_DIMS", (16384, 16384))
    return int(min(info["GL_MAX_RENDERBUFFER_SIZE"], info["GL_MAX_TEXTURE_SIZE"], *viewport))
