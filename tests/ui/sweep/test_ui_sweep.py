"""The Sweep window: its parameter table covers the lecture's parameters and
every specular model and mistake the scene model knows; the panel builds the
sweep the command line would (bad values are one red line, nothing starts);
the controller renders it on worker processes without blocking, each cell the
picture `render` gives, cancels, and saves the same sheet `sweep` writes; a
click on a cell adopts its scene. In the real window (pyglet under Xvfb, real
X clicks from xdotool) the View menu opens it and the grid fills in."""
from __future__ import annotations

import time

import numpy as np
import pytest

from app.scene.model import MISTAKES, SPECULAR_MODELS, Light, Scene
from app.sweep.plan import cells, make_sweep
from app.ui.state.ui_state import Request, UiState
from app.ui.sweep.params import LECTURE_PARAMETERS, make_vary, sweep_parameters
from app.ui.sweep.panel import sweep_window
from app.ui.state.sweep import CANCEL, SAVE_SHEET, START, SweepState
from app.ui.layout import Layout
from sweep_support import ScriptedSweepWidgets
from ui_support import (TextureBook, close_explorer, frames, need_xdotool, open_explorer, screen_after_frame,  # noqa: F401
                        scroll_into_view,
                        window_test, x_click, xvfb_display)

LAYOUT = Layout(1280, 720, 20, 22)
SPOT = Scene(lights=(Light(type="spot", position=(0.0, 0.0, 3.0), cutoff_deg=25.0, edge_deg=5.0),))


def shown(**setup) -> UiState:
    return UiState(scene=SPOT, sweep=SweepState(show=True, **setup))


def test_table_has_every_parameter():
    """Table has the lecture parameters and every option and mistake."""
    parameters = sweep_parameters()
    keys = {p.key for p in parameters}
    for key in ("material.shininess", "material.ambient", "material.diffuse", "material.specular",
                "lights[{light}].cutoff_deg", "lights[{light}].edge_deg", "lights[{light}].exponent",
                "lights[{light}].attenuation[0]", "lights[{light}].attenuation[1]",
                "lights[{light}].attenuation[2]", "shading", "mesh.source", "lights[{light}].type",
                "lighting.specular"):
        assert key in keys, key
    assert [p.mistake for p in parameters if p.mistake] == list(MISTAKES)
    specular = next(p for p in parameters if p.key == "lighting.specular")
    assert specular.values.split(",") == list(SPECULAR_MODELS)
    for p in LECTURE_PARAMETERS:  # each one's first values fit a spot-lit scene
        vary = make_vary(p, p.values, SPOT, 0)
        assert len(vary.values) >= 2, p.label


def test_a_parameter_is_the_same_sweep_as_the_command_lines():
    ks = next(p for p in sweep_parameters() if p.label == "ks strength")
    assert make_vary(ks, "0,0.5", SPOT, 0) == make_sweep(SPOT, ["material.specular=0,0.5"]).columns
    cone = next(p for p in sweep_parameters() if p.label == "δ (cone)")
    two = SPOT.with_(lights=(Light(), *SPOT.lights))
    assert make_vary(cone, "10,20", two, 1).key == "lights[1].cutoff_deg"


def test_a_mistake_is_swept_off_and_on_keeping_the_others():
    scene = SPOT.with_(lighting=SPOT.lighting.__class__(mistakes=("specular_everywhere",)))
    mistake = next(p for p in sweep_parameters() if p.mistake == "no_renormalize")
    vary = make_vary(mistake, "", scene, 0)
    assert vary.values == (["specular_everywhere"], ["specular_everywhere", "no_renormalize"])
    assert vary.labels == ("without no_renormalize", "with no_renormalize")


def test_render_builds_the_plan_and_asks_the_controller_to_start():
    ui = ScriptedSweepWidgets(edits={"Columns##columns": "ks strength", "Rows##rows": "shading mode"},
                              clicks={"Render"})
    state = sweep_window(shown(), ui, LAYOUT)
    setup = state.sweep
    assert setup.command == START and setup.running and not setup.error
    assert setup.plan.shape == (3, 3) and setup.plan.columns.key == "material.specular"
    assert setup.rows == "shading mode" and setup.row_values == "flat,gouraud,phong"
    assert "9 cells" in state.status.text


@pytest.mark.parametrize("edits, message", [
    ({"Values##columns": "3,abc"}, "expected a number"),
    ({"Values##columns": "3,-1"}, "shininess"),
    ({"Rows##rows": "α (shininess)"}, "both the columns and the rows"),
    ({"Cell size": (4, 4)}, "cell size"),
    ({"Columns##columns": "soft edge"}, "only a spot light has a soft edge (light 1 is point)"),
    ({"Values##columns": ",".join(map(str, range(1, 301)))}, "300 values, more than the 256 cells a sweep may have"),
    ({"Values##columns": ",".join(map(str, range(1, 21))), "Cell size": (1024, 1024)},
     "Sweep: the sheet would be 20774x1138 pixels (20 by 1 cells of 1024x1024, with labels), "
     "more than the 16384 a side may have"),
])
def test_bad_values_are_one_red_line_and_nothing_starts(edits, message):
    ui = ScriptedSweepWidgets(edits=edits, clicks={"Render"})
    state = sweep_window(shown().with_(scene=Scene()), ui, LAYOUT)
    assert state.sweep.command is None and state.sweep.plan is None
    assert message in state.sweep.error and ("text", state.sweep.error, True) in ui.seen


def test_the_grid_is_labelled_and_a_clicked_cell_is_adopted():
    plan = make_sweep(SPOT, ["material.shininess=3,100", "shading=gouraud,phong"], "32x24")
    setup = SweepState(show=True, plan=plan, finished=4, thumbnails=tuple(((r, c), 7) for r in range(2)
                                                                           for c in range(2)))
    state = UiState(scene=SPOT, sweep=setup)
    ui = ScriptedSweepWidgets(clicks={"##cell1,0"})
    adopted = sweep_window(state, ui, LAYOUT)
    assert ui.captions == ["3", "100", "gouraud", "phong"]
    assert sorted(ui.cells) == ["##cell0,0", "##cell0,1", "##cell1,0", "##cell1,1"]
    expected = cells(plan)[2].scene.with_(image=SPOT.image)
    assert adopted.scene == expected and adopted.scene.shading == "phong"
    assert adopted.scene.material.shininess == 3 and "Adopted" in adopted.status.text
    assert setup.complete and "Save sheet..." in ui.seen
    unfinished = sweep_window(state.with_(sweep=setup.with_(finished=3, thumbnails=setup.thumbnails[:3])),
                              ScriptedSweepWidgets(clicks={"##cell1,1"}), LAYOUT)
    assert unfinished.scene == SPOT and "Save sheet..." not in ui.seen[len(ui.seen):]


def test_closing_the_window_hides_it():
    state = sweep_window(shown(), ScriptedSweepWidgets(clicks={"close:Sweep"}), LAYOUT)
    assert not state.sweep.show


def run_until_done(controller, state: UiState, timeout: float = 120.0) -> UiState:
    deadline = time.monotonic() + timeout
    state = controller.frame(state, LAYOUT)
    while state.sweep.running and time.monotonic() < deadline:
        time.sleep(0.05)
        state = controller.frame(state, LAYOUT)
    assert not state.sweep.running, "the sweep did not finish"
    return state


@pytest.fixture
def controller(gl_context):
    from app.ui.sweep.controller import SweepController
    textures = TextureBook()
    made = SweepController(gl_context, textures, jobs=2)
    made.widgets = ScriptedSweepWidgets()
    made.textures_seen = textures
    yield made
    made.release()
    assert not textures.textures, "textures left registered"


def test_controller_renders_and_saves(controller, pool, tmp_path):
    """Controller renders each cell as render does and saves the sheet."""
    from app.sweep.sheet import read_sheet_json
    plan = make_sweep(SPOT, ["material.shininess=3,100", "shading=flat,phong"], "48x36")
    state = UiState(scene=SPOT, sweep=SweepState(show=True, plan=plan, command=START, running=True))
    first = controller.frame(state, LAYOUT)
    assert first.sweep.command is None and first.sweep.running  # started, not waited for
    done = run_until_done(controller, first)
    assert done.sweep.finished == 4 and done.sweep.complete and not done.sweep.error
    assert "Sweep done" in done.status.text
    for cell in cells(plan):
        texture = controller.textures_seen.textures[done.sweep.thumbnail(cell.index)]
        shown_pixels = np.frombuffer(texture.read(), np.uint8).reshape(36, 48, 3)
        assert np.array_equal(shown_pixels, pool.render(cell.scene, float_target=False)), cell.index
    sheet = tmp_path / "sheet"
    saved = controller.frame(done.ask(SAVE_SHEET, str(sheet)), LAYOUT)
    assert not saved.requests and not saved.status.error and (tmp_path / "sheet.png").exists()
    data = read_sheet_json(tmp_path / "sheet.png")
    assert data["sweep"]["vary"][0]["key"] == "material.shininess" and len(data["cells"]) == 4
    again = controller.frame(done.ask(SAVE_SHEET, str(tmp_path / "sheet.png")), LAYOUT)
    assert again.confirm is not None and again.confirm.request == Request(SAVE_SHEET, str(tmp_path / "sheet.png"),
                                                                          confirmed=True)


def test_controller_cancels_and_forgets(controller):
    """Controller cancels and a new render forgets the old cells."""
    big = make_sweep(SPOT, ["material.shininess=1,2,3,4,5,6,7,8", "shading=flat,gouraud,phong"], "256x192")
    state = controller.frame(UiState(scene=SPOT, sweep=SweepState(plan=big, command=START, running=True)), LAYOUT)
    cancelled = controller.frame(state.with_(sweep=state.sweep.with_(command=CANCEL)), LAYOUT)
    assert not cancelled.sweep.running and cancelled.sweep.finished < 24 and controller.run is None
    assert not cancelled.sweep.complete
    small = make_sweep(SPOT, ["shading=flat,phong"], "32x24")
    done = run_until_done(controller, cancelled.with_(sweep=cancelled.sweep.with_(plan=small, command=START)))
    assert done.sweep.finished == 2 and len(controller.textures_seen.textures) == 2


def test_save_before_the_sweep_is_finished_is_refused(controller, tmp_path):
    state = controller.frame(UiState(scene=SPOT).ask(SAVE_SHEET, str(tmp_path / "x.png")), LAYOUT)
    assert state.status.error and state.status.text == "The sweep is not finished: nothing to save"
    assert not (tmp_path / "x.png").exists() and not any(r.kind == SAVE_SHEET for r in state.requests)


# -- the real window -----------------------------------------------------------

def wait_for_sweep(config, timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while config.state.sweep.running and time.monotonic() < deadline:
        frames(config, 1)
        time.sleep(0.05)
    frames(config, 2)
    assert not config.state.sweep.running and config.state.sweep.complete, config.state.sweep.error


@window_test
def test_sweep_window_renders_adopts_saves(tmp):
    """Sweep window renders adopts and saves in the real window."""
    from PIL import Image
    from app.sweep.sheet import read_sheet_json

    need_xdotool()
    config = open_explorer()
    try:
        config.widgets.rects, config.sweeps.widgets.rects = {}, {}
        frames(config, 2)
        x_click(config, config.widgets.rects["View"])
        x_click(config, config.widgets.rects["Sweep..."])
        assert config.state.sweep.show
        sweep = config.state.sweep.with_(rows="shading mode", row_values="gouraud,phong")
        config.state = config.state.with_(sweep=sweep)
        frames(config, 2)
        x_click(config, config.sweeps.widgets.rects["Render"], frames_after=3)
        assert config.state.sweep.plan.shape == (2, 3)
        wait_for_sweep(config)
        Image.fromarray(screen_after_frame(config)).save(tmp / "sweep-window.png")
        plan = config.state.sweep.plan
        # The Sweep window docks under the view: the second row may need the wheel.
        x_click(config, scroll_into_view(config, config.sweeps.widgets.rects, "##cell1,2", "Sweep"))  # α 100, Phong
        assert config.state.scene.material.shininess == 100 and config.state.scene.shading == "phong"
        assert config.state.scene == cells(plan)[5].scene.with_(image=config.state.scene.image)
        x_click(config, scroll_into_view(config, config.sweeps.widgets.rects, "Save sheet...", "Sweep"))
        dialog = config.state.dialog
        assert dialog is not None and dialog.purpose == SAVE_SHEET and dialog.name == "sweep.png"
        from dataclasses import replace
        config.state = config.state.with_(dialog=replace(dialog, folder=str(tmp)))
        frames(config, 3)
        x_click(config, config.widgets.rects["Save"], frames_after=3)
        data = read_sheet_json(tmp / "sweep.png")
        assert [v["key"] for v in data["sweep"]["vary"]] == ["material.shininess", "shading"]
        assert "Saved sheet" in config.state.status.text
    finally:
        close_explorer(config)


def test_varied_spot_type_drops_soft_edge():
    """A spot varied to another type drops its soft edge only there."""
    sweep = make_sweep(SPOT, ["lights[0].type=point,spot,directional"])
    lights = [cell.scene.lights[0] for cell in cells(sweep)]
    assert [(l.type, l.edge_deg) for l in lights] == [("point", 0.0), ("spot", 5.0), ("directional", 0.0)]
