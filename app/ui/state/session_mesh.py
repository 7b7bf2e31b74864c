"""The session's mesh while the teapot stands in for it.

At start the session's (or the command line's) mesh file is read off the UI
thread like any later load, so the window appears at once and Escape (or
the Cancel button) stops a load that takes too long; the teapot is shown
meanwhile. A mesh that cannot be read (an unmounted disk, a file moved for
a moment) leaves the teapot shown with a message, and the session file keeps
naming the mesh: `session_mesh` is what session.json is written with until
the user picks another mesh, so a briefly missing file does not cost the
session its mesh.
"""
from __future__ import annotations

from dataclasses import replace

from app.scene.model import MeshSpec, Scene

TEAPOT = MeshSpec()


def standing_in(state, spec: MeshSpec):
    """`state` showing the teapot in place of `spec`, which the session keeps."""
    return state.with_(scene=replace(state.scene, mesh=TEAPOT), session_mesh=spec)


def session_scene(state) -> Scene:
    """The scene the session file is written with."""
    kept = state.session_mesh
    if kept is None or state.scene.mesh != TEAPOT:
        return state.scene
    return replace(state.scene, mesh=kept)


def settled(state):
    """`state` forgetting the kept mesh once another than the teapot is shown
    (the kept one arrived, or the user picked one)."""
    if state.session_mesh is not None and state.scene.mesh != TEAPOT:
        return state.with_(session_mesh=None)
    return state
