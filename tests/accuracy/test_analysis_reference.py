"""The error view's reference (app.accuracy.reference, app.mesh.finer): which
finer surface each mesh is measured against, in every shading mode, and
that it lies exactly in the coarse mesh's frame."""
from __future__ import annotations


import numpy as np
import pytest

from app.accuracy.reference import (coarse_spec, is_reference, reference_scene, reference_spec,
                                    reference_words)
from app.mesh.finer import finer_mesh
from app.mesh.load import load_mesh
from app.scene.model import MeshSpec, Scene
from repo_paths import MESHES

BLUB = str(MESHES / "blub_lowres.obj")


@pytest.mark.parametrize("source", ["builtin:teapot", "builtin:torus", "builtin:icosphere:0",
                                    "builtin:icosphere:6", BLUB])
def test_finer_surface_is_the_reference(source):
    """A mesh with a finer surface is measured against it in every mode."""
    spec = MeshSpec(source, normalize=False, crease_angle_deg=40.0)
    for shading in ("flat", "gouraud", "phong"):
        reference = reference_scene(Scene(mesh=spec, shading=shading))
        assert reference.shading == "phong"
        assert reference.mesh == MeshSpec("reference:" + source, normalize=False, crease_angle_deg=40.0)
        assert is_reference(reference.mesh) and coarse_spec(reference.mesh) == spec


@pytest.mark.parametrize("source", ["builtin:plane", "builtin:cube", "builtin:icosphere:7",
                                    "builtin:icosphere:8"])
def test_flat_meshes_and_fine_spheres_are_their_own_reference(source):
    scene = Scene(mesh=MeshSpec(source), shading="gouraud")
    assert reference_spec(scene.mesh) is None
    assert reference_scene(scene) == scene.with_(shading="phong")
    assert reference_scene(scene.with_(shading="phong")) == scene.with_(shading="phong")


def test_the_reference_in_words():
    words = {source: reference_words(MeshSpec(source)) for source in
             ("builtin:plane", "builtin:cube", "builtin:icosphere:2", "builtin:icosphere:7",
              "builtin:torus", "builtin:teapot")}
    assert words["builtin:plane"] == words["builtin:cube"] == \
        "the mesh itself: its faces are flat, so Phong is exact on them"
    assert words["builtin:icosphere:2"] == "the sphere itself (a level-7 icosphere, 327,680 triangles)"
    assert "as fine as the reference sphere" in words["builtin:icosphere:7"]
    assert words["builtin:torus"] == "the torus itself (512 x 256 steps, 262,144 triangles)"
    assert words["builtin:teapot"].startswith("Newell's Bezier patches tessellated 64 x 64 per patch")
    assert reference_words(MeshSpec(BLUB), 1886) == (
        "the mesh smoothed by PN triangles (curved point-normal triangles), each split into 256 "
        "(482,816 triangles)")
    assert reference_words(MeshSpec(BLUB), 600_000).startswith("the mesh itself: no finer surface, as 600,000")


def test_teapot_reference_is_finer_patches():
    """The teapots reference is its patches finer in the same frame."""
    coarse = load_mesh("builtin:teapot")
    fine = finer_mesh("builtin:teapot", coarse, True, 180.0)
    assert fine.data.triangle_count == 261_632 and coarse.data.triangle_count == 16_256
    assert np.array_equal(fine.to_object, coarse.to_object)
    # The 16-step grid is part of the 64-step one: every coarse vertex is a fine vertex, in place.
    fine_points = {tuple(p) for p in np.round(fine.positions, 12)}
    assert all(tuple(p) in fine_points for p in np.round(coarse.positions, 12))


@pytest.mark.parametrize("normalize", [True, False])
def test_file_mesh_reference_keeps_its_vertices(normalize):
    """A file meshs reference passes through its vertices in its frame."""
    coarse = load_mesh(BLUB, normalize)
    fine = finer_mesh(BLUB, coarse, normalize, 180.0)
    assert fine.data.triangle_count == 1886 * 256 and fine.closed
    assert np.array_equal(fine.to_object, coarse.to_object)
    fine_points = {tuple(p) for p in fine.positions}
    assert all(tuple(p) in fine_points for p in coarse.positions)   # corners kept bit for bit
    bulge = np.linalg.norm(fine.bounds_max - fine.bounds_min) / np.linalg.norm(coarse.bounds_max - coarse.bounds_min)
    assert 1.0 <= bulge < 1.05


def test_torus_and_sphere_references():
    torus = finer_mesh("builtin:torus", load_mesh("builtin:torus"), True, 180.0)
    assert torus.data.triangle_count == 262_144 and torus.closed
    sphere = finer_mesh("builtin:icosphere:1", load_mesh("builtin:icosphere:1"), True, 180.0)
    assert sphere.data.triangle_count == 327_680
    assert np.abs(np.linalg.norm(sphere.positions, axis=1) - 1.0).max() < 1e-12
    assert finer_mesh("builtin:cube", load_mesh("builtin:cube"), True, 180.0) is None


def test_a_reference_changes_with_the_file_it_is_made_from(tmp_path):
    import os

    from app.render.renderer import file_identity
    path = tmp_path / "m.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    coarse = MeshSpec(str(path))
    finer = reference_spec(coarse)
    assert file_identity(finer) == file_identity(coarse) is not None
    os.utime(path, ns=(1, 1))
    assert file_identity(finer) == (1, path.stat().st_size)
    assert file_identity(reference_spec(MeshSpec("builtin:teapot"))) is None
