"""Orbit camera and light dragging, in float64 numpy on Scene.camera itself:
the saved scene reproduces the view, and nothing here knows about the mouse.

Angles are per pixel of mouse motion; y grows downwards (window coordinates).
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from app.scene.model import Camera, Light
from app.ui.state.ui_state import RESET_CAMERA, Request, UiState

ORBIT_DEG_PER_PIXEL = 0.4
ZOOM_PER_STEP = 0.9  # distance factor per wheel notch (towards the target)
MAX_PITCH_DEG = 89.0  # keeps `up` off the view direction (scenes refuse parallel)
# Distance = radius / sin(fov/2) * margin; 3·sin(22.5°) makes a unit-radius mesh
# framed at the default 45° land exactly on the default eye (0, 0, 3).
FRAME_MARGIN = 3.0 * math.sin(math.radians(22.5))
_DEFAULT = Camera()
_DEFAULT_DISTANCE = float(np.linalg.norm(np.subtract(_DEFAULT.eye, _DEFAULT.target)))
NEAR_PER_DISTANCE, FAR_PER_DISTANCE = _DEFAULT.near / _DEFAULT_DISTANCE, _DEFAULT.far / _DEFAULT_DISTANCE


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _tuple(v) -> tuple[float, float, float]:
    return tuple(float(c) for c in v)


def rotation(axis: np.ndarray, degrees: float) -> np.ndarray:
    """3x3 rotation by `degrees` about the unit `axis` (right-handed, Rodrigues)."""
    x, y, z = _unit(np.asarray(axis, dtype=np.float64))
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.identity(3) + s * k + (1.0 - c) * (k @ k)


def camera_axes(camera: Camera) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(right, true up, forward) unit vectors of the camera in world space."""
    forward = _unit(np.subtract(camera.target, camera.eye))
    right = _unit(np.cross(forward, camera.up))
    return right, np.cross(right, forward), forward


def _pitch(offset: np.ndarray, up: np.ndarray) -> float:
    """Elevation of `offset` above the plane perpendicular to `up`, degrees."""
    sine = np.dot(_unit(offset), _unit(up))
    return math.degrees(math.asin(max(-1.0, min(1.0, sine))))


def orbit(camera: Camera, dx: float, dy: float) -> Camera:
    """Turn the eye around the target: yaw about `up`, pitch about the camera's
    right axis, pitch clamped so the view never lines up with `up`."""
    up = _unit(np.asarray(camera.up, dtype=np.float64))
    right, _, _ = camera_axes(camera)
    offset = np.subtract(camera.eye, camera.target)
    offset = rotation(up, -dx * ORBIT_DEG_PER_PIXEL) @ offset
    pitch = _pitch(offset, up)
    wanted = max(-MAX_PITCH_DEG, min(MAX_PITCH_DEG, pitch + dy * ORBIT_DEG_PER_PIXEL))
    right = _unit(np.cross(-offset, up))
    offset = rotation(right, -(wanted - pitch)) @ offset
    return replace(camera, eye=_tuple(np.add(camera.target, offset)))


def pan(camera: Camera, dx: float, dy: float, viewport_height: int) -> Camera:
    """Slide eye and target together so the target plane follows the pointer."""
    right, true_up, _ = camera_axes(camera)
    distance = float(np.linalg.norm(np.subtract(camera.eye, camera.target)))
    per_pixel = 2.0 * distance * math.tan(math.radians(camera.fov_y_deg) / 2.0) / max(viewport_height, 1)
    shift = (-dx * right + dy * true_up) * per_pixel
    return replace(camera, eye=_tuple(np.add(camera.eye, shift)), target=_tuple(np.add(camera.target, shift)))


def zoom(camera: Camera, steps: float) -> Camera:
    """Move the eye towards (steps > 0) or away from the target, staying
    between twice the near plane and half the far plane."""
    offset = np.subtract(camera.eye, camera.target)
    distance = float(np.linalg.norm(offset))
    wanted = distance * ZOOM_PER_STEP ** steps
    wanted = max(2.0 * camera.near, min(0.5 * camera.far, wanted))
    return replace(camera, eye=_tuple(np.add(camera.target, offset * (wanted / distance))))


def frame(camera: Camera, centre, radius: float, aspect: float = 1.0) -> Camera:
    """Look at a bounding sphere from the current direction so it fills the view."""
    half_fov = math.radians(camera.fov_y_deg) / 2.0
    if aspect < 1.0:  # a tall view: the horizontal field of view is the narrower
        half_fov = math.atan(math.tan(half_fov) * aspect)
    distance = max(radius, 1e-9) / math.sin(half_fov) * FRAME_MARGIN
    direction = _unit(np.subtract(camera.eye, camera.target))
    # Clip planes scale with the distance as the default camera's do (0.01
    # and 100 at 3): a fixed near plane against a far one at 1e21 would leave
    # the depth buffer no precision, and the mesh would vanish.
    near = distance * NEAR_PER_DISTANCE
    far = max(distance * FAR_PER_DISTANCE, 2.0 * (distance + radius))
    return replace(camera, target=_tuple(centre), eye=_tuple(np.add(centre, direction * distance)),
                   near=near, far=far)


# The GPU takes positions as float32 (7 digits): a mesh smaller than this
# share of its distance from the origin spans under ~100 representable steps
# and shows coarse, collapsed or not at all.
MIN_SIZE_PER_OFFSET = 1e-5


def too_fine_for_float32(centre, radius: float) -> bool:
    """Whether a mesh's bounding sphere is too small for its place to draw in float32."""
    offset = float(np.abs(np.asarray(centre, dtype=np.float64)).max())
    return radius < MIN_SIZE_PER_OFFSET * offset


def _framing_distance(fov_y_deg: float, aspect: float) -> float:
    """Distance per unit radius at which `frame` fits a sphere (without the margin)."""
    half_fov = math.radians(fov_y_deg) / 2.0
    if aspect < 1.0:
        half_fov = math.atan(math.tan(half_fov) * aspect)
    return 1.0 / math.sin(half_fov)


def refit(camera: Camera, from_aspect: float, to_aspect: float) -> Camera:
    """The camera moved along its line of sight so that what fitted a view
    of `from_aspect` fits one of `to_aspect` (a narrow compare pane steps
    back), zoom and pan otherwise kept."""
    ratio = _framing_distance(camera.fov_y_deg, to_aspect) / _framing_distance(camera.fov_y_deg, from_aspect)
    if ratio == 1.0:
        return camera
    offset = np.subtract(camera.eye, camera.target) * ratio
    return replace(camera, eye=_tuple(np.add(camera.target, offset)), far=camera.far * max(1.0, ratio))


def reset(centre, radius: float, aspect: float = 1.0) -> Camera:
    """The default view direction, framed on the mesh (the default camera for a
    normalised mesh)."""
    return frame(Camera(), centre, radius, aspect)


def drag_light(light: Light, camera: Camera, view: np.ndarray, dx: float, dy: float) -> Light:
    """Move a light on the sphere around the camera's target, following the
    pointer on screen. The whole light turns rigidly, so a spot aimed at the
    target stays aimed at it; a directional light turns its direction."""
    right, true_up, _ = camera_axes(camera)
    turn = rotation(true_up, dx * ORBIT_DEG_PER_PIXEL) @ rotation(right, dy * ORBIT_DEG_PER_PIXEL)
    pivot = np.asarray(camera.target, dtype=np.float64)
    if light.space == "camera":  # positions in eye space: turn there, about the target seen from the eye
        to_eye = view[:3, :3]
        turn, pivot = to_eye @ turn @ to_eye.T, to_eye @ pivot + view[:3, 3]
    position = pivot + turn @ np.subtract(light.position, pivot)
    return replace(light, position=_tuple(position), direction=_tuple(turn @ np.asarray(light.direction)))


# The RESET_CAMERA and FRAME_MESH requests' handler (registered by app.ui.window.features).
def recamera(state: UiState, request: Request, host) -> UiState:
    centre, radius = host.mesh_sphere(state)
    aspect = host.view_aspect()
    camera = (reset(centre, radius, aspect) if request.kind == RESET_CAMERA
              else frame(state.scene.camera, centre, radius, aspect))
    state = state.with_(scene=replace(state.scene, camera=camera))
    if too_fine_for_float32(centre, radius):
        where = ", ".join(f"{c:.3g}" for c in centre)
        return state.report(f"The mesh (radius {radius:.3g}) is too small for its distance from the origin "
                            f"({where}) to show at the GPU's float32 precision: tick Normalise in Mesh", True)
    return state
