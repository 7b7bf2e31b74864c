"""Shared fixtures: one EGL context per test module, renderers per image size
on it, and GL error checks around tests.

Per module, not per session: while an EGL context is alive, moderngl cannot
detect the GLX context of a window that a later (window) test opens."""
from __future__ import annotations

import numpy as np
import pytest


@pytest.fixture(scope="session", autouse=True)
def own_config_folder(tmp_path_factory):
    """An empty config folder for the whole run: the developer's own presets,
    session and settings never change what a test sees."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("XDG_CONFIG_HOME", str(tmp_path_factory.mktemp("config")))
        yield


@pytest.fixture(scope="module")
def gl_context():
    from app.render.context import create_headless_context
    ctx = create_headless_context()
    yield ctx
    ctx.release()


class RenderPool:
    """HeadlessRenderers on one context, one per (size, target kind)."""

    def __init__(self, ctx):
        self.ctx = ctx
        self._renderers = {}

    def get(self, width, height, float_target=True):
        from app.render.headless import HeadlessRenderer
        key = (width, height, float_target)
        if key not in self._renderers:
            self._renderers[key] = HeadlessRenderer(width, height, float_target=float_target, ctx=self.ctx)
        return self._renderers[key]

    def render(self, scene, width=None, height=None, float_target=True) -> np.ndarray:
        """The frame as float colours (or uint8 with float_target=False)."""
        width = width or scene.image.width
        height = height or scene.image.height
        return self.get(width, height, float_target).render(scene)

    def close(self):
        for r in self._renderers.values():
            r.close()


@pytest.fixture(scope="module")
def pool(gl_context):
    p = RenderPool(gl_context)
    yield p
    p.close()


@pytest.fixture(autouse=True)
def no_gl_errors(request):
    """Every test that used GL leaves no GL error behind."""
    yield
    if "gl_context" in request.fixturenames or "pool" in request.fixturenames:
        ctx = request.getfixturevalue("gl_context")
        assert ctx.error == "GL_NO_ERROR"


def pytest_collection_modifyitems(session, config, items):
    """Window tests first: once libEGL has made a context in this process,
    moderngl's GLX detection in a window made later fails (a GL dispatch
    quirk of Mesa/glvnd), while EGL contexts made after a window work."""
    items.sort(key=lambda item: 0 if item.path.name.startswith("test_ui_") else 1)
