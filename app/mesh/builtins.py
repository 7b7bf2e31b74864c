"""Built-in meshes (``builtin:NAME``), all with analytic normals."""
from __future__ import annotations

import numpy as np

from app.messages import quoted

from .errors import MeshError
from .model import MeshData

PREFIX = "builtin:"
MAX_ICOSPHERE_LEVEL = 8
# The plane is a grid rather than two triangles: Gouraud shading evaluates
# light at vertices only, and with four corners a spot or a close point light
# on the plane would vanish entirely instead of showing Gouraud's blur.
PLANE_CELLS = 32
TORUS_MAJOR, TORUS_MINOR = 1.0, 0.4
TORUS_SEGMENTS, TORUS_SIDES = 64, 32


def builtin_mesh(source: str) -> MeshData:
    """The mesh named by ``builtin:plane|cube|torus|teapot|icosphere:N``."""
    name = check_builtin(source)
    if name.startswith("icosphere:"):
        return icosphere(_icosphere_level(name, source))
    return {"plane": plane, "cube": cube, "torus": torus, "teapot": _teapot}[name]()


def check_builtin(source: str) -> str:
    """The name after ``builtin:``, or MeshError if it names no built-in;
    nothing is built (the command line checks --mesh before anything else)."""
    name = source[len(PREFIX):] if source.startswith(PREFIX) else source
    if name.startswith("icosphere:"):
        _icosphere_level(name, source)
    elif name not in BUILTIN_NAMES:
        known = ", ".join(PREFIX + n for n in (*BUILTIN_NAMES, "icosphere:N"))
        raise MeshError(source, f"unknown built-in mesh (known: {known})")
    return name


BUILTIN_NAMES = ("plane", "cube", "torus", "teapot")
# Where each built-in's normals come from (a built-in has no file to take them
# from), as the Mesh panel says it after "normals ".
NORMALS_ORIGIN = {"plane": "of the plane (+z)", "cube": "of each side (sharp edges)",
                  "torus": "from the torus surface", "teapot": "from its Bezier patches",
                  "icosphere": "from the sphere"}


def normals_origin(source: str) -> str:
    """Where the normals of the built-in `source` come from: the surface it is made of."""
    return NORMALS_ORIGIN[check_builtin(source).split(":")[0]]


def _teapot() -> MeshData:
    from .teapot import teapot_mesh
    return teapot_mesh()


def _icosphere_level(name: str, source: str) -> int:
    text = name[len("icosphere:"):]
    # The length test first: int() of thousands of digits is slow, then refused.
    if not (text.isascii() and text.isdigit() and len(text) <= 3) or int(text) > MAX_ICOSPHERE_LEVEL:
        raise MeshError(source, f"icosphere level must be a whole number from 0 to "
                                f"{MAX_ICOSPHERE_LEVEL}, got {quoted(text)}")
    return int(text)


def plane(cells: int = PLANE_CELLS) -> MeshData:
    """The square [-1, 1]^2 at z = 0, facing +z, as a cells x cells grid."""
    ticks = np.linspace(-1.0, 1.0, cells + 1)
    x, y = np.meshgrid(ticks, ticks, indexing="ij")
    positions = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    grid = np.arange(x.size).reshape(x.shape)
    a, b = grid[:-1, :-1].ravel(), grid[1:, :-1].ravel()
    c, d = grid[1:, 1:].ravel(), grid[:-1, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    normals = np.tile([0.0, 0.0, 1.0], (x.size, 1))
    return MeshData(positions, normals, faces.astype(np.int64), True, "builtin:plane")


def cube() -> MeshData:
    """Side 2 centred at the origin; four vertices per side for sharp normals."""
    positions, normals, faces = [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            normal = np.zeros(3)
            normal[axis] = sign
            # u x v = normal, so the corners below run counter-clockwise.
            u = np.roll(normal, 1)
            v = np.cross(normal, u)
            base = len(positions)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                positions.append(normal + du * u + dv * v)
                normals.append(normal)
            faces += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return MeshData(np.array(positions), np.array(normals), np.array(faces, np.int64),
                    True, "builtin:cube")


def torus(segments: int = TORUS_SEGMENTS, sides: int = TORUS_SIDES) -> MeshData:
    """Ring of major radius 1 around the z axis (facing the default camera),
    tube radius 0.4; the seams share vertices, so it is closed."""
    around = 2 * np.pi * np.arange(segments) / segments
    tube = 2 * np.pi * np.arange(sides) / sides
    theta, phi = np.meshgrid(around, tube, indexing="ij")
    normals = np.stack([np.cos(phi) * np.cos(theta), np.cos(phi) * np.sin(theta),
                        np.sin(phi)], axis=-1).reshape(-1, 3)
    ring = np.stack([np.cos(theta), np.sin(theta), np.zeros_like(theta)], -1).reshape(-1, 3)
    positions = TORUS_MAJOR * ring + TORUS_MINOR * normals
    grid = np.arange(segments * sides).reshape(segments, sides)
    a, b = grid, np.roll(grid, -1, axis=0)
    c, d = np.roll(b, -1, axis=1), np.roll(grid, -1, axis=1)
    # Along theta then along phi is counter-clockwise seen from outside.
    faces = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                            np.stack([a, c, d], -1).reshape(-1, 3)])
    return MeshData(positions, normals, faces.astype(np.int64), True, "builtin:torus")


def icosphere(level: int) -> MeshData:
    """Unit sphere: an icosahedron split ``level`` times (20 * 4**level faces),
    each new vertex pushed onto the sphere; normals equal positions."""
    positions, faces = _icosahedron()
    for _ in range(level):
        positions, faces = _subdivide(positions, faces)
    return MeshData(positions, positions.copy(), faces, True, f"builtin:icosphere:{level}")


def _icosahedron() -> tuple[np.ndarray, np.ndarray]:
    g = (1.0 + 5.0 ** 0.5) / 2.0
    points = np.array([[-1, g, 0], [1, g, 0], [-1, -g, 0], [1, -g, 0],
                       [0, -1, g], [0, 1, g], [0, -1, -g], [0, 1, -g],
                       [g, 0, -1], [g, 0, 1], [-g, 0, -1], [-g, 0, 1]], float)
    faces = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
                      [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
                      [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
                      [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]], np.int64)
    return _on_sphere(points), faces


def _on_sphere(points: np.ndarray) -> np.ndarray:
    return points / np.linalg.norm(points, axis=1, keepdims=True)


def _subdivide(positions: np.ndarray, faces: np.ndarray):
    """Split every triangle into four through its edge midpoints (shared)."""
    a, b, c = faces.T
    edges = np.stack([np.stack([a, b], 1), np.stack([b, c], 1), np.stack([c, a], 1)])
    low, high = edges.min(axis=2), edges.max(axis=2)
    key = low * positions.shape[0] + high
    unique_key, midpoint = np.unique(key.ravel(), return_inverse=True)
    ends = np.stack([unique_key // positions.shape[0], unique_key % positions.shape[0]], 1)
    middles = _on_sphere(positions[ends[:, 0]] + positions[ends[:, 1]])
    mid_ab, mid_bc, mid_ca = (midpoint.reshape(3, -1) + positions.shape[0])
    new_faces = np.concatenate([
        np.stack([a, mid_ab, mid_ca], 1), np.stack([mid_ab, b, mid_bc], 1),
        np.stack([mid_ca, mid_bc, c], 1), np.stack([mid_ab, mid_bc, mid_ca], 1)])
    return np.concatenate([positions, middles]), new_faces
