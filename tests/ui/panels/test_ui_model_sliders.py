"""The new continuous controls are uniforms only: dragging the emission,
the global ambient or a spot's soft edge (once it is on) through their panels
never recompiles a program nor re-uploads the mesh (headless GL, the window's
View3D); a discrete option (Blinn, a mistake) compiles its variant once."""
from __future__ import annotations

from app.render.targets import OffscreenTarget
from app.scene.model import Light, MeshSpec, Scene
from app.ui.panels.lights import light_panel
from app.ui.panels.material import material_panel
from app.ui.panels.model import model_panel
from app.ui.files.settings import Settings
from app.ui.state.ui_state import UiState
from app.ui.view.draw import View3D
from ui_support import ScriptedWidgets

SIZE = (96, 72)


def test_emission_global_ambient_and_soft_edge_never_recompile(gl_context):
    view = View3D(gl_context)
    target = OffscreenTarget(gl_context, *SIZE)
    try:
        scene = Scene(mesh=MeshSpec("builtin:icosphere:2"),
                      lights=(Light(type="spot", position=(0.0, 0.0, 3.0), cutoff_deg=20.0, edge_deg=4.0),))
        state = UiState(scene=scene, settings=Settings(show_light=False, screenshot_dir="/tmp"))

        def draw(state):
            view.draw(state, target.framebuffer, (0, 0, *SIZE), SIZE)
            return target.read()

        first = draw(state)
        programs, renderer = view.renderer.programs, view.renderer
        compiled, uploads = programs.compile_count, renderer.upload_count
        pictures = [first]
        for panel, edits in ((material_panel, {"Emission##material.emission": (0.3, 0.1, 0.0)}),
                             (material_panel, {"strength##material.emission": 0.6}),
                             (model_panel, {"Global ambient##lighting.global_ambient": (0.2, 0.2, 0.4)}),
                             (model_panel, {"strength##lighting.global_ambient": 0.8}),
                             (light_panel, {"Soft edge##light0": 12.0}),
                             (light_panel, {"Soft edge##light0": 18.0})):
            edited = panel(state, ScriptedWidgets(edits))
            assert edited.scene != state.scene, edits
            state = edited
            pictures.append(draw(state))
            assert (pictures[-1] != pictures[-2]).any(), f"{edits} changed nothing on screen"
        assert programs.compile_count == compiled, "a slider recompiled a program"
        assert renderer.upload_count == uploads, "a slider re-uploaded the mesh"

        state = model_panel(state, ScriptedWidgets({"Specular": "Blinn (N·H)"}))
        draw(state)
        assert programs.compile_count == compiled + 1       # Blinn is a variant: compiled once
        state = model_panel(state, ScriptedWidgets(clicks={"Match the highlight: α 76.8 to 307.2"}))
        assert state.scene.material.shininess == 307.2
        draw(state)
        assert programs.compile_count == compiled + 1       # α is a uniform
    finally:
        target.release()
        view.release()
