"""Newell's teapot: 32 bicubic Bezier patches tessellated with analytic normals.

The patch file is z-up; our world is y-up, so file (x, y, z) becomes
(x, z, -y): a rotation (right-handed kept) that leaves the spout along +x.
"""
from __future__ import annotations

from functools import lru_cache
from importlib import resources

import numpy as np

from .model import MeshData

# Grid cells per patch side: 16 keeps Gouraud highlights round on the body
# at 16,384 triangles, still instant to build.
DEFAULT_STEPS = 16
_FILE_TO_WORLD = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
# Where the derivatives vanish (a patch edge collapsed to a point) the normal
# is taken this far inside the patch, in parameter units.
_NUDGE = 1e-6


def teapot_mesh(steps: int = DEFAULT_STEPS) -> MeshData:
    """The teapot in file units (about 6.5 wide), outward normals, y up."""
    control = control_points()
    t = np.linspace(0.0, 1.0, steps + 1)
    positions = _evaluate(control, t)
    _snap_collapsed_edges(positions, control)
    normals = _outward_normals(control, t)
    faces = _patch_faces(control.shape[0], steps)
    faces = _drop_collapsed_faces(positions.reshape(-1, 3), faces)
    return MeshData(
        positions=positions.reshape(-1, 3) @ _FILE_TO_WORLD.T,
        normals=normals.reshape(-1, 3) @ _FILE_TO_WORLD.T,
        faces=faces,
        normals_from_file=True,
        name="builtin:teapot",
    )


@lru_cache(maxsize=1)
def control_points() -> np.ndarray:
    """(32, 4, 4, 3) control points, file coordinates (z up)."""
    text = resources.files(__package__).joinpath("data/newell-teapot-patches.txt").read_text()
    lines = [line for line in text.splitlines() if line.strip()]
    patch_count = int(lines[0])
    patches = np.array([[int(i) for i in line.split(",")] for line in lines[1:1 + patch_count]])
    point_count = int(lines[1 + patch_count])
    points = np.array([[float(c) for c in line.split(",")]
                       for line in lines[2 + patch_count:2 + patch_count + point_count]])
    control = points[patches - 1].reshape(patch_count, 4, 4, 3)
    control.setflags(write=False)
    return control


def bernstein(t: np.ndarray) -> np.ndarray:
    """(n, 4) cubic Bernstein basis at parameters t."""
    s = 1.0 - t
    return np.stack([s ** 3, 3 * t * s * s, 3 * t * t * s, t ** 3], axis=-1)


def bernstein_derivative(t: np.ndarray) -> np.ndarray:
    """(n, 4) derivatives of the cubic Bernstein basis at parameters t."""
    s = 1.0 - t
    return np.stack([-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t], axis=-1)


def _evaluate(control: np.ndarray, t: np.ndarray) -> np.ndarray:
    basis = bernstein(t)
    return np.einsum("ui,vj,pijc->puvc", basis, basis, control)


def _derivatives(control, u, v):
    """dB/du and dB/dv at matching (..., ) parameter arrays u, v per patch."""
    bu, bv = bernstein(u), bernstein(v)
    du, dv = bernstein_derivative(u), bernstein_derivative(v)
    along_u = np.einsum("p...i,p...j,pijc->p...c", du, bv, control)
    along_v = np.einsum("p...i,p...j,pijc->p...c", bu, dv, control)
    return along_u, along_v


def _outward_normals(control: np.ndarray, t: np.ndarray) -> np.ndarray:
    """(P, n, n, 3) unit normals; the file's patches all have dB/dv x dB/du outward."""
    patches = control.shape[0]
    u, v = np.meshgrid(t, t, indexing="ij")
    u = np.broadcast_to(u, (patches,) + u.shape)
    v = np.broadcast_to(v, (patches,) + v.shape)
    along_u, along_v = _derivatives(control, u, v)
    normal = np.cross(along_v, along_u)
    length = np.linalg.norm(normal, axis=-1)
    scale = (np.linalg.norm(along_u, axis=-1).max(axis=(1, 2)) *
             np.linalg.norm(along_v, axis=-1).max(axis=(1, 2)))[:, None, None]
    collapsed = length <= 1e-9 * scale
    if np.any(collapsed):
        inside_u = np.clip(u[collapsed], _NUDGE, 1 - _NUDGE)
        inside_v = np.clip(v[collapsed], _NUDGE, 1 - _NUDGE)
        patch = np.nonzero(collapsed)[0]
        nudged_u, nudged_v = _derivatives(control[patch], inside_u[:, None], inside_v[:, None])
        normal[collapsed] = np.cross(nudged_v[:, 0], nudged_u[:, 0])
    return normal / np.linalg.norm(normal, axis=-1, keepdims=True)


def _snap_collapsed_edges(positions: np.ndarray, control: np.ndarray) -> None:
    """Make a patch edge whose four control points coincide exactly one point.

    Bernstein weights do not sum to exactly 1 in floating point, so without
    this the lid's top and the bottom's centre would be a cluster of points
    a rounding error apart instead of one.
    """
    edges = ((np.s_[0, :], control[:, 0, :]), (np.s_[-1, :], control[:, -1, :]),
             (np.s_[:, 0], control[:, :, 0]), (np.s_[:, -1], control[:, :, -1]))
    for where, edge_points in edges:
        same = np.all(edge_points == edge_points[:, :1], axis=(1, 2))
        for patch in np.flatnonzero(same):
            positions[patch][where] = edge_points[patch, 0]


def _patch_faces(patches: int, steps: int) -> np.ndarray:
    """Two triangles per grid cell, counter-clockwise seen from outside."""
    grid = np.arange((steps + 1) ** 2).reshape(steps + 1, steps + 1)
    a, b = grid[:-1, :-1].ravel(), grid[1:, :-1].ravel()
    c, d = grid[1:, 1:].ravel(), grid[:-1, 1:].ravel()
    # dB/dv x dB/du is outward, so (u,v) -> (u,v+1) -> (u+1,v+1) turns counter-clockwise.
    cell = np.concatenate([np.stack([a, d, c], 1), np.stack([a, c, b], 1)])
    offsets = np.arange(patches)[:, None, None] * (steps + 1) ** 2
    return (cell[None] + offsets).reshape(-1, 3).astype(np.int64)


def _drop_collapsed_faces(positions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Leave out the zero-area triangles that touch a collapsed edge twice."""
    corner = positions[faces]
    distinct = (np.any(corner[:, 0] != corner[:, 1], axis=1) &
                np.any(corner[:, 1] != corner[:, 2], axis=1) &
                np.any(corner[:, 2] != corner[:, 0], axis=1))
    return faces[distinct]
