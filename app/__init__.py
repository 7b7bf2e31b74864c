"""Lighting Explorer: the Phong lighting model, rendered and explored.

Scripting API (docs/api.md):
    scene = app.load_scene("scene.json")          # or a dict, or one of our PNGs
    scene = app.Scene(shading="gouraud", lights=(app.Light(type="spot"),))  # checked as a file is
    image = app.render_image(scene, 640, 480)     # H×W×3 uint8, row 0 at the top
    image = app.render_image(scene, mesh=(positions, faces))  # a mesh held in memory
    app.save_png("out.png", image, scene)         # the PNG carries its scene
    with app.HeadlessRenderer(640, 480) as r:     # GPU resources reused across frames
        image = r.render(scene)
"""
from __future__ import annotations

from app import notebook as _notebook

# The one place the version is written: pyproject.toml reads it (setuptools'
# dynamic version), `lighting-explorer --version` prints it.
__version__ = "0.1.0"

_FROM_API = ("load_scene", "render_image", "save_png")
_FROM_SCENE = ("Scene", "Light", "Material", "Camera", "MeshSpec", "Transform", "ImageSize", "SceneError")
__all__ = [*_FROM_API, "HeadlessRenderer", *_FROM_SCENE, "__version__"]


def _scene_png(scene) -> bytes:
    """How Jupyter shows a Scene: a small picture of it, rendered headless."""
    from app.preview import preview_png  # GL only once a notebook asks
    return preview_png(scene)


# Filled here, above both: app.scene imports nothing of app.render (Scene._repr_png_ reads the slot).
_notebook.scene_png = _scene_png


def __getattr__(name: str):
    # Imported on first use, so `import app` (and the CLI's start) stays light.
    if name in _FROM_API:
        from app import api
        return getattr(api, name)
    if name == "HeadlessRenderer":
        from app.render.headless import HeadlessRenderer
        return HeadlessRenderer
    if name in _FROM_SCENE:
        import app.scene
        return getattr(app.scene, name)
    raise AttributeError(f"module 'app' has no attribute {name!r}")
