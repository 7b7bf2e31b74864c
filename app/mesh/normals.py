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

from .grouping import bits_for, group_keys, sort_with_order
from .vectors import cross, dot, length
from .weld import distinct, weld_exact


# Squared lengths in this range are computed without overflow or loss.
_SAFE_SQUARED = (1e-250, 1e250)


def unit_normals(normals: np.ndarray) -> np.ndarray:
    """Rows scaled to unit length in float64; zero or non-finite rows become 0."""
    normals = np.asarray(normals, np.float64)
    squared = dot(normals, normals)
    ordinary = (squared > _SAFE_SQUARED[0]) & (squared < _SAFE_SQUARED[1])
    # order="C": rows of 3 whatever the input's layout (a transposed (3, N) sum).
    unit = np.divide(normals, np.sqrt(np.where(ordinary, squared, 1.0))[:, None], order="C")
    special = np.flatnonzero(~ordinary)
    if special.size:
        unit[special] = _careful_unit(normals[special])
    return unit


def _careful_unit(normals: np.ndarray) -> np.ndarray:
    """Unit rows for tiny, huge, zero or non-finite vectors (zero for the last two)."""
    finite = np.all(np.isfinite(normals), axis=1)
    safe = np.where(finite[:, None], normals, 0.0)
    # Dividing by the largest component first keeps tiny and huge vectors
    # from underflowing or overflowing when squared.
    largest = np.abs(safe).max(axis=1, keepdims=True)
    scaled = np.divide(safe, largest, out=np.zeros_like(safe), where=largest > 0)
    size = length(scaled)[:, None]
    return np.divide(scaled, size, out=np.zeros_like(scaled), where=size > 0)


@dataclass(frozen=True)
class CornerNormals:
    """Computed normals: corners with the same ``group`` share ``normals[group]``."""
    group: np.ndarray    # (F, 3) int64
    normals: np.ndarray  # (G, 3) float64, unit or exactly zero


def corner_normals(positions: np.ndarray, faces: np.ndarray, crease_angle_deg: float = 180.0,
                   welded: tuple[np.ndarray, int] | None = None) -> CornerNormals:
    """Angle-weighted normals for every corner of ``faces``.

    Vertices at the same position are smoothed together (``welded``: the
    result of weld_exact(positions) if the caller has it). With a crease
    angle of 180 each position gets one normal; below, each fan of faces
    around it that is joined by smooth edges does. A zero-area face adds
    nothing.
    """
    welded = welded if welded is not None else weld_exact(positions)
    corners = faces if distinct(welded) else welded[0][faces]  # no copy when every point is its own
    count = welded[1]
    if crease_angle_deg >= 180.0:
        # One normal per position: summed face chunk by face chunk, so no
        # (F, 3) float64 normals and angles are kept (docs/limits.md).
        total = np.zeros((3, count))
        for part, face_normal, corner_angle in _face_geometry_chunks(positions, faces):
            _add_weighted(total, corners[part], corner_angle, face_normal)
        return CornerNormals(corners, unit_normals(total.T))
    face_normal, corner_angle = face_geometry(positions, faces)
    group, count = _smooth_fans(corners, face_normal, crease_angle_deg)
    total = np.zeros((3, count))
    for start in range(0, faces.shape[0], FACE_CHUNK):
        part = slice(start, start + FACE_CHUNK)
        _add_weighted(total, group[part], corner_angle[part], face_normal[part])
    del face_normal, corner_angle  # let go before the normals are made unit
    return CornerNormals(group, unit_normals(total.T))


# Coordinates up to this size have edge cross products far from overflow and
# underflow; beyond it the mesh is rescaled first.
_PLAIN_RANGE = (1e-100, 1e100)


# Faces per step of face_geometry: its temporaries (a dozen (n, 3) float64
# arrays) stay a few MB whatever the mesh's size (docs/limits.md).
FACE_CHUNK = 1 << 13


def face_geometry(positions: np.ndarray, faces: np.ndarray):
    """Unit face normals (zero for zero-area faces) and (F, 3) corner angles."""
    unit = np.empty((faces.shape[0], 3))
    angle = np.empty((faces.shape[0], 3))
    for part, part_unit, part_angle in _face_geometry_chunks(positions, faces):
        unit[part], angle[part] = part_unit, part_angle
    return unit, angle


def _face_geometry_chunks(positions: np.ndarray, faces: np.ndarray):
    """(slice of faces, their unit normals, their corner angles), FACE_CHUNK faces at a time."""
    positions = _rescaled(positions)
    for start in range(0, faces.shape[0], FACE_CHUNK):
        part = slice(start, start + FACE_CHUNK)
        yield (part, *_face_geometry(positions, faces[part]))


def _face_geometry(positions: np.ndarray, faces: np.ndarray):
    a, b, c = positions[faces[:, 0]], positions[faces[:, 1]], positions[faces[:, 2]]
    ab, bc, ca = b - a, c - b, a - c
    del a, b, c
    normal = cross(ab, -ca)
    squared = dot(normal, normal)
    tiny = np.flatnonzero(squared < _SAFE_SQUARED[0])
    if tiny.size:  # faces tiny beside the mesh (or of no area): their own scale
        ab[tiny], bc[tiny], ca[tiny] = _face_scaled(ab[tiny], bc[tiny], ca[tiny])
        normal[tiny] = cross(ab[tiny], -ca[tiny])
        squared[tiny] = dot(normal[tiny], normal[tiny])
    twice_area = np.sqrt(squared)
    unit = np.divide(normal, twice_area[:, None], out=np.zeros_like(normal),
                     where=twice_area[:, None] > 0)
    # |u x v| is twice the area at every corner, so atan2(2 area, u . v)
    # gives all three angles without two more cross products.
    dots = -np.stack([dot(ab, ca), dot(bc, ab), dot(ca, bc)], axis=1)
    return unit, np.arctan2(twice_area[:, None], dots)


def _rescaled(positions: np.ndarray) -> np.ndarray:
    """The positions scaled by a power of two to a largest coordinate in
    [0.5, 1) when they are far from it: exact, same directions and angles.
    ldexp scales in one step; multiplying by 2**1062 (for coordinates of
    1e-320, denormal) would overflow to infinity first."""
    largest = float(np.abs(positions).max()) if positions.size else 0.0
    if not largest or _PLAIN_RANGE[0] < largest < _PLAIN_RANGE[1]:
        return positions
    return np.ldexp(positions, -int(np.frexp(largest)[1]))


def _face_scaled(*edges: np.ndarray) -> tuple[np.ndarray, ...]:
    """Each face's edges scaled by a power of two to a largest component in
    [0.5, 1), so that their cross product neither underflows nor loses its
    direction (a face of edges 1e-170 in a mesh of size 1 has a cross
    product of 1e-340, zero in float64). Zero edges stay zero."""
    largest = np.max([np.abs(e).max(axis=1) for e in edges], axis=0)
    exponent = np.where(largest > 0, np.frexp(largest)[1], 0)[:, None]
    return tuple(np.ldexp(e, -exponent) for e in edges)


def any_face_has_area(positions: np.ndarray, faces: np.ndarray, chunk: int = FACE_CHUNK) -> bool:
    """Whether some triangle's corners are not on one line (in float64, after
    _face_scaled: no underflow). Chunk by chunk, so a usual mesh answers on
    its first faces, and a mesh of nothing but lines reads each face once."""
    for start in range(0, len(faces), chunk):
        corners = positions[faces[start:start + chunk]]
        u, v = _face_scaled(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        if np.any(np.cross(u, v)):
            return True
    return False


def _add_weighted(total: np.ndarray, group: np.ndarray, angle: np.ndarray, face_normal: np.ndarray) -> None:
    """Add each corner's angle-weighted face normal to its group's column of
    `total` (3, G), in corner order, as one bincount over all corners would
    (an axis is a contiguous row: np.add.at's fast path)."""
    flat_group = group.reshape(-1)
    for c in range(3):
        np.add.at(total[c], flat_group, (angle * face_normal[:, c:c + 1]).reshape(-1))


def _smooth_fans(corners: np.ndarray, face_normal: np.ndarray,
                 crease_angle_deg: float) -> tuple[np.ndarray, int]:
    """Group corners that share a position and are joined by smooth edges."""
    first, second = _corner_pairs_across_smooth_edges(corners, face_normal, crease_angle_deg)
    labels = connected_components(corners.size, first, second)
    group, representative, _ = group_keys(labels, bits_for(corners.size - 1))
    return group.reshape(corners.shape), int(representative.shape[0])


def _corner_pairs_across_smooth_edges(corners, face_normal, crease_angle_deg):
    """Pairs of corner ids (3f+k) at the same vertex of two smoothly joined faces."""
    start = corners.reshape(-1)
    end = corners[:, [1, 2, 0]].reshape(-1)
    half_edge = np.flatnonzero(start != end)
    low = np.minimum(start[half_edge], end[half_edge])
    high = np.maximum(start[half_edge], end[half_edge])
    width = int(corners.max()) + 1
    key, order = sort_with_order(low * width + high, bits_for(width * width - 1))
    half_edge = half_edge[order]
    # An edge is a hinge when exactly two half-edges share it.
    same = key[1:] == key[:-1]
    lone_before = np.concatenate(([True], ~same[:-1]))
    lone_after = np.concatenate((~same[1:], [True]))
    hinge = np.flatnonzero(same & lone_before & lone_after)
    one, two = half_edge[hinge], half_edge[hinge + 1]
    normal_one, normal_two = face_normal[one // 3], face_normal[two // 3]
    cosine = np.einsum("ec,ec->e", normal_one, normal_two)
    # A zero-area face (zero normal) has no direction: it joins nothing.
    directed = np.any(normal_one != 0, axis=1) & np.any(normal_two != 0, axis=1)
    smooth = directed & (cosine >= np.cos(np.radians(crease_angle_deg)))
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
