"""Comparing GPU frames with the float64 ray-cast reference, on interior pixels."""
from __future__ import annotations

import numpy as np

from app.mesh.load import load_mesh
from app.model.lighting import cos_cutoff
from app.model.raycast import render_reference
from app.model.transforms import model_matrix, transform_points, view_matrix
from app.scene.model import NO_CONE_DEG
from eye_space import lights_seen_from

TOLERANCE = 2.0 / 255.0


def prepared(scene):
    return load_mesh(scene.mesh.source, scene.mesh.normalize, scene.mesh.crease_angle_deg)


def neighbourhood_all(mask: np.ndarray) -> np.ndarray:
    """True where the pixel and its 8 neighbours are all True."""
    padded = np.pad(mask, 1, constant_values=False)
    out = np.ones_like(mask)
    h, w = mask.shape
    for dy in range(3):
        for dx in range(3):
            out &= padded[dy:dy + h, dx:dx + w]
    return out


def same_triangle_neighbourhood(tri: np.ndarray) -> np.ndarray:
    padded = np.pad(tri, 1, constant_values=-2)
    h, w = tri.shape
    out = tri >= 0
    for dy in range(3):
        for dx in range(3):
            out &= padded[dy:dy + h, dx:dx + w] == tri
    return out


def _near_cone_edge(scene, points: np.ndarray) -> np.ndarray:
    """Eye-space points whose spot factor is within a float32 hair of the cone's edge."""
    near = np.zeros(points.shape[:-1], dtype=bool)
    for light in lights_seen_from(scene.camera, scene.lights):
        if light.type != "spot" or light.cutoff_deg == NO_CONE_DEG:
            continue
        to_point = points - np.array(light.position)
        axis = np.array(light.direction) / np.linalg.norm(light.direction)
        with np.errstate(invalid="ignore", divide="ignore"):
            cos_theta = (to_point @ axis) / np.linalg.norm(to_point, axis=-1)
        near |= ~(np.abs(cos_theta - cos_cutoff(light.cutoff_deg)) >= 2e-3)
    return near


def colour_range_3x3(colour: np.ndarray) -> np.ndarray:
    """Largest channel spread of the reference over each pixel's 3x3 neighbourhood."""
    padded = np.pad(colour, ((1, 1), (1, 1), (0, 0)), mode="edge")
    h, w = colour.shape[:2]
    stack = np.stack([padded[dy:dy + h, dx:dx + w] for dy in range(3) for dx in range(3)])
    return np.ptp(stack, axis=0).max(axis=-1)


def interior_mask(scene, ref, mesh) -> np.ndarray:
    """Pixels away from silhouettes, triangle edges (flat) and cone edges. At a
    flat edge the rasteriser may give the pixel to either triangle: such pixels
    count only where both triangles' colours agree within 1/255."""
    mask = neighbourhood_all(ref.triangle >= 0)
    if scene.shading == "flat":
        mask &= same_triangle_neighbourhood(ref.triangle) | (colour_range_3x3(ref.colour) <= 1.0 / 255.0)
    model_view = view_matrix(scene.camera) @ model_matrix(scene.transform) @ mesh.to_object
    eye_vertices = transform_points(model_view, mesh.positions)
    corners = eye_vertices[mesh.faces]                                   # (F, 3, 3)
    evaluation = {"flat": corners.mean(axis=1, keepdims=True), "gouraud": corners}.get(scene.shading)
    if evaluation is not None:   # per-triangle evaluation points near the edge spoil the triangle
        bad_triangle = _near_cone_edge(scene, evaluation).any(axis=1)
        mask &= ~np.where(ref.triangle >= 0, bad_triangle[np.maximum(ref.triangle, 0)], False)
    else:
        pos = np.nan_to_num(ref.position)
        mask &= neighbourhood_all(~_near_cone_edge(scene, pos))
    return mask


def reference(scene, mesh, width, height):
    """The float64 reference of the scene with its world lights moved to camera
    space by the test's own view matrix (tests/eye_space.py): the GPU moves them
    with the app's, so a fault there is not shared by both sides."""
    seen = scene.with_(lights=lights_seen_from(scene.camera, scene.lights))
    return render_reference(seen, mesh, width, height)


def compare(pool, scene, width=96, height=72):
    """(gpu colours, reference, interior mask)."""
    mesh = prepared(scene)
    gpu = pool.render(scene, width, height)
    ref = reference(scene, mesh, width, height)
    return gpu, ref, interior_mask(scene, ref, mesh)


def assert_matches_reference(pool, scene, width=96, height=72, min_pixels=100):
    gpu, ref, mask = compare(pool, scene, width, height)
    assert np.isfinite(gpu).all(), "NaN or Inf reached the framebuffer"
    assert mask.sum() >= min_pixels, f"only {mask.sum()} interior pixels to compare"
    diff = np.abs(gpu - ref.colour)[mask]
    worst = diff.max()
    assert worst <= TOLERANCE, f"max difference {worst * 255:.2f}/255 over {mask.sum()} pixels"
    return gpu, ref, mask
