"""A float64 reference renderer: one ray per pixel centre, exact hits, the
lighting model evaluated as docs/lighting-model.md says each shading mode
does. Slow (pixels × triangles) and meant for small images: it is what the GPU
output is checked against, and it shares no code with the GPU path."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.mesh.model import PreparedMesh
from app.model.interpolation import shade_gouraud, shade_phong
from app.model.lighting import final_colour, lights_in_eye_space, shade
from app.model.output import encode_output
from app.model.transforms import (mirrors, model_matrix, normal_matrix, projection_matrix,
                                  transform_points, view_matrix)
from app.scene.lighting import active_mistakes
from app.scene.model import Scene


@dataclass(frozen=True)
class ReferenceImage:
    colour: np.ndarray    # (H, W, 3) float64 in [0, 1]
    triangle: np.ndarray  # (H, W) index of the triangle hit, -1 for background
    front: np.ndarray     # (H, W) True where the front side was hit
    position: np.ndarray  # (H, W, 3) eye-space hit point (NaN where none)


def pixel_rays(width: int, height: int, fov_y_deg: float) -> np.ndarray:
    """Eye-space ray directions through pixel centres, row 0 at the top, z = -1."""
    i, j = np.meshgrid(np.arange(width), np.arange(height))
    half_h = np.tan(np.radians(fov_y_deg) / 2.0)
    x_ndc = 2.0 * (i + 0.5) / width - 1.0
    y_ndc = 1.0 - 2.0 * (j + 0.5) / height
    return np.stack([x_ndc * half_h * width / height, y_ndc * half_h, -np.ones_like(x_ndc)], axis=-1)


def _intersect(rays: np.ndarray, v0, e1, e2):
    """Möller–Trumbore for rays from the origin against every triangle:
    (t, u, v) per (ray, triangle), t = inf where missed."""
    p = np.cross(rays[:, None, :], e2[None])
    det = np.einsum("rtk,tk->rt", p, e1)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / det
        s = -v0[None]
        u = np.einsum("rtk,rtk->rt", np.broadcast_to(s, p.shape), p) * inv
        q = np.cross(np.broadcast_to(s, p.shape), e1[None])
        v = np.einsum("rk,rtk->rt", rays, q) * inv
        t = np.einsum("rtk,tk->rt", q, e2) * inv
    hit = (det != 0) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
    return np.where(hit, t, np.inf), u, v


def nearest_hits(rays, vertices, faces, near, far):
    """(triangle, t, u, v) of the nearest hit within [near, far] per ray (t is eye depth)."""
    v0 = vertices[faces[:, 0]]
    e1, e2 = vertices[faces[:, 1]] - v0, vertices[faces[:, 2]] - v0
    n = len(rays)
    chunk = max(1, 2_000_000 // max(len(faces), 1))  # bounds memory: chunk × triangles
    tri, depth = np.full(n, -1), np.full(n, np.inf)
    bu, bv = np.zeros(n), np.zeros(n)
    for start in range(0, n, chunk):
        sl = slice(start, start + chunk)
        t, u, v = _intersect(rays[sl], v0, e1, e2)
        t = np.where((t >= near) & (t <= far), t, np.inf)
        best = np.argmin(t, axis=1)
        rows = np.arange(len(best))
        found = np.isfinite(t[rows, best])
        tri[sl] = np.where(found, best, -1)
        depth[sl] = t[rows, best]
        bu[sl], bv[sl] = u[rows, best], v[rows, best]
    return tri, depth, bu, bv


@dataclass(frozen=True)
class SurfaceHits:
    """Where rays from the eye meet the mesh, in eye space: what every shading
    mode (and the probe) evaluates the model from."""
    view: np.ndarray
    model_view: np.ndarray
    eye_vertices: np.ndarray     # (V, 3)
    vertex_normals: np.ndarray   # (V, 3) unit or zero
    hit: np.ndarray              # (R,) rays that hit
    triangle: np.ndarray         # (R,) triangle index, -1 for none
    faces: np.ndarray            # (H, 3) the hit triangles' corners
    bary: np.ndarray             # (H, 3) barycentric weights of the hit points
    points: np.ndarray           # (H, 3) hit points
    face_normals: np.ndarray     # (H, 3) geometric normals, the mesh's counter-clockwise front
    front: np.ndarray            # (H,) seen from the front (counter-clockwise on screen)
    side: np.ndarray             # (H, 1) +1, or -1 where two-sided lighting flips the normal


def surface_hits(scene: Scene, mesh: PreparedMesh, rays: np.ndarray) -> SurfaceHits:
    """Nearest hits of eye-space rays (z = -1 steps) within [near, far]."""
    view = view_matrix(scene.camera)
    model_view = view @ model_matrix(scene.transform) @ mesh.to_object
    eye_vertices = transform_points(model_view, mesh.positions)
    cam = scene.camera
    tri, depth, u, v = nearest_hits(rays, eye_vertices, mesh.faces, cam.near, cam.far)
    hit = tri >= 0
    faces = mesh.faces[tri[hit]]
    points = rays[hit] * depth[hit, None]
    on_screen = _face_normals(eye_vertices, faces)  # counter-clockwise on screen
    front = np.einsum("ij,ij->i", on_screen, points) < 0.0
    side = np.where(front | (not scene.two_sided), 1.0, -1.0)[:, None]
    model_view_normals = "model_view_normals" in active_mistakes(scene.lighting, scene.shading)
    normals = eye_normals(mesh.normals, model_view, model_view_normals)
    return SurfaceHits(view, model_view, eye_vertices, normals, hit, tri,
                       faces, np.stack([1.0 - u[hit] - v[hit], u[hit], v[hit]], axis=1), points,
                       on_screen * (-1.0 if mirrors(model_view) else 1.0), front, side)


def render_reference(scene: Scene, mesh: PreparedMesh, width: int, height: int,
                     term: str = "sum") -> ReferenceImage:
    """The scene as the spec defines it, in float64; `term`: one pane of the
    terms view alone (app.model.lighting.TERMS), clamped and written as a picture."""
    rays = pixel_rays(width, height, scene.camera.fov_y_deg).reshape(-1, 3)
    hits = surface_hits(scene, mesh, rays)
    projection = projection_matrix(scene.camera, width, height)
    colour = _shade_hits(scene, hits, lights_in_eye_space(scene.lights, hits.view), projection, term)
    return _assemble(scene, width, height, hits.hit, hits.triangle, hits.front, hits.points, colour)


def interpolated_normals(hits: SurfaceHits) -> np.ndarray:
    """Per-fragment normals at the hits (not renormalised), flipped where two-sided."""
    return hits.side * np.einsum("ik,ikj->ij", hits.bary, hits.vertex_normals[hits.faces])


def screen_barycentrics(hits: SurfaceHits, projection: np.ndarray) -> np.ndarray:
    """Weights of the hit points in screen space (NDC x, y), not in eye space:
    what `noperspective` interpolates with (the affine_interpolation mistake)."""
    def ndc(points):
        clip = points @ projection[:3, :3].T + projection[:3, 3]
        w = points @ projection[3, :3] + projection[3, 3]
        return clip[..., :2] / w[..., None]
    corners = ndc(hits.eye_vertices[hits.faces])                  # (H, 3, 2)
    p = ndc(hits.points)                                           # (H, 2)
    e1, e2, d = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0], p - corners[:, 0]
    det = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    u = (d[:, 0] * e2[:, 1] - d[:, 1] * e2[:, 0]) / det
    v = (e1[:, 0] * d[:, 1] - e1[:, 1] * d[:, 0]) / det
    return np.stack([1.0 - u - v, u, v], axis=1)


def _shade_hits(scene, hits: SurfaceHits, lights, projection: np.ndarray, term: str = "sum"):
    m, faces, side = scene.material, hits.faces, hits.side
    mistakes = active_mistakes(scene.lighting, scene.shading)
    if scene.shading == "flat":
        centroid = hits.eye_vertices[faces].mean(axis=1)
        return final_colour(shade(centroid, side * hits.face_normals, m, lights, scene.lighting, mistakes, term))
    bary = screen_barycentrics(hits, projection) if "affine_interpolation" in mistakes else hits.bary
    if scene.shading == "gouraud":
        return shade_gouraud(scene, hits, lights, bary, mistakes, term)
    return shade_phong(scene, hits, lights, bary, mistakes, term)


def eye_normals(normals: np.ndarray, model_view: np.ndarray, model_view_normals: bool = False) -> np.ndarray:
    """Unit eye-space normals (zero where none) through the normal matrix, or,
    for the model_view_normals mistake, through model-view's 3×3 itself."""
    matrix = model_view[:3, :3] if model_view_normals else normal_matrix(model_view)
    n = normals @ matrix.T
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.where(length > 0, n / np.where(length > 0, length, 1.0), 0.0)


def _face_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    v0, v1, v2 = (vertices[faces[:, k]] for k in range(3))
    n = np.cross(v1 - v0, v2 - v0)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.where(length > 0, n / np.where(length > 0, length, 1.0), 0.0)


def _assemble(scene, width, height, hit, tri, front, points, colour) -> ReferenceImage:
    image = np.empty((width * height, 3))
    image[:] = scene.background
    image[hit] = colour
    image = encode_output(image, scene.lighting.output)
    front_all = np.zeros(width * height, dtype=bool)
    front_all[hit] = front
    pos = np.full((width * height, 3), np.nan)
    pos[hit] = points
    shape = (height, width)
    return ReferenceImage(image.reshape(*shape, 3), tri.reshape(shape), front_all.reshape(shape),
                          pos.reshape(*shape, 3))
