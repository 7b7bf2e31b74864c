"""The window's side of app.ui.state.actions.Host: what needs the GL context (mesh
uploads, offscreen screenshots, the window read-back) or a live dialog."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from app.model.transforms import model_matrix
from app.render.context import max_framebuffer_size
from app.render.headless import check_image_size
from app.scene.model import MeshSpec
from app.scene.png import write_png
from app.ui.view.screenshot import read_window, render_view, sized
from app.ui.window.dialogs import PURPOSES, NativeDialog, in_window_dialog, native_available, relisted
from app.ui.state.analysis import SINGLE
from app.ui.state.actions import Finish, describe
from app.ui.files.opened import USER_ERRORS
from app.ui.state.ui_state import MeshInfo, UiState
from app.ui.view.draw import View3D
from app.ui.window.mesh_loader import MeshJob, MeshLoader

MAX_RESIDENT_MESHES = 3  # meshes kept on the GPU: the current one and a few to go back to


def _info(spec: MeshSpec, data) -> MeshInfo:
    return MeshInfo(spec.source, data.triangle_count, data.vertex_count, data.normals_from_file)


class WindowHost:
    """Carries out requests on the window's context for app.ui.state.actions."""

    def __init__(self, view: View3D, viewport_of):
        self.view = view
        self.viewport_of = viewport_of        # () -> the 3D view's GL viewport
        self.native: NativeDialog | None = None
        # (path, scene, frames to wait, the view's viewport to read before the UI pass or None: the window)
        self.pending_capture: tuple[Path, object, int, tuple | None] | None = None
        self._resident: set[MeshSpec] = set()
        self.loader = MeshLoader()
        self._to_upload: MeshJob | None = None  # read and prepared: uploaded next frame
        self._spheres: dict[MeshSpec, tuple[np.ndarray, np.ndarray, float]] = {}

    # -- meshes ---------------------------------------------------------------

    def mesh_info(self, spec: MeshSpec) -> MeshInfo:
        """Load (or find) the mesh on the GPU, on this thread; MeshError if it cannot be read."""
        self._make_room(spec)
        data = self.view.renderer.prepared_mesh(spec).data
        self._resident.add(spec)
        return _info(spec, data)

    def _make_room(self, spec: MeshSpec) -> None:
        if spec not in self._resident and len(self._resident) >= MAX_RESIDENT_MESHES:
            self.view.renderer.forget_meshes()  # a draw reloads whatever it still needs
            self._resident.clear()

    def show_mesh(self, state: UiState, spec: MeshSpec, finish: Finish) -> UiState:
        """finish(state, MeshInfo) at once for a built-in or a mesh already on
        the GPU; otherwise once read and prepared off the UI thread (see poll_loading)."""
        self.cancel_loading()
        if spec.source.startswith("builtin:") or self.view.renderer.holds_mesh(spec):
            return finish(state.with_(loading=None), self.mesh_info(spec))
        self.loader.start(spec, finish)
        return state.with_(loading=self.loader.progress())

    def cancel_loading(self) -> MeshSpec | None:
        """Drop the pending load (the mesh shown stays); the spec it was for, or None."""
        job, self._to_upload = self._to_upload, None
        dropped = self.loader.cancel()
        return dropped or (job.spec if job else None)

    @property
    def loading(self) -> bool:
        return self.loader.job is not None or self._to_upload is not None

    def poll_loading(self, state: UiState) -> UiState:
        """Once a frame: the load's progress; a finished mesh is shown as
        "uploading" for one frame, then uploaded (GL: this thread) and handed
        to its finish. A file that cannot be read is reported, nothing changed."""
        if self._to_upload is not None:
            job, self._to_upload = self._to_upload, None
            self._make_room(job.spec)
            data = self.view.renderer.adopt_mesh(job.spec, job.result, job.identity).mesh.data
            self._resident.add(job.spec)
            return job.finish(state.with_(loading=None), _info(job.spec, data))
        job = self.loader.finished()
        if job is None:
            return state.with_(loading=self.loader.progress()) if state.loading or self.loading else state
        if job.error is None:
            self._to_upload = job
            return state.with_(loading=job.progress())
        if isinstance(job.error, USER_ERRORS):
            return state.with_(loading=None).report(describe(job.error), True)
        raise job.error  # a bug, not a bad file: as loud as on the UI thread

    def mesh_sphere(self, state: UiState) -> tuple[tuple, float]:
        """World-space centre and radius of the mesh (largest vertex distance)."""
        spec = state.scene.mesh
        if spec not in self._spheres:
            mesh = self.view.renderer.prepared_mesh(spec)
            centre = (mesh.bounds_min + mesh.bounds_max) / 2.0
            radius = float(np.linalg.norm(mesh.positions - centre, axis=1).max())
            self._spheres[spec] = (mesh.to_object, centre, radius)
        to_object, centre, radius = self._spheres[spec]
        matrix = model_matrix(state.scene.transform) @ to_object
        world_centre = matrix[:3, :3] @ centre + matrix[:3, 3]
        return tuple(world_centre), radius * float(np.linalg.norm(matrix[:3, :3], 2))

    def view_aspect(self) -> float:
        _, _, width, height = self.viewport_of()
        return width / height

    # -- screenshots ----------------------------------------------------------

    def screenshot(self, state: UiState, path: Path, include_ui: bool) -> None:
        viewport = self.viewport_of()
        _, _, width, height = viewport
        if include_ui:  # read after next frame's UI pass, when menus have closed
            self.pending_capture = (path, sized(state.scene, width, height), 1, None)
            return
        if state.analysis.view_mode != SINGLE:  # compare panes or the error map: what is on screen
            self.pending_capture = (path, sized(state.scene, width, height), 0, viewport)
            return
        width, height = state.settings.screenshot_size or (width, height)
        check_image_size(width, height, max_framebuffer_size(self.view.ctx))
        scene = sized(state.scene, width, height)
        image = render_view(self.view.renderer, scene, width, height, state.settings.msaa_samples)
        write_png(path, image, scene)

    def finish_capture(self, framebuffer_size, before_ui: bool = False) -> Path | None:
        """After the 3D pass (`before_ui`) or at the end of a frame: write a
        pending shot of the view or of the whole window when due."""
        if self.pending_capture is None or (self.pending_capture[3] is not None) != before_ui:
            return None
        path, scene, wait, viewport = self.pending_capture
        if wait > 0:
            self.pending_capture = (path, scene, wait - 1, viewport)
            return None
        self.pending_capture = None
        image = read_window(self.view.ctx, *framebuffer_size)
        if viewport is not None:  # row 0 of the image is the window's top
            left, bottom, width, height = viewport
            top = image.shape[0] - bottom - height
            image = np.ascontiguousarray(image[top:top + height, left:left + width])
        write_png(path, image, scene)
        return path

    # -- dialogs --------------------------------------------------------------

    def choose(self, state: UiState, purpose: str) -> UiState:
        if native_available():
            self.native = NativeDialog(state, purpose)
            return state
        return state.with_(dialog=in_window_dialog(state, purpose))

    def poll_dialogs(self, state: UiState) -> UiState:
        """A native dialog's answer becomes a request; the in-window one is re-listed."""
        if state.dialog is not None:
            state = state.with_(dialog=relisted(state.dialog))
        if self.native is None:
            return state
        answered, path = self.native.poll()
        if not answered:
            return state
        purpose, self.native = self.native.purpose, None
        # The desktop's save dialog has already asked before replacing a file.
        return state.ask(purpose, path, confirmed=PURPOSES[purpose].mode == "save") if path else state
