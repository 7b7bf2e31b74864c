"""One simplification step by quadric edge collapse (fast-simplification).

fast-simplification (Fast-Quadric-Mesh-Simplification, with wheels for
every platform) collapses edges by their quadric error and places each
survivor where that error is least. It knows positions only: normals are
the caller's (app.mesh.levels takes them from the full surface).

Hard edges and open borders survive: a file's crease is a seam of split
vertices (same position, different normals), which to the simplifier is a
border between two pieces, and with ``preserve_border`` no edge touching a
border vertex collapses. Both sides of a seam keep their vertices where they
were, so no crack opens and the crease stays as sharp as the file made it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Simplified:
    """positions (W, 3) float64, faces (G, 3) int64, and survivor[v]: the
    output vertex each input vertex was collapsed into (or is)."""
    positions: np.ndarray
    faces: np.ndarray
    survivor: np.ndarray


def simplify(positions: np.ndarray, faces: np.ndarray, target_triangles: int) -> Simplified:
    """About `target_triangles` triangles (the simplifier stops earlier where
    only border-touching edges are left)."""
    import fast_simplification  # only here: a mesh drawn in full needs none of it

    points = np.ascontiguousarray(positions, np.float64)
    triangles = np.ascontiguousarray(faces, np.int32)
    out_points, out_faces, collapses = fast_simplification.simplify(
        points, triangles, target_count=int(target_triangles), return_collapses=True, preserve_border=True)
    # The replay gives the mapping of every input vertex; its points are the
    # collapses' endpoints, the simplifier's own are the quadric-optimal ones.
    _, replay_faces, survivor = fast_simplification.replay_simplification(points, triangles, collapses)
    if replay_faces.shape != out_faces.shape or not np.array_equal(replay_faces, out_faces):
        raise RuntimeError("fast-simplification's replay disagrees with its simplification")
    return Simplified(np.asarray(out_points, np.float64), np.asarray(out_faces, np.int64),
                      np.asarray(survivor, np.int64))
