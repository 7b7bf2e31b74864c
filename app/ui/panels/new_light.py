"""Where Add light puts the new light: the selected light mirrored across
the camera's vertical plane through the target (the other side of the
picture), on the viewer's side of the mesh so it lights what is seen, and
aimed at the target when it has a direction (spot, directional)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.scene.light_types import kind_of
from app.scene.model import Light, Scene
from app.ui.view.camera import camera_axes

DIGITS = 4  # what is written is rounded as typed values are: no 1.9999999999999996 in the scene file


def aimed_at_target(light: Light, scene: Scene) -> tuple[float, float, float]:
    """The direction from the light to the camera's target, in the light's space."""
    target = np.asarray(scene.camera.target, dtype=np.float64)
    if light.space == "camera":  # the target as the eye sees it: straight ahead
        target = np.array([0.0, 0.0, -np.linalg.norm(np.subtract(scene.camera.eye, target))])
    direction = target - np.asarray(light.position, dtype=np.float64)
    norm = np.linalg.norm(direction)
    return tuple(float(c) for c in direction / norm) if norm > 0 else light.direction


def _world_position(source: Light, scene: Scene) -> tuple[float, float, float]:
    target = np.asarray(scene.camera.target, dtype=np.float64)
    right, up, forward = camera_axes(scene.camera)
    offset = np.asarray(source.position, dtype=np.float64) - target
    distance = float(np.linalg.norm(offset))
    if distance == 0.0:  # a light at the target: one unit to the viewer's left, above, in front
        offset, distance = -right + up - forward, float(np.sqrt(3.0))
    mirrored = offset - 2.0 * float(offset @ right) * right
    if np.allclose(mirrored, offset, atol=1e-9 * distance):  # on the plane: move it to one side
        mirrored = offset - distance * 0.7 * right
    if float(mirrored @ forward) > 0.0:  # behind the mesh as seen: bring it to the viewer's side
        mirrored = mirrored - 2.0 * float(mirrored @ forward) * forward
    placed = target + mirrored * (distance / float(np.linalg.norm(mirrored)))
    return tuple(round(float(c), DIGITS) for c in placed)


def new_light(source: Light, scene: Scene) -> Light:
    """A copy of `source` placed and aimed as the module says."""
    if source.space == "camera":  # eye space: the picture's other side is -x
        x, y, z = source.position
        light = replace(source, position=(-x, y, z))
    else:
        light = replace(source, position=_world_position(source, scene))
    # A directional light has no place, but its direction is the one from there to the target.
    if not kind_of(light).has_direction:
        return light
    return replace(light, direction=tuple(round(c, DIGITS) for c in aimed_at_target(light, scene)))
