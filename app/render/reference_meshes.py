"""The error view's finer reference meshes (app.mesh.finer), built once per
mesh spec and file version and kept in memory, so that a slider, a view
change or the window forgetting its GPU meshes never builds one again.

With `background`, a build runs on a worker thread (a PN surface of a large
file takes a moment) and `ready` answers None until it is done; the window
polls each frame. Headless code builds on the calling thread."""
from __future__ import annotations

from collections import OrderedDict
from concurrent.futures import Future, ThreadPoolExecutor

from app.accuracy.reference import coarse_spec
from app.mesh.errors import MeshError
from app.mesh.finer import finer_mesh
from app.mesh.model import PreparedMesh
from app.render.renderer import Renderer, file_identity
from app.scene.model import MeshSpec

KEPT = 3   # reference meshes held in memory: the current one and a few to go back to


class ReferenceMeshes:
    """`ready(spec)`: the spec to draw as the reference of REFERENCE spec `spec`."""

    def __init__(self, renderer: Renderer, background: bool = False):
        self.renderer = renderer
        self._built: OrderedDict[MeshSpec, tuple[tuple | None, PreparedMesh | MeshError | None]] = OrderedDict()
        self._pending: dict[MeshSpec, tuple[tuple | None, Future]] = {}
        self._pool = ThreadPoolExecutor(1, thread_name_prefix="reference-mesh") if background else None
        self.build_count = 0   # for tests: each spec is built once

    def ready(self, spec: MeshSpec) -> MeshSpec | None:
        """`spec` once its finer mesh is on the GPU; the coarse spec where there
        is none (flat, or too large: `problem` says why); None while building."""
        coarse = coarse_spec(spec)
        identity = file_identity(coarse)
        built = self._built.get(spec)
        if built is None or built[0] != identity:
            built = self._collect(spec, coarse, identity)
            if built is None:
                return None
        self._built.move_to_end(spec)
        mesh = built[1]
        if not isinstance(mesh, PreparedMesh):
            return coarse
        if not self.renderer.holds_mesh(spec):
            self.renderer.adopt_mesh(spec, mesh, file_identity(spec))
        return spec

    def building(self) -> bool:
        """A build is still running on the worker (one `ready` has not collected yet)."""
        return any(not future.done() for _, future in self._pending.values())

    def problem(self, spec: MeshSpec) -> str | None:
        """Why `spec` has no finer mesh, when building it failed (one line)."""
        built = self._built.get(spec)
        return str(built[1]) if built is not None and isinstance(built[1], MeshError) else None

    def _collect(self, spec: MeshSpec, coarse: MeshSpec, identity):
        """Start, finish or (without a worker) do the build; the cache entry or None."""
        pending = self._pending.get(spec)
        if pending is not None and pending[0] != identity:
            pending[1].cancel()   # the file changed meanwhile: build from the new one
            del self._pending[spec]
            pending = None
        if pending is None:
            mesh = self.renderer.prepared_mesh(coarse)   # the mesh on screen: already loaded
            job = (lambda: _build(coarse, mesh))
            if self._pool is None:
                return self._keep(spec, identity, job())
            self._pending[spec] = (identity, self._pool.submit(job))
            return None
        if not pending[1].done():
            return None
        del self._pending[spec]
        return self._keep(spec, identity, pending[1].result())   # a bug on the worker is raised here

    def _keep(self, spec: MeshSpec, identity, mesh):
        self.build_count += 1
        self._built[spec] = (identity, mesh)
        self._built.move_to_end(spec)
        while len(self._built) > KEPT:
            self._built.popitem(last=False)
        return self._built[spec]

    def release(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
        self._built.clear()
        self._pending.clear()


def _build(coarse: MeshSpec, mesh: PreparedMesh) -> PreparedMesh | MeshError | None:
    try:
        return finer_mesh(coarse.source, mesh, coarse.normalize, coarse.crease_angle_deg)
    except MeshError as exc:   # too large: said in the view, the mesh is its own reference
        return exc
