"""The finer surface a mesh stands for, placed exactly over it: what the
error view shades per fragment as its reference.

Built-ins with an analytic surface are tessellated again, far finer (the
sphere, the torus, the teapot's Bézier patches). A mesh from a file becomes
its PN-triangle surface (app.mesh.pn_triangles) at a finer level. The plane
and the cube are flat: no finer surface differs from them, and None says so.
"""
from __future__ import annotations

import math

import numpy as np

from .assemble import split_vertices
from .builtins import PREFIX, icosphere, torus
from .errors import MeshError
from .model import MeshData, PreparedMesh
from .normals import corner_normals
from .pn_triangles import pn_refine
from .prepare import prepare
from .weld import weld_exact

SPHERE_LEVEL = 7                   # 327,680 triangles: facets far below a pixel
TORUS_SEGMENTS, TORUS_SIDES = 512, 256   # 262,144 triangles, 8x finer each way
TEAPOT_STEPS = 64                  # 262,144 triangles, 4x finer each way than the built-in's
FLAT = ("plane", "cube")
# A file mesh's PN surface is split as finely as keeps it near PN_TARGET
# triangles (at most PN_MAX_SEGMENTS per edge) and never past PN_BUDGET.
PN_TARGET = 500_000
PN_MAX_SEGMENTS = 16
PN_BUDGET = 2_000_000
# Where a file splits its normals (per-face normals, a hard edge), the
# reference smooths across edges whose faces meet at less than this (or the
# mesh's own crease angle, if smaller): a box keeps its edges, a curved
# surface written with flat normals becomes smooth.
SHARP_EDGE_DEG = 60.0


class ReferenceTooLarge(MeshError):
    """The mesh is too large for a finer reference within PN_BUDGET."""


def pn_segments(triangles: int) -> int:
    """Segments per edge for a file mesh of `triangles`; ReferenceTooLarge past the budget."""
    triangles = max(triangles, 1)
    near_target = max(2, min(PN_MAX_SEGMENTS, math.isqrt(PN_TARGET // triangles)))
    segments = min(near_target, math.isqrt(PN_BUDGET // triangles))
    if segments < 2:
        raise ReferenceTooLarge(
            "reference", f"{triangles} triangles split into 4 each would be {4 * triangles}, "
                         f"more than the {PN_BUDGET} a reference may have")
    return segments


def finer_source_data(source: str, coarse: MeshData, crease_angle_deg: float) -> MeshData | None:
    """The finer surface of `source` (whose read mesh is `coarse`), before placing; None when flat."""
    name = source[len(PREFIX):] if source.startswith(PREFIX) else None
    if name is None:
        return pn_refine(smooth_seams(coarse, min(crease_angle_deg, SHARP_EDGE_DEG)),
                         pn_segments(coarse.triangle_count))
    if name in FLAT:
        return None
    if name.startswith("icosphere:"):
        return icosphere(SPHERE_LEVEL) if int(name.split(":")[1]) < SPHERE_LEVEL else None
    if name == "torus":
        return torus(TORUS_SEGMENTS, TORUS_SIDES)
    if name == "teapot":
        from .teapot import teapot_mesh
        return teapot_mesh(TEAPOT_STEPS)
    raise MeshError(source, "no finer reference for this built-in mesh")


def finer_mesh(source: str, coarse: PreparedMesh, normalize: bool,
               crease_angle_deg: float) -> PreparedMesh | None:
    """The finer surface placed in `coarse`'s frame (same centre and scale), or None when flat."""
    data = finer_source_data(source, coarse.data, crease_angle_deg)
    return None if data is None else prepare(data, normalize, frame_of=coarse.data)


def smooth_seams(data: MeshData, sharp_deg: float) -> MeshData:
    """`data` with its normal seams smoothed where faces meet at under `sharp_deg`.

    A position where every corner has the same normal keeps it; where the
    corners disagree, they get the angle-weighted normals of the faces
    there (split only across sharper edges), so PN triangles see one
    smooth surface instead of one flat facet per face.
    """
    ids, count = ((data.position_ids, int(data.position_ids.max()) + 1)
                  if data.position_ids is not None else weld_exact(data.positions))
    _, first = np.unique(ids, return_index=True)
    first_of = np.zeros(count, np.int64)
    first_of[ids[first]] = first
    differs = np.any(data.normals != data.normals[first_of[ids]], axis=1)
    seam = np.bincount(ids, differs, minlength=count) > 0
    if not seam.any():
        return data
    computed = corner_normals(data.positions, data.faces, sharp_deg, (ids, count))
    at_seam = seam[ids[data.faces]]
    source = np.where(at_seam, computed.group + data.vertex_count, data.faces)
    table = np.concatenate([data.normals, computed.normals])
    # One vertex per (position, normal): faces in position ids, so copies of a
    # point that now share a normal become one vertex again.
    faces, vertex_place, vertex_normal = split_vertices(ids[data.faces], source)
    return MeshData(data.positions[first_of[vertex_place]], table[vertex_normal], faces, False, data.name,
                    vertex_place)
