"""PN triangles (app.mesh.pn_triangles) and a file mesh's smoothed seams
(app.mesh.finer.smooth_seams): a refined icosphere is closer to the sphere
than its facets, flat regions stay exactly flat, watertight meshes stay
watertight, zero normals make no NaN, the result is deterministic."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.mesh.builtins import cube, icosphere, plane, torus
from app.mesh.finer import PN_BUDGET, ReferenceTooLarge, pn_segments, smooth_seams
from app.mesh.load import read_mesh
from app.mesh.model import MeshData
from app.mesh.pn_triangles import pn_refine
from app.mesh.prepare import is_closed
from repo_paths import MESHES


def radial_error(points: np.ndarray) -> float:
    return float(np.abs(np.linalg.norm(points, axis=1) - 1.0).max())


def facing_out(mesh: MeshData) -> np.ndarray:
    """Per face: does its winding agree with its corners' mean normal?"""
    p = mesh.positions[mesh.faces]
    winding = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    return np.einsum("ij,ij->i", winding, mesh.normals[mesh.faces].mean(axis=1)) > 0


def off_own_faces(coarse: MeshData, refined: MeshData, segments: int) -> float:
    """The largest distance of a refined face's corners from the plane of the face it came from."""
    corners = coarse.positions[coarse.faces]
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    points = refined.positions[refined.faces.reshape(coarse.triangle_count, -1)]   # n**2 faces per face
    return float(np.abs(np.einsum("fkc,fc->fk", points - corners[:, :1], normal)).max())


def test_refined_icosphere_is_closer():
    """A refined icosphere is closer to the sphere than its facets."""
    coarse = icosphere(1)
    refined = pn_refine(coarse, 4)
    centres = coarse.positions[coarse.faces].mean(axis=1)
    assert radial_error(centres) > 0.06                      # the flat facets' worst point
    assert radial_error(refined.positions) < 0.006            # the PN surface's, ten times closer
    angle = np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", refined.normals, refined.positions)
                                         / np.linalg.norm(refined.positions, axis=1), -1, 1)))
    assert angle.max() < 1.5                                  # normals near the sphere's
    assert np.allclose(np.linalg.norm(refined.normals, axis=1), 1.0, atol=1e-12)


def test_counts_corners_and_winding():
    coarse = icosphere(1)                                     # V 42, E 120, F 80
    refined = pn_refine(coarse, 4)
    assert refined.triangle_count == 80 * 16
    assert refined.vertex_count == 42 + 120 * 3 + 80 * 3     # corners, 3 per edge, 3 inside each face
    assert np.array_equal(refined.positions[:42], coarse.positions)   # corners exactly kept
    assert facing_out(refined).all()
    assert refined.faces.min() == 0 and refined.faces.max() == refined.vertex_count - 1
    same = pn_refine(coarse, 1)
    assert np.array_equal(same.faces, coarse.faces) and np.array_equal(same.positions, coarse.positions)


def test_flat_normal_regions_stay_flat():
    flat = pn_refine(plane(4), 5)
    assert np.all(flat.positions[:, 2] == 0.0)
    assert np.all(flat.normals == [0.0, 0.0, 1.0])
    box = pn_refine(cube(), 3)                                # split normals: hard edges kept straight
    assert off_own_faces(cube(), box, 3) < 1e-15              # every point on its face of the cube
    assert np.abs(box.positions).max() == pytest.approx(1.0, abs=1e-15)   # nothing bulges
    assert facing_out(box).all()


@pytest.mark.parametrize("mesh", [icosphere(2), torus(16, 8), cube()], ids=["icosphere", "torus", "cube"])
def test_watertight_stays_watertight(mesh):
    assert is_closed(mesh.positions, mesh.faces)
    for segments in (2, 3, 5):
        refined = pn_refine(mesh, segments)
        assert is_closed(refined.positions, refined.faces), f"cracked at {segments} segments"


def test_an_open_mesh_stays_open():
    open_cap = replace(icosphere(1), faces=icosphere(1).faces[1:])
    assert not is_closed(*(lambda m: (m.positions, m.faces))(pn_refine(open_cap, 3)))


def test_zero_normals_and_degenerate_faces_make_no_nan():
    mesh = icosphere(1)
    normals = mesh.normals.copy()
    normals[:5] = 0.0                                         # the file gave no usable normal
    faces = np.concatenate([mesh.faces, [[0, 0, 1]]])          # and one face collapsed to an edge
    refined = pn_refine(replace(mesh, normals=normals, faces=faces), 4)
    assert np.isfinite(refined.positions).all() and np.isfinite(refined.normals).all()
    lengths = np.linalg.norm(refined.normals, axis=1)
    assert np.all((np.abs(lengths - 1.0) < 1e-12) | (lengths == 0.0))
    assert np.any(lengths == 0.0)                             # at the zero corners themselves


def test_huge_coordinates_refine_as_the_same_shape():
    mesh = icosphere(1)
    huge = pn_refine(replace(mesh, positions=mesh.positions * 1e200), 3)
    unit = pn_refine(mesh, 3)
    assert np.isfinite(huge.positions).all()
    assert np.allclose(huge.positions / 1e200, unit.positions, rtol=0, atol=1e-14)
    assert np.allclose(huge.normals, unit.normals, rtol=0, atol=1e-14)


def test_results_are_deterministic():
    data = smooth_seams(read_mesh(str(MESHES / "blub_lowres.obj")), 60.0)
    first, second = pn_refine(data, 3), pn_refine(data, 3)
    for a, b in ((first.positions, second.positions), (first.normals, second.normals), (first.faces, second.faces)):
        assert np.array_equal(a, b)


def test_a_flat_shaded_file_is_smoothed_and_stays_closed():
    blub = read_mesh(str(MESHES / "blub_lowres.obj"))
    assert blub.vertex_count == 3 * blub.triangle_count       # one normal per face in the file
    # As read, every edge but one is a crease (straight): each face stays flat, up to the one edge
    # whose two faces the file gives the same rounded normal (6 digits: 1e-8 off their planes).
    assert off_own_faces(blub, pn_refine(blub, 4), 4) < 1e-7
    smooth = smooth_seams(blub, 60.0)
    assert smooth.vertex_count < blub.vertex_count / 4        # shared again, split only at sharp edges
    refined = pn_refine(smooth, 4)
    assert is_closed(refined.positions, refined.faces)
    assert off_own_faces(smooth, refined, 4) > 1e-3          # and now curved


def test_a_box_from_a_file_keeps_its_flat_faces():
    box = read_mesh(str(MESHES / "box.obj"))
    smooth = smooth_seams(box, 60.0)                          # its edges meet at 90 degrees: kept sharp
    assert np.array_equal(np.unique(smooth.normals, axis=0), np.unique(box.normals, axis=0))
    refined = pn_refine(smooth, 3)
    assert off_own_faces(smooth, refined, 3) < 1e-12 and is_closed(refined.positions, refined.faces)
    assert smooth_seams(icosphere(2), 60.0) is not None and smooth_seams(icosphere(2), 60.0).vertex_count == 162


def test_pn_segments_keep_the_budget():
    assert pn_segments(1886) == 16                            # blub: 482,816 triangles
    assert pn_segments(20_000) == 5 and pn_segments(100_000) == 2 and pn_segments(500_000) == 2
    with pytest.raises(ReferenceTooLarge, match=f"more than the {PN_BUDGET}"):
        pn_segments(500_001)
