"""The lights drawn in the 3D view: a marker at a point or spot light, the
spot cone's edge at δ (and, for a soft edge, its inner rim at δ − edge_deg,
where the light is full again), a line (with an arrow head) along a
directional light's direction. Lines from fixed template shapes uploaded once; each draw
sets only uniforms (placement from the scene's own FrameMatrices)."""
from __future__ import annotations

import math

import moderngl
import numpy as np

from app.render.frame import FrameMatrices
from app.render.programs import ProgramCache
from app.render.screen_box import ball_outside
from app.render.uniforms import column_major, set_uniforms
from app.scene.light_types import has_active_cone, has_soft_edge, kind_of
from app.scene.model import Scene

RIM_SEGMENTS, SPOKES = 64, 8
MARKER_SIZE = 0.035   # × eye-space depth: about the same size on screen at any distance
ARROW_LENGTH = 0.6    # × camera distance: a directional light's line, ending at the target
CONE_LENGTH = 0.75    # × the mesh's radius at most: a cone reaching the target can cross the whole view
SELECTED_COLOUR, OTHER_COLOUR = (1.0, 0.85, 0.2), (0.75, 0.75, 0.75)
EDGE_COLOUR = (1.0, 0.55, 0.15)   # a soft edge's inner rim, selected or not (the World view's too)


def _marker() -> np.ndarray:
    """Three axis lines and an octahedron's twelve edges, radius 1."""
    tips = np.concatenate([np.identity(3), -np.identity(3)])
    axes = [p for i in range(3) for p in (tips[i], tips[i + 3])]
    edges = [p for i in range(6) for j in range(i + 1, 6) if i % 3 != j % 3 for p in (tips[i], tips[j])]
    return np.array(axes + edges)


def _cone() -> np.ndarray:
    """(cos φ, sin φ, t) pairs: rim segments (t = 1) and spokes from the apex."""
    phi = np.linspace(0.0, 2.0 * math.pi, RIM_SEGMENTS + 1)
    rim = [(math.cos(a), math.sin(a), 1.0) for i in range(RIM_SEGMENTS) for a in (phi[i], phi[i + 1])]
    spokes = [(math.cos(a), math.sin(a), t) for a in phi[:-1:RIM_SEGMENTS // SPOKES] for t in (0.0, 1.0)]
    return np.array(rim + spokes)


def _arrow() -> np.ndarray:
    """A unit shaft along -z from the origin, with a four-line head at its end."""
    head = [(0.0, 0.0, -1.0), (0.06, 0.0, -0.88), (0.0, 0.0, -1.0), (-0.06, 0.0, -0.88),
            (0.0, 0.0, -1.0), (0.0, 0.06, -0.88), (0.0, 0.0, -1.0), (0.0, -0.06, -0.88)]
    return np.array([(0.0, 0.0, 0.0), (0.0, 0.0, -1.0), *head])


SHAPES = {"marker": _marker(), "cone": _cone(), "arrow": _arrow()}
TEMPLATE = np.concatenate(list(SHAPES.values()))  # every shape's vertices, as uploaded (in float32)
RIM_VERTICES = 2 * RIM_SEGMENTS  # the cone's rim alone: its first vertices, before the spokes


def _cross(a, b) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _unit(v) -> tuple[float, float, float] | None:
    length = math.hypot(*v)
    return tuple(c / length for c in v) if length > 0 else None


def placement(origin, axis, scale: float) -> np.ndarray:
    """Template -> eye space: the template's -z along `axis`, scaled, at `origin`.
    Plain float64 arithmetic on 3-vectors: numpy's per-call overhead for
    them was a tenth of a millisecond per marker, every frame of an orbit."""
    back = _unit([-float(c) for c in axis]) or (0.0, 0.0, 1.0)
    helper = (0.0, 1.0, 0.0) if abs(back[1]) < 0.9 else (1.0, 0.0, 0.0)
    side = _unit(_cross(helper, back))
    up = _cross(back, side)
    x, y, z = (float(c) for c in origin)
    return np.array([[side[0] * scale, up[0] * scale, back[0] * scale, x],
                     [side[1] * scale, up[1] * scale, back[1] * scale, y],
                     [side[2] * scale, up[2] * scale, back[2] * scale, z],
                     [0.0, 0.0, 0.0, 1.0]])


# Every template shape lies in the unit ball: the marker's tips are at 1, a
# cone point t·(sin δ cos φ, sin δ sin φ, −cos δ) has length t ≤ 1 (overlay.glsl),
# the arrow ends at (0, 0, −1) and its head is within 0.89.
SHAPE_REACH = 1.0


def shape_points(shape: str, place: np.ndarray, cone: tuple | None, ranges: dict) -> np.ndarray:
    """The eye-space corners of a shape's lines, as overlay.glsl places them
    (every line lies in their convex hull)."""
    first, count = ranges[shape]
    points = TEMPLATE[first:first + count]
    if cone is not None:
        sine, cosine = cone
        points = points[:, 2:3] * np.c_[sine * points[:, 0], sine * points[:, 1], np.full(len(points), -cosine)]
    return points @ place[:3, :3].T + place[:3, 3]


def shape_ball(place: np.ndarray) -> tuple[tuple[float, float, float], float]:
    """(centre, radius) in eye space of a ball holding a shape at `place`."""
    rows = place.tolist()
    reach = max(math.hypot(rows[0][k], rows[1][k], rows[2][k]) for k in range(3))
    return (rows[0][3], rows[1][3], rows[2][3]), SHAPE_REACH * reach


def _through(rows, point, translate: bool = True) -> tuple[float, float, float]:
    """`point` through the 4x4 matrix `rows` (nested lists): as a point, or
    (translate=False) as a direction."""
    x, y, z = (float(c) for c in point)
    return tuple(r[0] * x + r[1] * y + r[2] * z + (r[3] if translate else 0.0) for r in rows[:3])


def _eye_pose(light, rows) -> tuple[tuple, tuple]:
    """(position, unit direction) of `light` in eye space, as
    lights_in_eye_space gives them (to rounding), in plain floats."""
    position, direction = light.position, light.direction
    if light.space == "world":
        position, direction = _through(rows, position), _through(rows, direction, translate=False)
    return tuple(float(c) for c in position), _unit(direction) or tuple(float(c) for c in direction)


def light_shapes(scene: Scene, view: np.ndarray,
                 scene_size: float | None = None) -> list[tuple[int, str, np.ndarray, tuple | None]]:
    """(light index, shape, placement, cone (sin δ, cos δ) or None) for every
    line shape to draw, in eye space. A spot's cone reaches towards the
    target, at most CONE_LENGTH × `scene_size` (the mesh's radius) when given.
    Plain floats: it runs in every frame of an orbit, where numpy's calls on
    3-vectors cost more than their arithmetic."""
    rows = view.tolist()
    target = _through(rows, scene.camera.target)
    distance = math.hypot(*target)
    shapes = []
    for index, light in enumerate(scene.lights):
        position, direction = _eye_pose(light, rows)
        if not kind_of(light).has_position:  # only a direction: arrows towards the target
            length = ARROW_LENGTH * distance
            origin = tuple(t - d * length for t, d in zip(target, direction))
            shapes.append((index, "arrow", placement(origin, direction, length), None))
            continue
        depth = max(abs(position[2]), 1e-6)
        shapes.append((index, "marker", placement(position, (0.0, 0.0, -1.0), MARKER_SIZE * depth), None))
        if has_active_cone(light):
            reach = math.dist(target, position) or 1.0
            if scene_size:
                reach = min(reach, CONE_LENGTH * scene_size)
            delta = math.radians(light.cutoff_deg)
            place = placement(position, direction, reach)
            shapes.append((index, "cone", place, (math.sin(delta), math.cos(delta))))
            if has_soft_edge(light):
                inner = math.radians(light.cutoff_deg - light.edge_deg)
                shapes.append((index, "rim", place, (math.sin(inner), math.cos(inner))))
    return shapes


class LightOverlay:
    """Draws `light_shapes` as lines over the scene, depth test off so a light
    behind the mesh can still be found."""

    def __init__(self, ctx: moderngl.Context, programs: ProgramCache):
        self.ctx = ctx
        self.program = programs.get("overlay", {})
        vertices = TEMPLATE.astype(np.float32)
        self.ranges, first = {}, 0
        for name, shape in SHAPES.items():
            self.ranges[name] = (first, len(shape))
            first += len(shape)
        self.ranges["rim"] = (self.ranges["cone"][0], RIM_VERTICES)
        self.buffer = ctx.buffer(vertices.tobytes())
        self.vao = ctx.vertex_array(self.program, [(self.buffer, "3f", "in_shape")])

    def draw(self, scene: Scene, matrices: FrameMatrices, target: moderngl.Framebuffer,
             viewport: tuple[int, int, int, int], selected: int | None = None,
             scene_size: float | None = None) -> list[np.ndarray]:
        """Draw the markers; the eye-space corners of the lines drawn (shape_points).
        A shape wholly outside the view is not drawn: under llvmpipe even an
        empty draw costs its set-up (a tenth of a millisecond)."""
        shown = [(shape, shape_ball(shape[2])) for shape in light_shapes(scene, matrices.view, scene_size)]
        shown = [(shape, ball) for shape, ball in shown if not ball_outside(matrices.projection, *ball)]
        if not shown:
            return []
        target.use()
        target.viewport = viewport
        self.ctx.enable_only(moderngl.NOTHING)
        for (index, shape, place, cone), _ in shown:
            set_uniforms(self.program, {
                "u_placement": column_major(place), "u_projection": column_major(matrices.projection),
                "u_cone": cone or (0.0, 1.0),
                "u_colour": EDGE_COLOUR if shape == "rim" else SELECTED_COLOUR if index == selected else OTHER_COLOUR,
                "u_is_cone": int(cone is not None)})
            first, count = self.ranges[shape]
            self.vao.render(moderngl.LINES, vertices=count, first=first)
        return [shape_points(shape, place, cone, self.ranges) for (_, shape, place, cone), _ in shown]

    def release(self) -> None:
        self.vao.release()
        self.buffer.release()
