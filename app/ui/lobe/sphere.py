"""The lit sphere of the Lobe window, as plain data: the scene it shows (a
unit sphere with the first overlay's material and a directional light at
incidence θ from the view axis) and the light a pointer on the picture
asks for: the light straight above the sphere's point under the pointer, so
the brightest diffuse point follows the mouse."""
from __future__ import annotations

import math

import numpy as np

from app.scene.model import Camera, Light, MeshSpec, Scene
from app.ui.lobe.curves import INCIDENCE_MAX, overlay_scene, usable_light
from app.ui.lobe.state import LobeState

SPHERE = MeshSpec("builtin:icosphere:4")   # radius 1 about the origin
CAMERA = Camera(eye=(0.0, 0.0, 3.5), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0), fov_y_deg=40.0)  # the sphere fills 82%


def light_direction(state: LobeState) -> np.ndarray:
    """L in eye space: θ from the view axis towards the stored azimuth."""
    theta = math.radians(state.incidence_deg)
    ax, ay = state.azimuth
    return np.array([math.sin(theta) * ax, math.sin(theta) * ay, math.cos(theta)])


def sphere_scene(scene: Scene, state: LobeState) -> Scene:
    """The sphere lit by the scene's chosen light's colours, made directional
    in camera space (attenuation and spot 1, as the lobe has them)."""
    shown = overlay_scene(scene, state.overlays[0]) if state.overlays else scene
    light = scene.lights[usable_light(scene, state.light)] if scene.lights else Light()
    L = light_direction(state)
    lamp = Light(type="directional", space="camera", direction=tuple(float(c) for c in -L),
                 ambient=light.ambient, diffuse=light.diffuse, specular=light.specular)
    return Scene(mesh=SPHERE, shading="phong", camera=CAMERA, lights=(lamp,), material=shown.material,
                 lighting=shown.lighting, background=scene.background)


def pointed_light(u: float, v: float) -> tuple[float, tuple[float, float]]:
    """(θ, azimuth) for the pointer at (u, v) in the square picture, −1…1 from
    its centre (v up): the normal where the eye's ray meets the sphere (the
    silhouette's, off it: seen from 3.5 radii, about 73°), θ its angle from the view axis."""
    t = math.tan(math.radians(CAMERA.fov_y_deg) / 2)
    eye = np.array(CAMERA.eye)
    ray = np.array([u * t, v * t, -1.0])
    ray /= np.linalg.norm(ray)
    b = float(eye @ ray)
    closest = eye - b * ray   # the ray's point nearest the centre
    inside = 1.0 - float(closest @ closest)
    if inside >= 0.0:
        point = eye - (b + math.sqrt(inside)) * ray
    else:   # off the sphere: its silhouette on the pointer's side, where N·(N − eye) = 0
        side = closest[:2] / (np.linalg.norm(closest[:2]) or 1.0)
        rim = 1.0 / float(np.linalg.norm(eye))
        point = np.array([*(side * math.sqrt(1.0 - rim * rim)), rim])
    normal = point / np.linalg.norm(point)
    theta = min(math.degrees(math.acos(max(-1.0, min(1.0, normal[2])))), INCIDENCE_MAX)
    side = math.hypot(normal[0], normal[1])
    azimuth = (float(normal[0] / side), float(normal[1] / side)) if side > 1e-9 else (-1.0, 0.0)
    return theta, azimuth
