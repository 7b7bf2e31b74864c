"""What the error view measures a scene against, as plain data (no GL):
the same scene shaded per fragment (Phong); a Phong scene showing an
icosphere against the sphere itself (a far finer icosphere). Otherwise a
Phong scene is its own reference and the map is zero."""
from __future__ import annotations

from dataclasses import replace

from app.scene.model import Scene

REFERENCE_MODE = "phong"
ICOSPHERE = "builtin:icosphere:"
# 327,680 triangles: facets far below a pixel at any window size, so as far
# as the picture can tell, the analytic sphere an icosphere approximates.
SPHERE_REFERENCE_LEVEL = 7


def reference_scene(scene: Scene) -> Scene:
    """The scene the error map compares `scene` with."""
    if scene.shading != REFERENCE_MODE:
        return scene.with_(shading=REFERENCE_MODE)
    level = icosphere_level(scene)
    if level is not None and level < SPHERE_REFERENCE_LEVEL:
        return scene.with_(mesh=replace(scene.mesh, source=f"{ICOSPHERE}{SPHERE_REFERENCE_LEVEL}"))
    return scene


def icosphere_level(scene: Scene) -> int | None:
    """The level of a built-in icosphere, None for any other mesh."""
    source = scene.mesh.source
    tail = source[len(ICOSPHERE):] if source.startswith(ICOSPHERE) else ""
    return int(tail) if tail.isdigit() else None
