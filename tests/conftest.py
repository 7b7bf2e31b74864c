"""Shared fixtures: one EGL context per test module, renderers per image size
on it, and GL error checks around tests."""
from __future__ import annotations

import numpy as np
import pytest

# The app's composition root registers every feature of app/ui with the base, as
# the window does before its first frame: panels and requests tested alone see them too.
import app.ui.window.features  # noqa: F401


# The fixtures that make a headless GL context (gl_context, and pool on it) and
# the one that starts a real window's X server (ui_support.xvfb_display, which
# every window_test uses). A test is marked from the fixtures it uses, those it
# uses through others included: `pytest -m "not window"` runs the fast part,
# `-m "not gl"` the part with no GL at all. A window has a GL context too.
GL_FIXTURES = frozenset({"gl_context", "pool"})
WINDOW_FIXTURES = frozenset({"xvfb_display"})


def pytest_collection_modifyitems(config, items):
    for item in items:
        used = set(getattr(item, "fixturenames", ()))
        if used & WINDOW_FIXTURES:
            item.add_marker(pytest.mark.window)
        if used & (GL_FIXTURES | WINDOW_FIXTURES):
            item.add_marker(pytest.mark.gl)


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
    from app.render.current import release_headless_current, release_window_current
    # Tests use this context directly, not through made_current: no window's
    # context (pyglet's shadow one, after a window test) may be current.
    release_window_current()
    ctx = create_headless_context()
    yield ctx
    ctx.release()
    release_headless_current()  # a window a later test opens must find no EGL context current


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
        from app.render.current import made_current
        ctx = request.getfixturevalue("gl_context")
        with made_current(ctx):  # a renderer of its own may have been current since
            assert ctx.error == "GL_NO_ERROR"

