"""The test side's own world-to-eye move, sharing no code with app/model: the
view matrix is the inverse of the camera's frame (its right, up and back axes
and its position as columns, built here from eye, target and up), and a world
light becomes the camera-space light it is from that camera. The references
checked against the GPU are fed these camera-space lights, so a fault in the
app's own world-to-eye step (app.model.lighting.lights_in_eye_space, used by
the GPU path) shows as a difference instead of being shared by both sides."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.scene.model import Camera, Light


def camera_frame(camera: Camera) -> np.ndarray:
    """Eye-to-world: columns right, up, back (the eye looks down −back) and the eye."""
    eye = np.array(camera.eye, dtype=np.float64)
    back = eye - np.array(camera.target, dtype=np.float64)
    back /= np.linalg.norm(back)
    right = np.cross(np.array(camera.up, dtype=np.float64), back)
    right /= np.linalg.norm(right)
    frame = np.identity(4)
    frame[:3, 0], frame[:3, 1], frame[:3, 2], frame[:3, 3] = right, np.cross(back, right), back, eye
    return frame


def view_of(camera: Camera) -> np.ndarray:
    """World-to-eye, the camera frame inverted numerically (not transposed by formula)."""
    return np.linalg.inv(camera_frame(camera))


def light_seen_from(camera: Camera, light: Light) -> Light:
    """The camera-space light that a world light is from this camera (camera lights as they are)."""
    if light.space != "world":
        return light
    view = view_of(camera)
    position = view @ np.array([*light.position, 1.0])
    direction = view @ np.array([*light.direction, 0.0])
    return replace(light, space="camera", position=tuple(map(float, position[:3])),
                   direction=tuple(map(float, direction[:3])))


def lights_seen_from(camera: Camera, lights) -> tuple[Light, ...]:
    return tuple(light_seen_from(camera, light) for light in lights)
