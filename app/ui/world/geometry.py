"""What the World view draws, as world-space line segments: the camera's
frustum up to its target, each light (a marker at a point or spot light, its
direction, the cone's rim at δ and the soft edge's inner rim at γ = δ −
edge_deg, arrows along a directional light), and the probed point's N, L, V
and R. Pure numpy, float64; app.ui.world.draw uploads them.

Every shape is sized by `unit`, a length proportional to the scene (the
camera's distance to its target), so it reads the same at any scale."""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from app.model.probe import Probe
from app.model.probe_arrows import COLOURS, probe_arrows
from app.model.transforms import view_matrix
from app.render.overlay import EDGE_COLOUR, OTHER_COLOUR, SELECTED_COLOUR
from app.scene.light_types import has_active_cone, has_soft_edge, kind_of
from app.scene.model import Camera, Light, Scene

RIM_SEGMENTS, SPOKES = 48, 8
FRUSTUM_COLOUR = (0.55, 0.8, 1.0)
UNIT = 0.06                          # × the camera's distance to its target
PROBE_ARROW = 5.0                    # the probe's arrows, in units


@dataclass(frozen=True)
class Lines:
    """GL_LINES: `points` (2N, 3) world space, `colours` (2N, 3)."""
    points: np.ndarray
    colours: np.ndarray

    @staticmethod
    def of(segments: list[tuple[np.ndarray, np.ndarray]], colour) -> "Lines":
        points = np.array([p for segment in segments for p in segment], dtype=np.float64).reshape(-1, 3)
        return Lines(points, np.tile(np.asarray(colour, dtype=np.float64), (len(points), 1)))

    @staticmethod
    def join(parts: list["Lines"]) -> "Lines":
        parts = [p for p in parts if len(p.points)]
        if not parts:
            return Lines(np.zeros((0, 3)), np.zeros((0, 3)))
        return Lines(np.concatenate([p.points for p in parts]), np.concatenate([p.colours for p in parts]))


def scene_unit(scene: Scene) -> float:
    camera = scene.camera
    return UNIT * float(np.linalg.norm(np.subtract(camera.eye, camera.target)))


def world_light(light: Light, view: np.ndarray) -> Light:
    """A camera-space (headlight) light as the world-space light it is this frame."""
    if light.space == "world":
        return light
    to_world = np.linalg.inv(view)
    position = to_world[:3, :3] @ np.asarray(light.position) + to_world[:3, 3]
    direction = to_world[:3, :3] @ np.asarray(light.direction)
    return replace(light, space="world", position=tuple(position), direction=tuple(direction))


def world_scene(scene: Scene) -> Scene:
    """The scene with every light in world space, so another camera sees them where they are."""
    view = view_matrix(scene.camera)
    return scene.with_(lights=tuple(world_light(l, view) for l in scene.lights))


def axis_frame(axis) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(unit axis, two unit vectors perpendicular to it and to each other)."""
    a = np.asarray(axis, dtype=np.float64)
    a = a / np.linalg.norm(a)
    helper = np.array([0.0, 1.0, 0.0]) if abs(a[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(a, helper)
    u /= np.linalg.norm(u)
    return a, u, np.cross(a, u)


def frustum_corners(camera: Camera, aspect: float, depth: float) -> np.ndarray:
    """The four corners (bottom left, bottom right, top right, top left) of
    the view's rectangle `depth` in front of the eye."""
    forward, side, up = _camera_axes(camera)
    half_h = depth * math.tan(math.radians(camera.fov_y_deg) / 2.0)
    half_w = half_h * aspect
    centre = np.asarray(camera.eye, dtype=np.float64) + forward * depth
    return np.array([centre + sx * half_w * side + sy * half_h * up
                     for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))])


def _camera_axes(camera: Camera) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    view = view_matrix(camera)
    return -view[2, :3], view[0, :3], view[1, :3]


def frustum_lines(camera: Camera, aspect: float) -> Lines:
    """Edges from the eye to the target plane, that plane's rectangle, the near
    plane's, and a tick on top showing which way is up."""
    eye = np.asarray(camera.eye, dtype=np.float64)
    depth = float(np.linalg.norm(np.subtract(camera.target, camera.eye)))
    far, near = frustum_corners(camera, aspect, depth), frustum_corners(camera, aspect, camera.near)
    segments = [(eye, c) for c in far]
    for ring in (far, near):
        segments += [(ring[i], ring[(i + 1) % 4]) for i in range(4)]
    _, _, up = _camera_axes(camera)
    top_mid = (far[2] + far[3]) / 2.0
    tip = top_mid + up * 0.25 * np.linalg.norm(far[2] - far[3])
    segments += [(far[3], tip), (tip, far[2])]
    return Lines.of(segments, FRUSTUM_COLOUR)


def cone_rim(apex, axis, half_angle_deg: float, slant: float) -> np.ndarray:
    """RIM_SEGMENTS + 1 points of the circle at `half_angle_deg` from `axis`,
    `slant` from the apex (the first point repeated last)."""
    a, u, v = axis_frame(axis)
    angle = math.radians(half_angle_deg)
    phi = np.linspace(0.0, 2.0 * math.pi, RIM_SEGMENTS + 1)
    ring = np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v
    return np.asarray(apex) + slant * (math.cos(angle) * a + math.sin(angle) * ring)


def _ring_segments(ring: np.ndarray) -> list:
    return [(ring[i], ring[i + 1]) for i in range(len(ring) - 1)]


def _marker(centre, size: float) -> list:
    c = np.asarray(centre, dtype=np.float64)
    return [(c - size * e, c + size * e) for e in np.identity(3)]


def _arrow(start, direction, length: float, head: float) -> list:
    a, u, v = axis_frame(direction)
    tip = np.asarray(start) + a * length
    return [(np.asarray(start), tip)] + [(tip, tip - head * a + head * 0.4 * s) for s in (u, -u, v, -v)]


def light_lines(light: Light, target, unit: float, colour) -> Lines:
    """One world-space light: see the module's docstring."""
    if not kind_of(light).has_position:
        a, u, v = axis_frame(light.direction)
        segments = []
        for offset in (np.zeros(3), 2 * unit * u, -2 * unit * u, 2 * unit * v, -2 * unit * v):
            start = np.asarray(target) + offset - a * 8 * unit
            segments += _arrow(start, a, 6 * unit, unit)
        return Lines.of(segments, colour)
    position = np.asarray(light.position, dtype=np.float64)
    segments = _marker(position, unit)
    if not kind_of(light).has_direction:
        return Lines.of(segments, colour)
    reach = max(float(np.linalg.norm(np.asarray(target) - position)), 4 * unit)
    segments += _arrow(position, light.direction, reach, unit)
    if not has_active_cone(light):
        return Lines.of(segments, colour)
    rim = cone_rim(position, light.direction, light.cutoff_deg, reach)
    segments += _ring_segments(rim) + [(position, rim[i]) for i in range(0, RIM_SEGMENTS, RIM_SEGMENTS // SPOKES)]
    parts = [Lines.of(segments, colour)]
    if has_soft_edge(light):
        inner = cone_rim(position, light.direction, light.cutoff_deg - light.edge_deg, reach)
        parts.append(Lines.of(_ring_segments(inner), EDGE_COLOUR))
    return Lines.join(parts)


def probe_lines(probe: Probe, view: np.ndarray, length: float) -> list[tuple[str, np.ndarray, np.ndarray, tuple]]:
    """(label, world origin, world tip, colour) of N, V, and each light's L and R."""
    to_world = np.linalg.inv(view)
    out = []
    for arrow in probe_arrows(probe):
        origin = to_world[:3, :3] @ arrow.origin + to_world[:3, 3]
        direction = to_world[:3, :3] @ arrow.direction
        out.append((arrow.label, origin, origin + direction * length, arrow.colour))
    return out


def world_lines(scene: Scene, aspect: float, selected: int, probe: Probe | None) -> Lines:
    """Everything the World view draws over the mesh, from the main camera's scene."""
    unit = scene_unit(scene)
    placed = world_scene(scene)
    parts = [frustum_lines(scene.camera, aspect)]
    for index, light in enumerate(placed.lights):
        colour = SELECTED_COLOUR if index == selected else OTHER_COLOUR
        parts.append(light_lines(light, scene.camera.target, unit, colour))
    if probe is not None:
        for _, origin, tip, colour in probe_lines(probe, view_matrix(scene.camera), PROBE_ARROW * unit):
            parts.append(Lines.of(_arrow(origin, tip - origin, PROBE_ARROW * unit, unit), colour))
        parts.append(Lines.of(_marker(probe.world_position, 0.5 * unit), COLOURS["P"]))
    return Lines.join(parts)
