"""The levels of detail of the window's mesh, built in a worker process.

Building them (app.mesh.levels) takes seconds for a million triangles, and
fast-simplification holds the GIL while it collapses edges: on a thread the
window would freeze for as long. A process of its own (spawned, so that it
inherits no GL state) builds them while the window goes on drawing the full
mesh; the finished levels are cached on the window's prepared mesh, and the
next frame that asks for them finds them. One mesh at a time: a mesh asked
for while another is built waits for it, and only the newest waits.
"""
from __future__ import annotations

import logging
import multiprocessing
import threading
import weakref
from concurrent.futures import Future, ProcessPoolExecutor

from app.mesh.levels import adopt_levels, build_levels, cached_levels
from app.mesh.model import PreparedMesh

log = logging.getLogger(__name__)


class LevelBuilder:
    """Renderer.levels_wanted for the window: `want(mesh)` starts a build."""

    def __init__(self):
        # Re-entrant: a build that is done before its callback is attached
        # runs the callback at once, inside want()'s hold of the lock.
        self._lock = threading.RLock()
        self._pool: ProcessPoolExecutor | None = None
        self._building: PreparedMesh | None = None
        self._next: PreparedMesh | None = None
        self._given_up: "weakref.WeakSet[PreparedMesh]" = weakref.WeakSet()  # a build failed: not again
        self.built = 0  # meshes whose levels arrived (tests wait on it)

    def want(self, mesh: PreparedMesh) -> None:
        with self._lock:
            if mesh is self._building or mesh in self._given_up or cached_levels(mesh) is not None:
                return
            if self._building is not None:
                self._next = mesh
                return
            self._start(mesh)

    @property
    def busy(self) -> bool:
        return self._building is not None

    def _start(self, mesh: PreparedMesh) -> None:
        if self._pool is None:
            self._pool = ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn"))
        self._building = mesh
        future = self._pool.submit(build_levels, mesh)
        future.add_done_callback(lambda done: self._finished(mesh, done))

    def _finished(self, mesh: PreparedMesh, done: Future) -> None:
        try:
            adopt_levels(mesh, done.result())
            self.built += 1
        except Exception as exc:  # the full mesh is drawn instead; nothing for the user to fix
            log.warning("levels of detail not built: %s", exc)
            self._given_up.add(mesh)
        with self._lock:
            self._building, following, self._next = None, self._next, None
            if following is not None and cached_levels(following) is None:
                self._start(following)

    def close(self) -> None:
        with self._lock:
            pool, self._pool, self._next = self._pool, None, None
        if pool is not None:
            pool.shutdown(wait=False, cancel_futures=True)
