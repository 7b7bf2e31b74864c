"""Camera, projection, model and normal matrices in float64 (gluLookAt and
gluPerspective conventions; column vectors, so p_eye = view @ model @ p)."""
from __future__ import annotations

import numpy as np

from app.scene.model import Camera, Transform


def _unit(v: np.ndarray) -> np.ndarray:
    v = v / np.abs(v).max()  # first to about 1: the squared length of 1e200 would overflow
    return v / np.linalg.norm(v)


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a × b for two 3-vectors (np.cross costs ten times more on this size)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def look_at(eye, target, up) -> np.ndarray:
    """World-to-eye matrix: the eye at the origin looking down -z (gluLookAt)."""
    eye = np.asarray(eye, dtype=np.float64)
    forward = _unit(np.asarray(target, dtype=np.float64) - eye)
    side = _unit(cross3(forward, np.asarray(up, dtype=np.float64)))
    true_up = cross3(side, forward)
    view = np.identity(4)
    view[0, :3], view[1, :3], view[2, :3] = side, true_up, -forward
    view[:3, 3] = -view[:3, :3] @ eye
    return view


def perspective(fov_y_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    """Eye-to-clip matrix (gluPerspective)."""
    f = 1.0 / np.tan(np.radians(fov_y_deg) / 2.0)
    proj = np.zeros((4, 4))
    proj[0, 0] = f / aspect
    proj[1, 1] = f
    proj[2, 2] = (far + near) / (near - far)
    proj[2, 3] = 2.0 * far * near / (near - far)
    proj[3, 2] = -1.0
    return proj


def view_matrix(camera: Camera) -> np.ndarray:
    return look_at(camera.eye, camera.target, camera.up)


def projection_matrix(camera: Camera, width: int, height: int) -> np.ndarray:
    return perspective(camera.fov_y_deg, width / height, camera.near, camera.far)


def _rotation(axis: int, degrees: float) -> np.ndarray:
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    rot = np.identity(4)
    rot[i, i], rot[i, j], rot[j, i], rot[j, j] = c, -s, s, c
    return rot


def model_matrix(transform: Transform) -> np.ndarray:
    """M = T · Rz · Ry · Rx · S: scale first, rotate about x, then y, then z."""
    translate = np.identity(4)
    translate[:3, 3] = transform.translate
    scale = np.diag([*transform.scale, 1.0])
    rx, ry, rz = (_rotation(a, d) for a, d in enumerate(transform.rotate_deg))
    return translate @ rz @ ry @ rx @ scale


def normal_matrix(model_view: np.ndarray) -> np.ndarray:
    """Inverse transpose of the upper 3x3 of view·M, scaled so its largest entry
    is 1: normals are renormalised after it anyway, and the rescale keeps tiny or
    huge model scales from overflowing float32 on upload."""
    inv_t = np.linalg.inv(model_view[:3, :3]).T
    return inv_t / np.abs(inv_t).max()


def mirrors(model_view: np.ndarray) -> bool:
    """True when the transform mirrors (negative determinant): front and back swap."""
    sign, _ = np.linalg.slogdet(model_view[:3, :3])  # the sign alone: det may overflow
    return bool(sign < 0.0)


def transform_points(matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply a 4x4 affine or projective matrix to (N, 3) points (w divided out)."""
    homo = points @ matrix[:3, :3].T + matrix[:3, 3]
    if np.array_equal(matrix[3], [0.0, 0.0, 0.0, 1.0]):
        return homo
    w = points @ matrix[3, :3] + matrix[3, 3]
    return homo / w[:, None]
