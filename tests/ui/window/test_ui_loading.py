"""Opening a large mesh does not freeze the window: the file is read and
prepared on a worker thread (app.ui.window.mesh_loader), the old mesh stays
shown until the new one is uploaded on the UI thread, Esc stops the load.
Logic first (threads, no GL), then the real window under Xvfb with a large
generated OBJ, its reading held at a gate so the test sees it in progress."""
from __future__ import annotations

import threading
from pathlib import Path

import numpy as np
import pytest

from app.mesh.errors import MeshError
from app.mesh.load import read_mesh
from app.scene.model import MeshSpec
from app.ui.window.mesh_loader import MeshLoader
from ui_support import (close_explorer, frames, frames_until, loaded, open_explorer, screen_after_frame,
                        window_test, xvfb_display)  # noqa: F401

WAIT_S = 60.0


def write_grid_obj(path: Path, n: int) -> int:
    """An n×n grid of quads as an OBJ (a gentle wave, so normals vary); its triangle count."""
    u, v = np.meshgrid(np.linspace(-1, 1, n + 1), np.linspace(-1, 1, n + 1))
    positions = np.column_stack([u.ravel(), v.ravel(), 0.2 * np.sin(3 * u.ravel()) * np.cos(3 * v.ravel())])
    corner = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel() + 1  # OBJ counts from 1
    quads = np.column_stack([corner, corner + 1, corner + n + 2, corner + n + 1])
    with open(path, "w") as obj:
        np.savetxt(obj, positions, fmt="v %.6f %.6f %.6f")
        np.savetxt(obj, quads, fmt="f %d %d %d %d")
    return 2 * n * n


class Gate:
    """A reader that waits until opened: the load is seen in progress, for as long as the test likes."""

    def __init__(self):
        self.opened, self.entered = threading.Event(), threading.Event()

    def __call__(self, source, crease_angle_deg):
        self.entered.set()
        assert self.opened.wait(WAIT_S), "the gate was never opened"
        return read_mesh(source, crease_angle_deg)


def wait_done(loader: MeshLoader):
    job = loader.job
    assert job is not None and job.done.wait(WAIT_S)
    return loader.finished()


def test_a_mesh_is_read_and_prepared_off_the_calling_thread(tmp_path):
    triangles = write_grid_obj(tmp_path / "grid.obj", 20)
    gate, finish = Gate(), object()
    loader = MeshLoader(read=gate)
    job = loader.start(MeshSpec(source=str(tmp_path / "grid.obj")), finish)
    assert gate.entered.wait(WAIT_S)  # the reader runs while this thread goes on
    progress = loader.progress()
    assert (progress.name, progress.step, progress.steps, progress.stage) == ("grid.obj", 1, 3, "reading")
    assert progress.size_bytes == (tmp_path / "grid.obj").stat().st_size and progress.elapsed_s >= 0.0
    assert loader.finished() is None  # not done: nothing to take yet
    gate.opened.set()
    done = wait_done(loader)
    assert done is job and done.finish is finish and done.error is None
    assert done.result.data.triangle_count == triangles and done.progress().stage == "uploading"
    assert loader.job is None and loader.progress() is None


def test_a_cancelled_load_is_never_delivered(tmp_path):
    write_grid_obj(tmp_path / "grid.obj", 10)
    gate = Gate()
    loader = MeshLoader(read=gate)
    job = loader.start(MeshSpec(source=str(tmp_path / "grid.obj")), None)
    assert gate.entered.wait(WAIT_S)
    assert loader.cancel() == job.spec and loader.progress() is None
    gate.opened.set()
    assert job.join(WAIT_S)           # its thread stops at the next step
    assert job.result is None and loader.finished() is None and loader.cancel() is None


def test_a_second_load_drops_the_first(tmp_path):
    write_grid_obj(tmp_path / "grid.obj", 10)
    gate = Gate()
    loader = MeshLoader(read=gate)
    first = loader.start(MeshSpec(source=str(tmp_path / "grid.obj")), "first")
    assert gate.entered.wait(WAIT_S)
    loader.read = read_mesh
    loader.start(MeshSpec(source="builtin:cube"), "second")
    done = wait_done(loader)
    assert done.finish == "second" and done.result.data.triangle_count == 12
    gate.opened.set()
    assert first.join(WAIT_S) and loader.finished() is None


@pytest.mark.parametrize("content", ["v 0 0 nan\nf 1 1 1\n", None])
def test_a_bad_file_comes_back_as_its_mesh_error(tmp_path, content):
    path = tmp_path / "bad.obj"
    if content is not None:
        path.write_text(content)
    loader = MeshLoader()
    loader.start(MeshSpec(source=str(path)), None)
    done = wait_done(loader)
    assert isinstance(done.error, MeshError) and "bad.obj" in str(done.error) and done.result is None


def test_mesh_panel_shows_the_steps_done_and_stops_the_load():
    from app.scene.model import Scene
    from app.ui.panels.mesh import mesh_panel
    from app.ui.state.ui_state import CANCEL_LOAD, LoadProgress, UiState
    from ui_support import ScriptedWidgets

    state = UiState(scene=Scene(), loading=LoadProgress("big.obj", 9_263_325, 2, 3, "preparing", 1.25))
    ui = ScriptedWidgets(clicks={"Stop loading"})
    new = mesh_panel(state, ui)
    assert ("text", "Loading big.obj (9.3 MB): preparing, 1.2 s", False) in ui.seen
    assert ("progress", 1 / 3, "step 2 of 3: preparing") in ui.seen
    assert [r.kind for r in new.requests] == [CANCEL_LOAD]
    idle = ScriptedWidgets()
    mesh_panel(state.with_(loading=None), idle)
    assert "Stop loading" not in idle.seen


GRID = 400  # 320,000 triangles, about 9 MB of OBJ


def view_pixels(config) -> np.ndarray:
    x, y, w, h = config.layout.viewport()
    window = screen_after_frame(config)
    top = window.shape[0] - y - h
    return window[top:top + h, x:x + w].astype(int)


@window_test
def test_large_mesh_loads_in_background(tmp):
    """A large mesh loads while the window keeps drawing and esc stops it."""
    import os
    import subprocess

    from app.ui.panels.status import status_panel
    from ui_support import ScriptedWidgets

    big = tmp / "big.obj"
    triangles = write_grid_obj(big, GRID)
    config = open_explorer()
    try:
        teapot, teapot_view = config.state.scene.mesh, view_pixels(config)
        gate = config.host.loader.read = Gate()
        config.wnd.files_dropped_event_func(500, 300, [str(big)])
        frames(config, 1)
        assert gate.entered.wait(WAIT_S)
        frames(config, 5)  # the UI thread draws on while the file is being read
        loading, job = config.state.loading, config.host.loader.job
        assert loading is not None and (loading.name, loading.stage) == ("big.obj", "reading")
        assert config.state.scene.mesh == teapot and np.abs(view_pixels(config) - teapot_view).max() <= 2
        status = ScriptedWidgets()
        status_panel(config.state, status)
        size_mb = f"{big.stat().st_size / 1e6:.1f} MB"
        assert any(f"Loading big.obj ({size_mb}): reading" in str(s) for s in status.seen), status.seen

        # A real Esc key (X event): it stops the load and no longer closes the window.
        subprocess.run(["xdotool", "key", "Escape"], check=True, env=os.environ)
        frames_until(config, lambda: config.state.loading is None, WAIT_S)
        assert not config.wnd.is_closing and "Stopped loading big.obj" in config.state.status.text
        gate.opened.set()  # the dropped load's thread reads on; its mesh must never be shown
        assert job.join(WAIT_S)
        frames(config, 3)
        assert config.state.scene.mesh == teapot and not config.host.loading

        config.host.loader.read = read_mesh  # again, to the end
        uploads = config.view.renderer.upload_count
        config.wnd.files_dropped_event_func(500, 300, [str(big)])
        drawn = loaded(config)
        assert config.state.scene.mesh.source == str(big) and config.state.mesh.triangles == triangles
        assert config.view.renderer.upload_count == uploads + 1 and not config.state.status.error
        assert drawn >= 2  # at least the "uploading" frame before the upload itself
        assert np.abs(view_pixels(config) - teapot_view).max() > 40, "the new mesh is not shown"
    finally:
        close_explorer(config)
