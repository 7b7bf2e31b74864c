"""Gouraud and Phong shading at ray hits, in float64: what each mode
interpolates across a triangle and where the model is evaluated, including the
classic mistakes that change that (lecture_interpolation, no_renormalize).
`bary` are the interpolation weights: perspective-correct (the eye-space
barycentrics of the hit), or screen-space ones for affine_interpolation."""
from __future__ import annotations

import numpy as np

from app.model.lighting import (final_colour, light_term, light_vector, pane_constant, shade, spot_factor,
                                surface_terms, unit_or)


def interpolate(bary: np.ndarray, corner_values: np.ndarray) -> np.ndarray:
    """Σ_k bary_k · value_k per hit; corner_values is (H, 3, ...)."""
    return np.einsum("ik,ik...->i...", bary, corner_values)


def shade_gouraud(scene, hits, lights, bary, mistakes, term: str = "sum") -> np.ndarray:
    """Clamped colours at the three corners, interpolated (`term`: one pane of
    the terms view, app.model.lighting.TERMS)."""
    faces, m = hits.faces, scene.material
    corners = [final_colour(shade(hits.eye_vertices[faces[:, k]], hits.side * hits.vertex_normals[faces[:, k]],
                                  m, lights, scene.lighting, mistakes, term)) for k in range(3)]
    return interpolate(bary, np.stack(corners, axis=1))


def shade_phong(scene, hits, lights, bary, mistakes, term: str = "sum") -> np.ndarray:
    """Position and normal interpolated, the model per fragment (renormalised
    unless no_renormalize), or the lecture's own shader."""
    if "lecture_interpolation" in mistakes:
        return final_colour(lecture_phong(scene, hits, lights, bary, mistakes, term))
    points = interpolate(bary, hits.eye_vertices[hits.faces])
    normals = hits.side * interpolate(bary, hits.vertex_normals[hits.faces])
    return final_colour(shade(points, normals, scene.material, lights, scene.lighting, mistakes, term))


def lecture_phong(scene, hits, lights, bary, mistakes, term: str = "sum") -> np.ndarray:
    """The lecture's listing 1: N, V, each light's L and att·spot computed per
    vertex, interpolated, and used in the fragment as they are (unrenormalised)."""
    faces, lighting = hits.faces, scene.lighting
    P = hits.eye_vertices[faces].reshape(-1, 3)                     # (H·3, 3), corner by corner
    N = hits.vertex_normals[faces].reshape(-1, 3)                   # unit or zero
    shape = faces.shape + (3,)
    normal = hits.side * interpolate(bary, N.reshape(shape))
    view = interpolate(bary, unit_or(-P, N).reshape(shape))
    if lighting.viewer == "infinite":
        view = np.broadcast_to(np.array([0.0, 0.0, 1.0]), normal.shape)
    length = np.linalg.norm(normal, axis=-1)
    has_normal = np.isfinite(length) & (length > 1e-12)
    normal = np.where(has_normal[:, None], normal, 0.0)            # ambient only where none
    total = np.broadcast_to(pane_constant(scene.material, lighting, term), normal.shape).copy()
    for el in lights:
        L, att, _ = light_vector(el, P, N)
        att_spot = interpolate(bary, (att * spot_factor(el, L)).reshape(faces.shape))
        to_light = interpolate(bary, np.broadcast_to(L, P.shape).reshape(shape))
        terms = surface_terms(el.light, scene.material, normal, to_light, view, att_spot, lighting,
                              mistakes, normalize_r=True)
        total += light_term(terms, term)
    return total
