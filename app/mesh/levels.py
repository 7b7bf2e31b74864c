"""Levels of detail of a prepared mesh, each with its measured deviation.

Built once per mesh (cached on the PreparedMesh object) by repeated
quadric simplification (app.mesh.simplify), each level about a quarter of
the one before, down to MIN_TRIANGLES. A level's vertex normals are the full
mesh's interpolated normals at the full surface's point closest to the
vertex, so a level is lit as the full surface would be lit there.

What each level records, measured against the full mesh (vertex by vertex,
every full vertex up to MAX_SAMPLES, an even stride beyond):

- `distance`: the largest distance from a full vertex to the level's
  surface (a Hausdorff-like deviation, in the prepared mesh's local units),
  and `mean_distance`, its mean;
- `normal_angle`: the angle (radians) between a full vertex's normal and the
  level's interpolated normal at that vertex's closest point there that all
  but NORMAL_SHARE (0.05 %) of the full vertices stay within: half the 0.1 %
  of pixels that a level may get wrong (app.render.lod), as the largest
  angle is a handful of vertices on a bumpy mesh and twice the bound.

app.render.lod turns these into a bound on the picture's error for a frame.
"""
from __future__ import annotations

import dataclasses
import weakref
from dataclasses import dataclass

import numpy as np

from .model import MeshData, PreparedMesh
from .nearest import Rings, closest_on_rings
from .prepare import is_closed
from .simplify import simplify

MIN_FULL_TRIANGLES = 20_000  # below this a mesh is cheap enough as it is: no levels
MIN_TRIANGLES = 2_000        # the coarsest level is about this size
STEP = 4                     # each level about 1/STEP of the triangles of the one before
MAX_SAMPLES = 1 << 18        # full vertices measured per level
NORMAL_SHARE = 0.0005        # the share of full vertices whose normal may turn more than normal_angle


@dataclass(frozen=True, eq=False)
class Level:
    """One level of detail: a PreparedMesh in the full mesh's frame (same
    to_object and bounds), and its measured deviation from the full mesh."""
    mesh: PreparedMesh
    distance: float
    mean_distance: float
    normal_angle: float

    @property
    def triangles(self) -> int:
        return int(self.mesh.faces.shape[0])


_CACHE: "weakref.WeakKeyDictionary[PreparedMesh, tuple[Level, ...]]" = weakref.WeakKeyDictionary()


def levels_of(full: PreparedMesh) -> tuple[Level, ...]:
    """The mesh's levels of detail, coarsest first (empty for a small mesh);
    built on the first call for this mesh, then the same tuple."""
    levels = _CACHE.get(full)
    if levels is None:
        levels = _CACHE[full] = build_levels(full)
    return levels


def cached_levels(full: PreparedMesh) -> tuple[Level, ...] | None:
    """The levels if already built, else None (builds nothing); () for a
    mesh too small to have any."""
    if full.faces.shape[0] < MIN_FULL_TRIANGLES:
        return ()
    return _CACHE.get(full)


def build_levels(full: PreparedMesh) -> tuple[Level, ...]:
    if full.faces.shape[0] < MIN_FULL_TRIANGLES:
        return ()
    full_rings = Rings.of(full.faces, full.positions.shape[0])
    samples = _samples(full.positions.shape[0])
    levels: list[Level] = []
    positions, faces = full.positions, full.faces
    survivor = np.arange(full.positions.shape[0])  # full vertex -> vertex of the current level
    while faces.shape[0] // STEP >= MIN_TRIANGLES:
        step = simplify(positions, faces, faces.shape[0] // STEP)
        if step.faces.shape[0] >= faces.shape[0] * 0.9:  # the borders hold it: no coarser level to be had
            break
        survivor = step.survivor[survivor]
        positions, faces = step.positions, step.faces
        level = _level(full, full_rings, samples, positions, faces, survivor)
        if level is not None:
            levels.append(level)
    return tuple(reversed(levels))


def _samples(vertex_count: int) -> np.ndarray:
    stride = max(1, -(-vertex_count // MAX_SAMPLES))
    return np.arange(0, vertex_count, stride)


def _level(full: PreparedMesh, full_rings: Rings, samples: np.ndarray, positions: np.ndarray,
           faces: np.ndarray, survivor: np.ndarray) -> Level | None:
    """The level, or None where simplifying opened a closed mesh (culling
    would then show its holes)."""
    closed = is_closed(positions, faces)
    if full.closed and not closed:
        return None
    normals = _normals_from_full(full, full_rings, positions, survivor)
    rings = Rings.of(faces, positions.shape[0])
    distance, normal = closest_on_rings(full.positions[samples], survivor[samples], positions, normals, faces, rings)
    full_normals = full.normals[samples]
    lit = np.einsum("ij,ij->i", full_normals, full_normals) > 0  # a zero normal is lit by ambient alone
    cos = np.clip(np.einsum("ij,ij->i", full_normals[lit], normal[lit]), -1.0, 1.0)
    data = MeshData(positions, normals, faces, full.data.normals_from_file, full.data.name)
    mesh = dataclasses.replace(full, data=data, positions=positions, closed=closed)
    angle = float(np.arccos(np.quantile(cos, NORMAL_SHARE))) if cos.size else 0.0
    return Level(mesh, float(distance.max(initial=0.0)), float(distance.mean()), angle)


def _normals_from_full(full: PreparedMesh, full_rings: Rings, positions: np.ndarray,
                       survivor: np.ndarray) -> np.ndarray:
    """Each level vertex's normal: the full mesh's interpolated normal at the
    full surface's point closest to it, searched from the full vertex nearest
    to it among those collapsed into it."""
    gap = np.linalg.norm(full.positions - positions[survivor], axis=1)
    order = np.lexsort((gap, survivor))
    first = np.ones(order.size, bool)
    first[1:] = survivor[order][1:] != survivor[order][:-1]
    nearest = np.empty(positions.shape[0], np.int64)
    nearest[survivor[order][first]] = order[first]
    _, normals = closest_on_rings(positions, nearest, full.positions, full.normals, full.faces, full_rings)
    return normals


def adopt_levels(full: PreparedMesh, levels: tuple[Level, ...]) -> None:
    """Cache levels built elsewhere (the window's worker process) as `full`'s."""
    _CACHE[full] = tuple(levels)
