"""Ground truth for the unit sphere: every pixel centre ray-cast against the
exact sphere (no mesh) and lit per pixel in float64 with the exact normal.
What the Phong mode converges to as the icosphere is refined. The lighting
options apply (Blinn's truth is Blinn's); mistakes do not (no mesh to get wrong)."""
from __future__ import annotations

import numpy as np

from app.model.lighting import final_colour, lights_in_eye_space, shade
from app.model.output import encode_output
from app.model.raycast import pixel_rays
from app.model.transforms import model_matrix, normal_matrix, view_matrix
from app.scene.model import Scene


def sphere_hits(scene: Scene, width: int, height: int):
    """(mask of pixels that see the sphere, eye-space points, object-space points)."""
    model_view = view_matrix(scene.camera) @ model_matrix(scene.transform)
    to_object = np.linalg.inv(model_view)
    rays = pixel_rays(width, height, scene.camera.fov_y_deg).reshape(-1, 3)
    origin = to_object[:3, 3]                      # the eye, in object space
    direction = rays @ to_object[:3, :3].T         # eye-space ray (z = -1 step), object space
    a = np.einsum("ij,ij->i", direction, direction)
    b = 2.0 * direction @ origin
    c = origin @ origin - 1.0
    disc = b * b - 4.0 * a * c
    with np.errstate(invalid="ignore"):
        root = np.sqrt(disc)
        t_near, t_far = (-b - root) / (2.0 * a), (-b + root) / (2.0 * a)
    t = np.where(t_near >= scene.camera.near, t_near, t_far)  # eye depth, as rays have z = -1
    hit = (disc >= 0.0) & (t >= scene.camera.near) & (t <= scene.camera.far)
    t = np.where(hit, t, 0.0)
    return hit, rays * t[:, None], origin + direction * t[:, None], model_view


def render_sphere_truth(scene: Scene, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """(H×W×3 float64 colour, H×W coverage mask) of the exact unit sphere.
    Seen from inside (the far hit), two-sided lighting flips the normal."""
    hit, eye_points, object_points, model_view = sphere_hits(scene, width, height)
    normals = object_points @ normal_matrix(model_view).T
    facing_away = np.einsum("ij,ij->i", normals, eye_points) > 0.0
    if scene.two_sided:
        normals = np.where(facing_away[:, None], -normals, normals)
    lights = lights_in_eye_space(scene.lights, view_matrix(scene.camera))
    colour = np.empty((width * height, 3))
    colour[:] = scene.background
    colour[hit] = final_colour(shade(eye_points[hit], normals[hit], scene.material, lights, scene.lighting))
    colour = encode_output(colour, scene.lighting.output)
    return colour.reshape(height, width, 3), hit.reshape(height, width)
