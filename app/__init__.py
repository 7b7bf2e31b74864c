"""Lighting Explorer: the Phong lighting model, rendered and explored.

Scripting API:
    scene = app.load_scene("scene.json")          # or a dict, or one of our PNGs
    image = app.render_image(scene, 640, 480)     # H×W×3 uint8, row 0 at the top
    with app.HeadlessRenderer(640, 480) as r:     # GPU resources reused across frames
        image = r.render(scene)
"""
from __future__ import annotations

# The one place the version is written: pyproject.toml reads it (setuptools'
# dynamic version), `lighting-explorer --version` prints it.
__version__ = "0.1.0"

__all__ = ["load_scene", "render_image", "HeadlessRenderer", "Scene"]


def __getattr__(name: str):
    # Imported on first use, so `import app` (and the CLI's start) stays light.
    if name in ("load_scene", "render_image"):
        from app import api
        return getattr(api, name)
    if name == "HeadlessRenderer":
        from app.render.headless import HeadlessRenderer
        return HeadlessRenderer
    if name == "Scene":
        from app.scene.model import Scene
        return Scene
    raise AttributeError(name)
