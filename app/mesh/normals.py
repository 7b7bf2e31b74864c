"""Vertex normals: unit file normals, and angle-weighted ones computed from faces.

Each face adds its unit normal to its corners weighted by the corner's angle
(Thürmer and Wüthrich), so the result does not depend on how a surface was cut
into triangles. Faces meeting across an edge at more than the crease angle
are not smoothed together (as Blender's auto smooth does): the corners around
a vertex fall into fans separated by sharp edges, and each fan gets its own
normal.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .weld import weld_exact


def unit_normals(normals: np.ndarray) -> np.ndarray:
    """Rows scaled to unit length in float64; zero or non-finite rows become 0."""
    normals = np.asarray(normals, np.float64)
    finite = np.all(np.isfinite(normals), axis=1)
    safe = np.where(finite[:, None], normals, 0.0)
    # Dividing by the largest component first keeps tiny and huge vectors
    # from underflowing or overflowing when squared.
    largest = np.max(np.abs(safe), axis=1, keepdims=True)
    scaled = np.divide(safe, largest, out=np.zeros_like(safe), where=largest > 0)
    length = np.linalg.norm(scaled, axis=1, keepdims=True)
    return np.divide(scaled, length, out=np.zeros_like(scaled), where=length > 0)


@dataclass(frozen=True)
class CornerNormals:
    """Computed normals: corners with the same ``group`` share ``normals[group]``."""
    group: np.ndarray    # (F, 3) int64
    normals: np.ndarray  # (G, 3) float64, unit or exactly zero


def corner_normals(positions: np.ndarray, faces: np.ndarray,
                   crease_angle_deg: float = 180.0) -> CornerNormals:
    """Angle-weighted normals for every corner of ``faces``.

    Vertices at the same position are smoothed together. With a crease angle
    of 180 each position gets one normal; below, each fan of faces around it
    that is joined by smooth edges does. A zero-area face adds nothing.
    """
    welded, count = weld_exact(positions)
    corners = welded[faces]
    face_normal, corner_angle = face_geometry(positions, faces)
    weight = corner_angle[:, :, None] * face_normal[:, None, :]
    if crease_angle_deg >= 180.0:
        group, count = corners, count
    else:
        group, count = _smooth_fans(corners, face_normal, crease_angle_deg)
    return CornerNormals(group, unit_normals(_sum_by(group, weight, count)))


def face_geometry(positions: np.ndarray, faces: np.ndarray):
    """Unit face normals (zero for zero-area faces) and (F, 3) corner angles."""
    # A power-of-two rescale is exact and keeps cross products of 1e-200 or
    # 1e200 sized edges from underflowing or overflowing.
    largest = float(np.max(np.abs(positions))) if positions.size else 0.0
    scale = np.ldexp(1.0, -np.frexp(largest)[1]) if largest > 0 else 1.0
    corner = positions[faces] * scale
    edge_next = np.roll(corner, -1, axis=1) - corner
    edge_prev = np.roll(corner, 1, axis=1) - corner
    cross = np.cross(edge_next[:, 0], edge_prev[:, 0])
    twice_area = np.linalg.norm(cross, axis=1)
    unit = np.divide(cross, twice_area[:, None], out=np.zeros_like(cross),
                     where=twice_area[:, None] > 0)
    # |a x b| is the same at every corner, so atan2(|a x b|, a . b) gives all
    # three angles without two more cross products.
    dots = np.einsum("fkc,fkc->fk", edge_next, edge_prev)
    return unit, np.arctan2(twice_area[:, None], dots)


def _sum_by(group: np.ndarray, weight: np.ndarray, count: int) -> np.ndarray:
    flat_group = group.reshape(-1)
    flat_weight = weight.reshape(-1, 3)
    return np.stack([np.bincount(flat_group, flat_weight[:, c], minlength=count)
                     for c in range(3)], axis=1)


def _smooth_fans(corners: np.ndarray, face_normal: np.ndarray,
                 crease_angle_deg: float) -> tuple[np.ndarray, int]:
    """Group corners that share a position and are joined by smooth edges."""
    first, second = _corner_pairs_across_smooth_edges(corners, face_normal, crease_angle_deg)
    labels = connected_components(corners.size, first, second)
    _, group = np.unique(labels, return_inverse=True)
    return group.reshape(corners.shape), int(group.max()) + 1 if group.size else 0


def _corner_pairs_across_smooth_edges(corners, face_normal, crease_angle_deg):
    """Pairs of corner ids (3f+k) at the same vertex of two smoothly joined faces."""
    start = corners.reshape(-1)
    end = np.roll(corners, -1, axis=1).reshape(-1)
    half_edge = np.flatnonzero(start != end)
    low = np.minimum(start[half_edge], end[half_edge])
    high = np.maximum(start[half_edge], end[half_edge])
    key = low * (int(corners.max()) + 1) + high
    order = np.argsort(key, kind="stable")
    key, half_edge = key[order], half_edge[order]
    # An edge is a hinge when exactly two half-edges share it.
    same = key[1:] == key[:-1]
    lone_before = np.concatenate(([True], ~same[:-1]))
    lone_after = np.concatenate((~same[1:], [True]))
    hinge = np.flatnonzero(same & lone_before & lone_after)
    one, two = half_edge[hinge], half_edge[hinge + 1]
    face_one, face_two = one // 3, two // 3
    cosine = np.einsum("ec,ec->e", face_normal[face_one], face_normal[face_two])
    smooth = cosine >= np.cos(np.radians(crease_angle_deg))
    # A zero-area face has no direction: it joins nothing.
    smooth &= (np.abs(face_normal[face_one]).sum(1) > 0) & (np.abs(face_normal[face_two]).sum(1) > 0)
    one, two = one[smooth], two[smooth]
    one_next = one - one % 3 + (one % 3 + 1) % 3
    two_next = two - two % 3 + (two % 3 + 1) % 3
    # Match each end of edge one with the corner of face two at the same vertex.
    aligned = start[one] == start[two]
    first = np.concatenate((one, one_next))
    second = np.concatenate((np.where(aligned, two, two_next), np.where(aligned, two_next, two)))
    return first, second


def connected_components(count: int, first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """A label per node, equal for nodes joined by (first[i], second[i]) links.

    Vectorised union-find: hook the larger root under the smaller, then jump
    pointers until every node points at its root; a few rounds suffice.
    """
    label = np.arange(count)
    while True:
        root_one, root_two = label[first], label[second]
        differ = root_one != root_two
        if not np.any(differ):
            return label
        low = np.minimum(root_one[differ], root_two[differ])
        high = np.maximum(root_one[differ], root_two[differ])
        np.minimum.at(label, high, low)
        while True:
            jumped = label[label]
            if np.array_equal(jumped, label):
                break
            label = jumped
