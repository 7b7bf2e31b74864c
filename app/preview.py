"""A Scene's picture in a notebook: Jupyter calls `Scene._repr_png_`."""
from __future__ import annotations

from app.scene.model import Scene

# Small enough to render in a blink under software GL and to sit in a notebook cell.
PREVIEW_BOX = (320, 240)


def preview_size(scene: Scene, box: tuple[int, int] = PREVIEW_BOX) -> tuple[int, int]:
    """The scene's image size scaled down (never up) to fit in `box`, aspect kept."""
    width, height = scene.image.width, scene.image.height
    scale = min(box[0] / width, box[1] / height, 1.0)
    return max(1, round(width * scale)), max(1, round(height * scale))


def preview_png(scene: Scene) -> bytes:
    """PNG bytes of the scene rendered headless at `preview_size`, carrying the
    scene like a screenshot does."""
    from app.api import render_image
    from app.scene.png import png_bytes
    return png_bytes(render_image(scene, *preview_size(scene)), scene)
