"""Lighting Explorer: the Phong lighting model, rendered and explored.

Scripting API:
    scene = app.load_scene("scene.json")          # or a dict, or one of our PNGs
    image = app.render_image(scene, 640, 480)     # H×W×3 uint8, row 0 at the top
    with app.HeadlessRenderer(640, 480) as r:     # GPU resources reused across frames
        image = r.render(scene)
"""
from __future__ import annotations

from app import notebook as _notebook

__all__ = ["load_scene", "render_image", "HeadlessRenderer", "Scene"]


def _scene_png(scene) -> bytes:
    """How Jupyter shows a Scene: a small picture of it, rendered headless."""
    from app.preview import preview_png  # GL only once a notebook asks
    return preview_png(scene)


# Filled here, above both: app.scene imports nothing of app.render (Scene._repr_png_ reads the slot).
_notebook.scene_png = _scene_png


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
