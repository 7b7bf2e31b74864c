"""Mesh arrays as the rest of the program sees them (trimesh stays at the edge)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class MeshData:
    """A triangle mesh in float64, ready to be prepared and uploaded.

    positions: (V, 3) float64, finite.
    normals:   (V, 3) float64, unit length, or exactly zero where the file gave a
               zero or non-finite normal (that corner is lit by ambient only).
    faces:     (F, 3) int64 indices into positions, counter-clockwise front.
    normals_from_file: True when the normals are the file's (or analytic, for
               built-ins), False when computed from the faces (all or some).
    position_ids: optional (V,) int64, equal exactly where positions are equal.
               Loaders that already merged vertices by position pass it on so
               that preparing does not redo that for millions of split vertices.
    """
    positions: np.ndarray
    normals: np.ndarray
    faces: np.ndarray
    normals_from_file: bool
    name: str = ""
    position_ids: np.ndarray | None = None

    @property
    def triangle_count(self) -> int:
        return int(self.faces.shape[0])

    @property
    def vertex_count(self) -> int:
        return int(self.positions.shape[0])


@dataclass(frozen=True, eq=False)
class PreparedMesh:
    """A mesh re-centred (and normalised if asked) in float64, ready for float32.

    positions are local coordinates near the origin; `to_object` (4x4 float64)
    maps them back to the scene's object space (identity when the mesh was
    normalised: the normalised mesh *is* the object). `closed` is True when
    every edge is shared by exactly two consistently oriented faces, so that a
    viewer outside it can never see a back face.
    """
    data: MeshData
    positions: np.ndarray
    to_object: np.ndarray
    closed: bool
    bounds_min: np.ndarray  # local-space bounding box, float64
    bounds_max: np.ndarray

    @property
    def normals(self) -> np.ndarray:
        return self.data.normals

    @property
    def faces(self) -> np.ndarray:
        return self.data.faces
