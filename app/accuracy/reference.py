"""What the error view measures a scene against, as plain data (no GL).

In every shading mode the reference is the mesh's finer surface shaded per
fragment (Phong), so the map shows the mesh's error and the mode's together:
for a built-in with an analytic surface a far finer tessellation of it (the
sphere, the torus, the teapot's patches), for a mesh file its PN-triangle
surface (app.mesh.finer). The plane and the cube are flat, so Phong on them
is exact and the reference is the mesh itself.

The finer mesh is named by a MeshSpec whose source is REFERENCE_PREFIX + the
mesh's source; app.render.reference_meshes builds it (app.mesh.finer) and
hands it to the renderer under that spec."""
from __future__ import annotations

from dataclasses import replace

from app.mesh.builtins import PREFIX
from app.mesh.finer import (FLAT, PN_BUDGET, SPHERE_LEVEL, TEAPOT_STEPS, TORUS_SEGMENTS, TORUS_SIDES,
                            ReferenceTooLarge, pn_segments)
from app.scene.model import MeshSpec, Scene

REFERENCE_MODE = "phong"
REFERENCE_PREFIX = "reference:"
ICOSPHERE = "builtin:icosphere:"
SPHERE_REFERENCE_LEVEL = SPHERE_LEVEL


def reference_spec(spec: MeshSpec) -> MeshSpec | None:
    """The spec of `spec`'s finer surface; None where the mesh is its own
    reference (flat built-ins, an icosphere as fine as the sphere's)."""
    name = spec.source[len(PREFIX):] if spec.source.startswith(PREFIX) else None
    if name in FLAT:
        return None
    level = icosphere_level(spec.source)
    if level is not None and level >= SPHERE_REFERENCE_LEVEL:
        return None
    return replace(spec, source=REFERENCE_PREFIX + spec.source)


def reference_scene(scene: Scene) -> Scene:
    """The scene the error map compares `scene` with: per fragment, on the finer surface."""
    spec = reference_spec(scene.mesh)
    shaded = scene.with_(shading=REFERENCE_MODE)
    return shaded if spec is None else shaded.with_(mesh=spec)


def is_reference(spec: MeshSpec) -> bool:
    return spec.source.startswith(REFERENCE_PREFIX)


def coarse_spec(spec: MeshSpec) -> MeshSpec:
    """The mesh a reference spec is the finer surface of."""
    return replace(spec, source=spec.source[len(REFERENCE_PREFIX):]) if is_reference(spec) else spec


def icosphere_level(source: str) -> int | None:
    """The level of a built-in icosphere, None for any other mesh."""
    tail = source[len(ICOSPHERE):] if source.startswith(ICOSPHERE) else ""
    return int(tail) if tail.isdigit() else None


def reference_words(spec: MeshSpec, triangles: int | None = None) -> str:
    """What the reference is, in words (`triangles`: the mesh's, for a file)."""
    name = spec.source[len(PREFIX):] if spec.source.startswith(PREFIX) else None
    if name in FLAT:
        return "the mesh itself: its faces are flat, so Phong is exact on them"
    if icosphere_level(spec.source) is not None:
        if reference_spec(spec) is None:
            return f"the mesh itself: an icosphere as fine as the reference sphere (level {SPHERE_REFERENCE_LEVEL})"
        return f"the sphere itself (a level-{SPHERE_REFERENCE_LEVEL} icosphere, 327,680 triangles)"
    if name == "torus":
        return (f"the torus itself ({TORUS_SEGMENTS} x {TORUS_SIDES} steps, "
                f"{2 * TORUS_SEGMENTS * TORUS_SIDES:,} triangles)")
    if name == "teapot":
        return (f"Newell's Bezier patches tessellated {TEAPOT_STEPS} x {TEAPOT_STEPS} per patch "
                f"(16 times the built-in's triangles)")
    return _pn_words(triangles)


def _pn_words(triangles: int | None) -> str:
    if triangles is None:
        return "the mesh smoothed by PN triangles (curved point-normal triangles), split finer"
    try:
        segments = pn_segments(triangles)
    except ReferenceTooLarge:
        return (f"the mesh itself: no finer surface, as {triangles:,} triangles split even 4 ways "
                f"would pass the reference's {PN_BUDGET:,}")
    return (f"the mesh smoothed by PN triangles (curved point-normal triangles), each split into "
            f"{segments * segments} ({triangles * segments * segments:,} triangles)")
