"""A million-triangle OBJ height field for the load benchmark: every face
written with `f v//vn`, normals shared per vertex or one per face (the worst
case for a loader: 3M distinct corners)."""
from __future__ import annotations

import numpy as np


def write_million_triangle_obj(path, per_face_normals=False):
    """A 709 x 709 height field: 502,681 v (and vn), 1,002,528 triangles."""
    n = 709
    x, y = np.meshgrid(np.linspace(-1, 1, n), np.linspace(-1, 1, n), indexing="ij")
    positions = np.stack([x, y, 0.2 * np.sin(3 * x) * np.cos(2 * y)], -1).reshape(-1, 3)
    grid = np.arange(n * n).reshape(n, n)
    a, b, c, d = (grid[:-1, :-1].ravel(), grid[1:, :-1].ravel(),
                  grid[1:, 1:].ravel(), grid[:-1, 1:].ravel())
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    if per_face_normals:
        corner = positions[faces]
        normals = np.cross(corner[:, 1] - corner[:, 0], corner[:, 2] - corner[:, 0])
        normal_index = np.repeat(np.arange(len(faces))[:, None], 3, axis=1)
    else:
        normals = np.c_[-0.6 * np.cos(3 * x).ravel() * np.cos(2 * y).ravel(),
                        0.4 * np.sin(3 * x).ravel() * np.sin(2 * y).ravel(), np.ones(n * n)]
        normal_index = faces
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    with open(path, "w") as out:
        np.savetxt(out, positions, fmt="v %.6f %.6f %.6f")
        np.savetxt(out, normals, fmt="vn %.6f %.6f %.6f")
        corners = np.stack([faces + 1, normal_index + 1], axis=2).reshape(-1, 6)
        np.savetxt(out, corners, fmt="f %d//%d %d//%d %d//%d")
    return len(faces)
