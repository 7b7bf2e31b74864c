"""Screenshots: the 3D view rendered again offscreen on the window's own
context (no panels, the same Renderer so nothing is compiled or uploaded
anew), or the whole window as shown. Both embed the scene in the PNG."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import moderngl
import numpy as np

from app.render.readback import rows_top_first
from app.render.renderer import Renderer
from app.render.targets import OffscreenTarget
from app.scene.model import ImageSize, Scene

def sized(scene: Scene, width: int, height: int) -> Scene:
    """The scene as it will be embedded: `image` is the picture's size, so
    `lighting-explorer render` of the embedded scene gives the same picture."""
    return replace(scene, image=ImageSize(int(width), int(height)))


def render_view(renderer: Renderer, scene: Scene, width: int, height: int, samples: int = 0) -> np.ndarray:
    """The scene at width×height as H×W×3 uint8, row 0 at the top."""
    target = OffscreenTarget(renderer.ctx, width, height, samples=samples)
    try:
        renderer.draw(scene, target.framebuffer, target.viewport)
        return target.read()
    finally:
        target.release()


def read_window(ctx: moderngl.Context, width: int, height: int) -> np.ndarray:
    """The window's back buffer as drawn so far this frame (read before the swap)."""
    data = ctx.screen.read(viewport=(0, 0, width, height), components=3)
    # moderngl 5.13 calls glReadBuffer(GL_COLOR_ATTACHMENT0) on the default
    # framebuffer too, which sets GL_INVALID_OPERATION and reads GL_BACK
    # anyway: drop that error so later checks see only real ones.
    ctx.error
    return rows_top_first(data, (height, width, 3))
