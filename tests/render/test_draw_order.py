"""The GPU copy of a mesh in vertex-cache order: same triangles, same pixels,
with meshoptimizer (the `fast` extra) and with the numpy-only curve order."""
from __future__ import annotations

import numpy as np
import pytest

from app.mesh.load import load_mesh
from app.render.draw_order import (MAX_SHORT_INDEX_VERTICES, cache_order, curve_order, file_order,
                                   meshoptimizer_order)
from app.render.headless import HeadlessRenderer
from app.scene.model import Camera, ImageSize, Light, MeshSpec, Scene, Transform

SPOT = Light(type="spot", position=(1.5, 2.0, 2.5), direction=(-0.5, -0.7, -1.0), cutoff_deg=35.0,
             exponent=8.0, attenuation=(1.0, 0.05, 0.0))


def triangles_drawn(order, mesh_vertex_count):
    """Each drawn triangle as the mesh's own vertex indices, corners in order."""
    vertices = np.arange(mesh_vertex_count) if order.vertices is None else order.vertices
    return vertices[order.indices.astype(np.int64)].reshape(-1, 3)


def sorted_rows(rows):
    return rows[np.lexsort(rows.T[::-1])]


def meshoptimizer_or_skip(faces, positions):
    pytest.importorskip("meshoptimizer")  # the optional `fast` extra
    return meshoptimizer_order(faces, positions.shape[0])


ORDERS = {"curve": curve_order, "meshoptimizer": meshoptimizer_or_skip}


@pytest.fixture(params=ORDERS)
def reorder(request):
    return ORDERS[request.param]


def fifo_misses_per_triangle(indices, cache_size):
    """ACMR: vertex shader runs per triangle through a FIFO post-transform
    cache of `cache_size` entries, simulated one index at a time."""
    cache, held, misses = [], set(), 0
    for index in indices.tolist():
        if index not in held:
            misses += 1
            cache.append(index)
            held.add(index)
            if len(cache) > cache_size:
                held.discard(cache.pop(0))
    return misses / (len(indices) // 3)


@pytest.mark.parametrize("source", ["builtin:teapot", "builtin:torus", "builtin:icosphere:5"])
def test_cache_order_keeps_every_triangle(source, reorder):
    """Cache order draws every triangle once with its corners in order."""
    mesh = load_mesh(source)
    count = mesh.positions.shape[0]
    order = reorder(mesh.faces, mesh.positions)
    drawn = triangles_drawn(order, count)
    assert drawn.shape == mesh.faces.shape
    # Rows compared whole: a rotated triangle (b, c, a) would not match (a, b, c).
    assert np.array_equal(sorted_rows(drawn), sorted_rows(mesh.faces))
    assert not np.array_equal(drawn, mesh.faces)  # it did reorder
    assert sorted(order.vertices) == list(range(count))  # a permutation of the vertices


def test_cache_order_puts_vertices_in_first_use_order(reorder):
    mesh = load_mesh("builtin:icosphere:3")
    order = reorder(mesh.faces, mesh.positions)
    first_use = np.unique(order.indices, return_index=True)[1]
    assert np.all(np.diff(first_use) > 0)


def test_indices_are_16_bit_where_every_index_fits():
    small = load_mesh("builtin:icosphere:6")  # 40,962 vertices
    large = load_mesh("builtin:icosphere:7")  # 163,842 vertices
    assert small.positions.shape[0] <= MAX_SHORT_INDEX_VERTICES < large.positions.shape[0]
    assert file_order(small.faces, small.positions.shape[0]).indices.dtype == np.uint16
    assert file_order(large.faces, large.positions.shape[0]).indices.dtype == np.uint32
    assert cache_order(small.faces, small.positions).indices.dtype == np.uint16
    assert cache_order(large.faces, large.positions).indices.dtype == np.uint32
    edge = np.array([[0, 1, MAX_SHORT_INDEX_VERTICES - 1]])
    assert file_order(edge, MAX_SHORT_INDEX_VERTICES).indices.dtype == np.uint16
    assert file_order(edge, MAX_SHORT_INDEX_VERTICES + 1).indices.dtype == np.uint32


def test_cache_order_leaves_out_vertices_no_triangle_uses(reorder):
    positions = np.array([[0, 0, 0], [9, 9, 9], [1, 0, 0], [0, 1, 0]], float)
    faces = np.array([[0, 2, 3]])
    order = reorder(faces, positions)
    assert order.vertices.shape == (3,)
    assert np.array_equal(triangles_drawn(order, 4), faces)
    assert np.array_equal(order.gpu_attribute(positions), positions[[0, 2, 3]].astype(np.float32))


def test_the_curve_order_keeps_most_of_the_vertex_cache_gain():
    """icosphere:6's subdivision order reuses no shaded corner (3 runs a
    triangle); the issue measured 0.86 along a space-filling curve against
    meshoptimizer's 0.62 for a 16-entry cache. A 32-entry cache reuses more.
    A closed triangle mesh has about twice as many triangles as vertices, so
    no order gets below 0.5."""
    mesh = load_mesh("builtin:icosphere:6")
    file_acmr = fifo_misses_per_triangle(mesh.faces.reshape(-1), 32)
    curve = curve_order(mesh.faces, mesh.positions).indices
    assert file_acmr == pytest.approx(3.0, abs=0.01)
    assert 0.5 < fifo_misses_per_triangle(curve, 16) < 0.86
    assert 0.5 < fifo_misses_per_triangle(curve, 32) < 0.75


def test_without_meshoptimizer_the_core_uses_the_curve_order(monkeypatch):
    import sys
    monkeypatch.setitem(sys.modules, "meshoptimizer", None)  # import raises ImportError
    mesh = load_mesh("builtin:torus")
    got = cache_order(mesh.faces, mesh.positions)
    want = curve_order(mesh.faces, mesh.positions)
    assert np.array_equal(got.indices, want.indices) and np.array_equal(got.vertices, want.vertices)


SCENES = [
    Scene(mesh=MeshSpec("builtin:icosphere:5"), lights=(SPOT,), camera=Camera(eye=(0.0, 0.4, 2.6))),
    Scene(mesh=MeshSpec("builtin:teapot"), shading="gouraud"),  # open: drawn unculled, two-sided
    Scene(mesh=MeshSpec("builtin:torus"), shading="flat", transform=Transform(rotate_deg=(60, 0, 20))),
    Scene(mesh=MeshSpec("builtin:cube"), transform=Transform(scale=(-1, 1, 1), rotate_deg=(30, 40, 0))),
    Scene(mesh=MeshSpec("builtin:plane"), lights=(Light(type="point", position=(0.2, 0.1, 0.5)),),
          camera=Camera(eye=(1.0, -2.0, 1.5))),
    # The eye inside the sphere: nothing culled, back faces lit with the flipped normal.
    Scene(mesh=MeshSpec("builtin:icosphere:4"), camera=Camera(eye=(0.0, 0.1, 0.5), target=(0, 0, -1))),
]


@pytest.mark.parametrize("scene", SCENES, ids=lambda s: f"{s.mesh.source}-{s.shading}")
def test_cache_order_renders_the_same_pixels(gl_context, scene):
    """Cache order renders exactly the pixels of the file order."""
    scene = scene.with_(image=ImageSize(160, 120))
    with HeadlessRenderer(160, 120, float_target=True, ctx=gl_context) as core:
        before = core.render(scene)  # first draw: the file's order
        gpu = core.renderer.gpu_mesh(scene.mesh)
        assert gpu.order.vertices is None
        after = core.render(scene)  # second draw: reordered first
        assert gpu.order.vertices is not None
        assert core.renderer.upload_count == 1  # reordering is no new upload
    covered = np.any(before != np.asarray(scene.background, np.float32), axis=2)
    assert covered.mean() > 0.05
    assert np.array_equal(before, after)


@pytest.mark.parametrize("scene", SCENES[:3], ids=lambda s: f"{s.mesh.source}-{s.shading}")
def test_curve_and_meshoptimizer_orders_render_the_same_pixels(gl_context, scene):
    scene = scene.with_(image=ImageSize(160, 120))
    images = {}
    with HeadlessRenderer(160, 120, float_target=True, ctx=gl_context) as core:
        gpu = core.renderer.gpu_mesh(scene.mesh)
        gpu.auto_reorder = False
        for name, reorder in ORDERS.items():
            gpu.relayout(reorder(gpu.mesh.faces, gpu.mesh.positions))
            images[name] = core.render(scene)
    assert np.any(images["curve"] != np.asarray(scene.background, np.float32), axis=2).mean() > 0.05
    assert np.array_equal(images["curve"], images["meshoptimizer"])


def test_reordered_mesh_with_split_vertices_renders_the_same(gl_context, tmp_path):
    # Per-face normals split every vertex of the OBJ into several GPU vertices.
    mesh = load_mesh("builtin:icosphere:2", normalize=False)
    f = mesh.faces + 1
    lines = ["v %.9g %.9g %.9g" % tuple(p) for p in mesh.positions]
    normals = np.cross(mesh.positions[mesh.faces[:, 1]] - mesh.positions[mesh.faces[:, 0]],
                       mesh.positions[mesh.faces[:, 2]] - mesh.positions[mesh.faces[:, 0]])
    lines += ["vn %.6f %.6f %.6f" % tuple(n) for n in normals]
    lines += [f"f {a}//{k} {b}//{k} {c}//{k}" for k, (a, b, c) in enumerate(f, 1)]
    path = tmp_path / "faceted.obj"
    path.write_text("\n".join(lines) + "\n")
    scene = Scene(mesh=MeshSpec(str(path)), image=ImageSize(120, 90), lights=(SPOT,))
    with HeadlessRenderer(120, 90, float_target=True, ctx=gl_context) as core:
        before, after = core.render(scene), core.render(scene)
        assert core.renderer.gpu_mesh(scene.mesh).order.vertices is not None
    assert np.array_equal(before, after)


def test_prepared_mesh_on_the_cpu_is_never_reordered(gl_context):
    scene = Scene(mesh=MeshSpec("builtin:icosphere:3"), image=ImageSize(32, 24))
    with HeadlessRenderer(32, 24, ctx=gl_context) as core:
        core.render(scene)
        faces = core.renderer.prepared_mesh(scene.mesh).faces.copy()
        core.render(scene)
        assert core.renderer.gpu_mesh(scene.mesh).order.vertices is not None
        assert np.array_equal(core.renderer.prepared_mesh(scene.mesh).faces, faces)
