"""Boxes bounding what a frame draws (app/render/screen_box.py), which the
window uses to send only part of the 3D view and to skip markers outside
it: every drawn point is in its box, a ball called outside the view has no
point inside it, and a view drawn with the markers culled is the view drawn
with every marker."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.model.transforms import projection_matrix, view_matrix
from app.render import overlay as overlay_module
from app.render import screen_box
from app.render.overlay import LightOverlay, light_shapes, shape_ball
from app.render.renderer import Renderer
from app.render.targets import OffscreenTarget
from app.scene.model import Camera, Light, Scene
from app.ui.view.draw import mesh_radius, scene_box

SIZE = (320, 240)
rng = np.random.default_rng(11)


def _inside_clip(clip: np.ndarray) -> np.ndarray:
    w = clip[:, 3:4]
    return np.all(np.abs(clip[:, :3]) <= w, axis=1) & (w[:, 0] > 0)


def _ball_points(centre, radius, count=400) -> np.ndarray:
    directions = rng.normal(size=(count, 3))
    directions /= np.linalg.norm(directions, axis=1)[:, None]
    return np.asarray(centre) + directions * radius * rng.uniform(0, 1, (count, 1)) ** (1 / 3)


def test_a_ball_said_outside_has_no_point_in_the_view():
    projection = projection_matrix(Camera(fov_y_deg=50.0, near=0.1, far=20.0), *SIZE)
    outside = inside = 0
    for _ in range(3000):
        centre, radius = rng.normal(size=3) * 4.0 + (0.0, 0.0, -5.0), float(10 ** rng.uniform(-2, 0.7))
        points = np.c_[_ball_points(centre, radius), np.ones(400)] @ projection.T
        if screen_box.ball_outside(projection, centre, radius):
            outside += 1
            assert not _inside_clip(points).any(), (centre, radius)
        elif _inside_clip(points).any():
            inside += 1
    assert outside > 300 and inside > 300  # both answers were tried
    # A ball around a point in the view is never outside, however small.
    assert not screen_box.ball_outside(projection, (0.0, 0.0, -5.0), 1e-9)


def test_every_projected_point_is_in_its_box():
    projection = projection_matrix(Camera(fov_y_deg=40.0), *SIZE)
    for _ in range(500):
        corners = rng.normal(size=(8, 3)) + (0.0, 0.0, -float(rng.uniform(0.5, 6.0)))
        box = screen_box.projected_box(projection, corners, SIZE)
        clip = np.c_[corners, np.ones(8)] @ projection.T
        if np.any(clip[:, 3] <= 0):
            assert box is None
            continue
        pixels = (clip[:, :2] / clip[:, 3:4] + 1.0) / 2.0 * SIZE
        x, y, w, h = box
        visible = np.all((pixels >= 0) & (pixels <= SIZE), axis=1)
        assert np.all(pixels[visible] >= (x, y)) and np.all(pixels[visible] <= (x + w, y + h))
        assert 0 <= x and 0 <= y and x + w <= SIZE[0] and y + h <= SIZE[1]


def _random_view(distance: float) -> np.ndarray:
    """A rotation about the origin, then the origin `distance` in front of the eye."""
    view = np.identity(4)
    view[:3, :3] = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    view[2, 3] = -distance
    return view


def _meshes() -> dict:
    from app.mesh.builtins import builtin_mesh
    teapot = builtin_mesh("teapot").positions
    flat = rng.uniform(-1, 1, (500, 3)) * (1.0, 1.0, 0.0)  # no depth at all
    return {"teapot": teapot, "flat": flat, "one triangle": np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]),
            "cloud": rng.normal(size=(3000, 3)) * (3.0, 0.2, 1.0) + 5.0, "one point": np.ones((4, 3))}


@pytest.mark.parametrize("name", ["teapot", "flat", "one triangle", "cloud", "one point"])
def test_the_box_of_the_enclosing_points_holds_every_vertex(name):
    positions = _meshes()[name]
    points = screen_box.enclosing_points(positions)
    assert len(points) <= 6 * 2 * 4 * screen_box.ENCLOSING_CELLS ** 2  # a few hundred, whatever the mesh
    for clip in _clip_matrices(positions, 300):
        box = screen_box.projected_box(clip, points, SIZE)
        if box is None:
            continue
        # The vertices' own box (with the same margin) lies within it.
        assert screen_box.union(box, screen_box.projected_box(clip, positions, SIZE)) == box


def _occupied_cell_corners(positions: np.ndarray, cells: int) -> np.ndarray:
    """Every corner of every grid cell holding a vertex, found cell by cell."""
    low, high = positions.min(axis=0), positions.max(axis=0)
    size = (high - low) / cells
    held = set()
    for point in positions:
        held.add(tuple(0 if size[k] <= 0 else min(int((point[k] - low[k]) // size[k]), cells - 1) for k in range(3)))
    corners = {(i + a, j + b, k + c) for i, j, k in held for a in (0, 1) for b in (0, 1) for c in (0, 1)}
    return low + np.array(sorted(corners)) * size


@pytest.mark.parametrize("name", ["teapot", "flat", "one triangle", "cloud"])
def test_enclosing_points_hull_occupied_cells(name):
    # Support functions equal in every sampled direction: the same convex hull,
    # so no hull vertex was dropped (and none added).
    """The enclosing points have the hull of the occupied cells."""
    positions = _meshes()[name]
    points = screen_box.enclosing_points(positions)
    every = _occupied_cell_corners(positions, screen_box.ENCLOSING_CELLS)
    directions = rng.normal(size=(20000, 3))
    scale = float(np.abs(positions).max())
    assert np.allclose((points @ directions.T).max(axis=0), (every @ directions.T).max(axis=0),
                       rtol=0, atol=1e-12 * scale)
    assert len(points) <= len(np.unique(every, axis=0))


def _clip_matrices(positions: np.ndarray, count: int):
    """Object -> clip of `count` random views around `positions`, from 1.2 to 4 extents away."""
    projection = projection_matrix(Camera(fov_y_deg=45.0, near=0.05, far=100.0), *SIZE)
    to_centre = np.identity(4)
    to_centre[:3, 3] = -positions.mean(axis=0)
    extent = float(np.ptp(positions, axis=0).max()) or 1.0
    for _ in range(count):
        yield projection @ _random_view(float(rng.uniform(1.2, 4.0)) * extent) @ to_centre


def test_the_teapots_enclosing_box_is_tighter_than_its_corners():
    from app.mesh.builtins import builtin_mesh
    positions = builtin_mesh("teapot").positions
    points = screen_box.enclosing_points(positions)
    low, high = positions.min(axis=0), positions.max(axis=0)
    corners = np.array([(x, y, z) for x in (low[0], high[0]) for y in (low[1], high[1]) for z in (low[2], high[2])])
    ratios = []
    for clip in _clip_matrices(positions, 200):
        tight, loose = (screen_box.projected_box(clip, p, SIZE) for p in (points, corners))
        ratios.append(tight[2] * tight[3] / (loose[2] * loose[3]))
    assert np.median(ratios) < 0.7
    assert max(ratios) <= 1.0


def test_union_of_boxes():
    assert screen_box.union((0, 0, 4, 4), (10, 2, 2, 8)) == (0, 0, 12, 10)
    assert screen_box.union(screen_box.EMPTY, (1, 2, 3, 4)) == (1, 2, 3, 4)
    assert screen_box.union((1, 2, 3, 4), None) is None


SCENES = {
    "light off screen": Scene(),
    "spot in view": Scene(lights=(Light(type="spot", position=(0.6, 0.5, 1.2), direction=(-0.4, -0.3, -0.9),
                                        cutoff_deg=25.0, edge_deg=8.0),
                                  Light(type="directional", direction=(0.3, -0.2, -1.0)))),
    "headlight": Scene(lights=(Light(type="point", space="camera", position=(0.3, 0.2, -1.0)),)),
}


def _picture(gl_context, renderer, overlay, scene, cull=True):
    target = OffscreenTarget(gl_context, *SIZE)
    try:
        target.framebuffer.clear(0.1, 0.1, 0.1, 1.0)
        renderer.draw(scene, target.framebuffer, target.viewport)
        mesh = renderer.prepared_mesh(scene.mesh)
        matrices = renderer.frame_matrices(scene, target.viewport)
        kept = overlay_module.ball_outside  # the name overlay.draw calls
        if not cull:
            overlay_module.ball_outside = lambda *args: False
        try:
            markers = overlay.draw(scene, matrices, target.framebuffer, target.viewport, 0,
                                 mesh_radius(mesh, scene.transform))
        finally:
            overlay_module.ball_outside = kept
        box = scene_box(screen_box.enclosing_points(mesh.positions), matrices, SIZE, markers)
        return target.read(), box, len(markers)
    finally:
        target.release()


def _cleared(gl_context) -> np.ndarray:
    """The background's pixel: a target cleared as _picture clears it."""
    target = OffscreenTarget(gl_context, 2, 2)
    try:
        target.framebuffer.clear(0.1, 0.1, 0.1, 1.0)
        return target.read()[0, 0]
    finally:
        target.release()


@pytest.mark.parametrize("scene", SCENES.values(), ids=SCENES.keys())
def test_culled_markers_draw_the_same(gl_context, scene):
    """Culled markers draw the same and the box holds every drawn pixel."""
    renderer = Renderer(gl_context)
    overlay = LightOverlay(gl_context, renderer.programs)
    background = _cleared(gl_context)
    left_out = 0  # markers culled, over the cameras
    try:
        for eye in (scene.camera.eye, (1.5, 0.8, 2.2), (-2.5, 0.3, 0.4)):
            moved = scene.with_(camera=replace(scene.camera, eye=eye))
            culled, box, drawn = _picture(gl_context, renderer, overlay, moved)
            every, _, all_drawn = _picture(gl_context, renderer, overlay, moved, cull=False)
            assert np.array_equal(culled, every)
            left_out += all_drawn - drawn
            # Outside the box only the background (rows top first in the picture).
            x, y, w, h = box
            outside = np.ones(culled.shape[:2], bool)
            outside[SIZE[1] - (y + h):SIZE[1] - y, x:x + w] = False
            assert np.all(culled[outside] == background)
            assert (culled[~outside] != background).any()  # the box is not empty for nothing
        if scene is SCENES["light off screen"]:  # the comparison compared something
            assert left_out == 3
    finally:
        overlay.release()
        renderer.release()


def test_the_default_lights_marker_is_off_screen_and_not_drawn():
    scene = Scene()
    view = view_matrix(scene.camera)
    projection = projection_matrix(scene.camera, *SIZE)
    (shape,) = light_shapes(scene, view, 1.0)
    assert screen_box.ball_outside(projection, *shape_ball(shape[2]))


def test_view_box_follows_the_mesh(gl_context):
    """View3D finds a mesh's enclosing points once and keeps them for that
    mesh only: after another mesh is drawn, the box is the new mesh's, and a
    mesh the renderer has dropped is not kept alive by them."""
    import gc
    import weakref

    from app.scene.model import MeshSpec
    from app.ui.files.settings import Settings
    from app.ui.state.ui_state import UiState
    from app.ui.view.draw import View3D

    view = View3D(gl_context)
    target = OffscreenTarget(gl_context, *SIZE)

    def draw(source: str) -> Scene:
        scene = Scene(mesh=MeshSpec(source))
        state = UiState(scene=scene, settings=Settings(show_light=False, screenshot_dir="/tmp"))
        view.draw_scene(state, scene, target.framebuffer, target.viewport)
        return scene

    def expected_box(scene: Scene) -> tuple:
        points = screen_box.enclosing_points(view.renderer.prepared_mesh(scene.mesh).positions)
        return scene_box(points, view.renderer.frame_matrices(scene, target.viewport), SIZE, [])

    try:
        boxes = {}
        for source in ("builtin:teapot", "builtin:torus", "builtin:teapot"):
            scene = draw(source)
            assert view.last_scene_box() == expected_box(scene)
            boxes[source] = view.last_scene_box()
        assert boxes["builtin:teapot"] != boxes["builtin:torus"]  # the two meshes' boxes do differ
        # The teapot's points are the last found; the cube is drawn and its box never asked.
        teapot = weakref.ref(view.renderer.prepared_mesh(MeshSpec("builtin:teapot")))
        draw("builtin:cube")
        view.renderer.forget_meshes()
        gc.collect()
        assert teapot() is None
    finally:
        view.release()
        target.release()
