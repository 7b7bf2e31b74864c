"""The starting mesh is read off the UI thread (the window appears at once,
and the load can be stopped as any later one), and a session whose mesh
file is missing for a moment keeps naming it (issue 20: the teapot was
autosaved over session.json within seconds; a 92 s load kept the window
from appearing, with no way to cancel)."""
from __future__ import annotations

import json
import threading

from app.scene.model import MeshSpec, Scene
from app.ui.files.session import Autosaver
from app.ui.state.session_mesh import TEAPOT, session_scene, settled, standing_in
from app.ui.state.ui_state import UiState
from ui_support import close_explorer, frames, frames_until, loaded, open_explorer, window_test, xvfb_display  # noqa: F401

TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
WAIT_S = 60.0


def test_the_session_keeps_the_mesh_the_teapot_stands_in_for():
    spec = MeshSpec(source="/mnt/away/model.obj")
    state = standing_in(UiState(scene=Scene(mesh=spec)), spec)
    assert state.scene.mesh == TEAPOT and session_scene(state).mesh == spec
    assert settled(state) == state  # the teapot still stands in
    picked = state.with_(scene=state.scene.with_(mesh=MeshSpec(source="builtin:icosphere:2")))
    assert settled(picked).session_mesh is None and session_scene(settled(picked)) == picked.scene


def test_session_backed_up_before_first_write(tmp_path):
    path = tmp_path / "session.json"
    path.write_text('{"format": 1}\n')
    saver = Autosaver(path, write=lambda value, p: p.write_text(value), backup=True)
    assert saver.flush("first") is None and saver.flush("second") is None
    assert (tmp_path / "session.json.bak").read_text() == '{"format": 1}\n'  # as the run found it
    assert path.read_text() == "second"


def _session(tmp, mesh: str) -> None:
    folder = tmp / "config" / "lighting-explorer"
    folder.mkdir(parents=True, exist_ok=True)
    scene = {"format": 1, "mesh": {"source": mesh}, "shading": "gouraud"}
    (folder / "session.json").write_text(json.dumps(scene))


@window_test
def test_a_briefly_missing_session_mesh_is_kept_in_the_session(tmp):
    model = tmp / "disk" / "model.obj"
    _session(tmp, str(model))  # the disk is not mounted: the file is not there
    folder = tmp / "config" / "lighting-explorer"
    original = (folder / "session.json").read_text()
    config = open_explorer()
    try:
        frames_until(config, lambda: config.state.loading is None and not config.host.loading, WAIT_S)
        state = config.state
        assert state.scene.mesh == TEAPOT and state.status.error and "model.obj" in state.status.text
        config.state = state.with_(scene=state.scene.with_(shading="flat"))  # an edit: autosaved
        frames(config, 2)
        config._persist()  # at once, not in 3 s
        saved = json.loads((folder / "session.json").read_text())
        assert saved["mesh"]["source"] == str(model) and saved["shading"] == "flat"
        assert (folder / "session.json.bak").read_text() == original
    finally:
        close_explorer(config)
    assert json.loads((folder / "session.json").read_text())["mesh"]["source"] == str(model)
    model.parent.mkdir()
    model.write_text(TRIANGLE)  # the disk is back
    config = open_explorer()
    try:
        loaded(config)
        assert config.state.scene.mesh.source == str(model) and config.state.mesh.triangles == 1
        assert config.state.scene.shading == "flat" and config.state.session_mesh is None
    finally:
        close_explorer(config)


@window_test
def test_starting_mesh_loads_off_ui_thread_and_stops(tmp):
    from app.ui.state.commands import run_command
    from app.ui.window.mesh_loader import MeshLoader

    model = tmp / "model.obj"
    model.write_text(TRIANGLE)
    _session(tmp, str(model))
    entered, opened = threading.Event(), threading.Event()

    def slow(source, crease_angle_deg):  # a read that takes as long as the test likes
        entered.set()
        opened.wait(WAIT_S)
        raise OSError("never read")
    MeshLoader.__init__.__defaults__ = (slow,)
    config = open_explorer()  # returns after two frames: the window did not wait for the mesh
    try:
        assert entered.wait(WAIT_S)
        frames(config, 2)
        assert config.state.loading is not None and config.state.loading.name == "model.obj"
        assert config.state.scene.mesh == TEAPOT
        config.state = run_command(config.state, "cancel_load")
        frames_until(config, lambda: config.state.loading is None, WAIT_S)
        assert "Stopped loading model.obj" in config.state.status.text
        assert config.state.scene.mesh == TEAPOT
        assert session_scene(config.state).mesh.source == str(model)  # still the session's
    finally:
        opened.set()
        close_explorer(config)


QUAD_PLY = ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")


@window_test
def test_session_quad_ply_opens_and_bad_ply_is_one_line(tmp):
    quad = tmp / "quad.ply"
    quad.write_text(QUAD_PLY)  # once a traceback at every start (issue 20)
    _session(tmp, str(quad))
    config = open_explorer()
    try:
        loaded(config)
        assert config.state.scene.mesh.source == str(quad) and config.state.mesh.triangles == 2
        assert not config.state.status.error
        for name, text in [("cut.ply", QUAD_PLY[:-8]), ("split.ply", QUAD_PLY.replace("1 1 0\n", "1 1\n0\n")),
                           ("bad.off", "OFF\n4 1 0\n0 0 0\n")]:
            path = tmp / name
            path.write_text(text)
            config.wnd.files_dropped_event_func(500, 300, [str(path)])
            frames(config, 2)
            loaded(config)
            if name == "split.ply":  # a vertex over two lines is read as the format says
                assert config.state.scene.mesh.source == str(path) and config.state.mesh.triangles == 2
                continue
            assert config.state.status.error and name in config.state.status.text
            assert "\n" not in config.state.status.text
        assert config.ctx.error == "GL_NO_ERROR"
    finally:
        close_explorer(config)


def test_opening_a_scene_forgets_the_kept_mesh(tmp_path):
    """A scene the user opens (its mesh the teapot too) is the session's whole."""
    from app.ui.state.actions import open_any
    from app.ui.state.ui_state import OPEN, Request

    class Host:  # the window's part open_any uses: the teapot is shown at once
        def show_mesh(self, state, spec, finish):
            return finish(state, None)
    path = tmp_path / "other.json"
    path.write_text(json.dumps({"format": 1, "shading": "flat"}))
    spec = MeshSpec(source="/mnt/away/model.obj")
    state = standing_in(UiState(scene=Scene(mesh=spec)), spec)
    state = open_any(state, Request(OPEN, str(path)), Host())
    assert state.scene.shading == "flat" and session_scene(state).mesh == TEAPOT
