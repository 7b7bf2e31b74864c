"""A light as the matrix a gizmo moves, and back: the handle sits at the
light's position (a directional light's a little way up its direction from
the target) with its -z axis along the light's direction. Pure numpy; a
camera-space light is handled in world space and stored back in camera
space."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.model.transforms import view_matrix
from app.scene.light_types import kind_of
from app.scene.model import Light, Scene
from app.ui.world.geometry import axis_frame, scene_unit, world_light
from app.ui.state.world import MOVE

DIRECTIONAL_HANDLE = 8.0  # units from the target, against the light's travel
TYPED_DIGITS = 3          # the lights panel's Position and Direction fields: "%.3f"


def handle_matrix(scene: Scene, index: int) -> np.ndarray:
    """World-space 4×4 of light `index`'s handle."""
    view = view_matrix(scene.camera)
    light = world_light(scene.lights[index], view)
    a, u, v = axis_frame(light.direction)
    matrix = np.identity(4)
    matrix[:3, 0], matrix[:3, 1], matrix[:3, 2] = v, u, -a  # right-handed: v × u = -a
    if not kind_of(light).has_position:  # only a direction: the handle sits by the target
        matrix[:3, 3] = np.asarray(scene.camera.target) - a * DIRECTIONAL_HANDLE * scene_unit(scene)
    else:
        matrix[:3, 3] = light.position
    return matrix


def moves_position(light: Light, operation: str) -> bool:
    return operation == MOVE and kind_of(light).has_position


def light_from_handle(scene: Scene, index: int, matrix: np.ndarray, operation: str) -> Light:
    """Light `index` placed by a moved handle: its position (Move) or its
    direction (Turn; a directional light only ever turns), the rest as it was."""
    light = scene.lights[index]
    view = view_matrix(scene.camera)
    to_light_space = view if light.space == "camera" else np.identity(4)
    matrix = np.asarray(matrix, dtype=np.float64)
    if moves_position(light, operation):
        position = to_light_space[:3, :3] @ matrix[:3, 3] + to_light_space[:3, 3]
        return replace(light, position=tuple(float(x) for x in position))
    direction = -matrix[:3, 2]
    if not np.all(np.isfinite(direction)) or np.linalg.norm(direction) == 0.0:
        return light
    direction = to_light_space[:3, :3] @ (direction / np.linalg.norm(direction))
    return replace(light, direction=tuple(float(x) for x in direction))


def rounded_light(light: Light) -> Light:
    """Position and direction to the decimals their fields show and a typed
    value keeps (%.3f): what a finished drag leaves in the scene file, never
    float32 noise like 3.5006721019744873. Rounded once the drag ends, not
    every frame, so a slow turn is not rounded away."""
    def keep(v):
        return tuple(float(f"{c:.{TYPED_DIGITS}f}") + 0.0 for c in v)  # + 0.0: no -0.0
    direction = keep(light.direction)
    return replace(light, position=keep(light.position),
                   direction=direction if any(direction) else light.direction)


def with_light(scene: Scene, index: int, light: Light) -> Scene:
    lights = list(scene.lights)
    lights[index] = light
    return scene.with_(lights=tuple(lights))
