"""The World view's own camera: it orbits the main camera's target from
far enough to see the main eye and every light, whatever the scene's scale."""
from __future__ import annotations

import math

import numpy as np

from app.scene.light_types import kind_of
from app.scene.model import Camera, Scene
from app.ui.world.geometry import world_scene
from app.ui.state.world import WorldState

FOV_DEG = 40.0
MARGIN = 1.05         # the framed sphere, × this
PITCH_LIMIT = 89.0
ZOOM_LIMITS = (0.1, 10.0)
DEGREES_PER_PIXEL = 0.4


def framed_sphere(scene: Scene) -> tuple[np.ndarray, float]:
    """(centre, radius) of a sphere around the main eye, its target (the mesh
    sits there, radius about 1) and every placed light."""
    camera = scene.camera
    target = np.asarray(camera.target, dtype=np.float64)
    reach = 0.5 * float(np.linalg.norm(np.subtract(camera.eye, camera.target)))
    points = [np.asarray(camera.eye, dtype=np.float64), target - reach, target + reach]
    points += [np.asarray(l.position, dtype=np.float64) for l in world_scene(scene).lights if kind_of(l).has_position]
    points = np.array(points)
    centre = (points.min(axis=0) + points.max(axis=0)) / 2.0
    return centre, max(1e-6, float(np.linalg.norm(points - centre, axis=1).max()))


def world_camera(scene: Scene, world: WorldState) -> Camera:
    """Looking at the framed sphere's centre from (yaw, pitch), far enough to see all of it."""
    target, radius = framed_sphere(scene)
    yaw, pitch = math.radians(world.yaw_deg), math.radians(world.pitch_deg)
    direction = np.array([math.sin(yaw) * math.cos(pitch), math.sin(pitch), math.cos(yaw) * math.cos(pitch)])
    distance = MARGIN * radius / math.sin(math.radians(FOV_DEG) / 2.0) * world.zoom
    eye = target + direction * distance
    return Camera(eye=tuple(eye), target=tuple(target), up=(0.0, 1.0, 0.0), fov_y_deg=FOV_DEG,
                  near=distance / 100.0, far=distance * 10.0)


def orbited(world: WorldState, dx: float, dy: float) -> WorldState:
    """A drag of (dx, dy) pixels: right turns the view around, down tilts it up."""
    pitch = min(PITCH_LIMIT, max(-PITCH_LIMIT, world.pitch_deg + dy * DEGREES_PER_PIXEL))
    return world.with_(yaw_deg=(world.yaw_deg - dx * DEGREES_PER_PIXEL) % 360.0, pitch_deg=pitch)


def zoomed(world: WorldState, wheel: float) -> WorldState:
    lo, hi = ZOOM_LIMITS
    return world.with_(zoom=min(hi, max(lo, world.zoom * 0.9 ** wheel)))
