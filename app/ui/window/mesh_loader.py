"""Reading and preparing a mesh on a worker thread, so that a large file
does not freeze the window. The upload to the GPU stays on the UI thread
(the window's GL context is current there only): the window polls each frame
and uploads a finished mesh itself.

One load at a time: starting another, or cancelling, drops the current one.
A dropped load's thread stops at the next step boundary (Python cannot stop
it inside the parser) and its result is thrown away.
"""
from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from app.mesh.load import memory_is_mesh_error, read_mesh
from app.mesh.model import PreparedMesh
from app.mesh.prepare import prepare
from app.render.renderer import file_identity
from app.scene.model import MeshSpec
from app.ui.state.ui_state import LoadProgress

STAGES = ("reading", "preparing", "uploading")  # the last one is the window's, on the UI thread


class Cancelled(Exception):
    """The load was dropped before it finished."""


@dataclass
class MeshJob:
    """One mesh read and prepared on its own thread. `finish` is what the
    window does with it once uploaded: (state, MeshInfo) -> state."""
    spec: MeshSpec
    finish: Callable
    read: Callable = read_mesh
    started: float = field(default_factory=time.perf_counter)
    stage: str = STAGES[0]
    result: PreparedMesh | None = None
    error: BaseException | None = None

    def __post_init__(self):
        self.identity = file_identity(self.spec)  # before reading: an edit meanwhile reloads it later
        self.size_bytes = self.identity[1] if self.identity else None
        self.cancelled, self.done = threading.Event(), threading.Event()
        self._thread = threading.Thread(target=self._run, name="mesh-loader", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        try:
            data = self.read(self.spec.source, self.spec.crease_angle_deg)
            self._step("preparing")
            with memory_is_mesh_error(self.spec.source):
                prepared = prepare(data, self.spec.normalize)
            self._step("uploading")
            self.result = prepared
        except BaseException as exc:  # handed to the UI thread, which reports or re-raises it
            self.error = exc
        finally:
            self.done.set()

    def _step(self, stage: str) -> None:
        if self.cancelled.is_set():
            raise Cancelled()
        self.stage = stage

    def progress(self, now: float | None = None) -> LoadProgress:
        now = time.perf_counter() if now is None else now
        name = os.path.basename(self.spec.source) or self.spec.source
        return LoadProgress(name, self.size_bytes, STAGES.index(self.stage) + 1, len(STAGES), self.stage,
                            now - self.started)

    def join(self, timeout: float | None = None) -> bool:
        """Wait for the thread (tests, shutdown); whether it has ended."""
        self._thread.join(timeout)
        return not self._thread.is_alive()


class MeshLoader:
    """The window's one pending mesh load, if any."""

    def __init__(self, read: Callable = read_mesh):
        self.read = read
        self.job: MeshJob | None = None

    def start(self, spec: MeshSpec, finish: Callable) -> MeshJob:
        self.cancel()
        self.job = MeshJob(spec, finish, self.read)
        return self.job

    def cancel(self) -> MeshSpec | None:
        """Drop the pending load; the spec it was loading, or None."""
        job, self.job = self.job, None
        if job is None:
            return None
        job.cancelled.set()
        return job.spec

    def progress(self) -> LoadProgress | None:
        return self.job.progress() if self.job else None

    def finished(self) -> MeshJob | None:
        """The pending job once its thread is done (then no longer pending), else None."""
        job = self.job
        if job is None or not job.done.is_set():
            return None
        self.job = None
        return job
