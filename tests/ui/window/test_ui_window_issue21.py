"""Issue 21 in the real window under Xvfb, with real X input (xdotool):
undo and redo, panes that frame the mesh, a new light aimed at the target,
the error map's robust scale, the shader lab's editor, messages without
staging names, Lecture giving back what OpenGL 1.x took, and the smaller
things. Each test saves a picture of the fixed state (keep_shot)."""
from __future__ import annotations

import os
import shutil
from dataclasses import replace
from pathlib import Path

from test_ui_session import User
from ui_support import close_explorer, frames, frames_until, need_xdotool, on_x_screen, open_explorer, window_test, xvfb_display  # noqa: F401,E501


def user_of(config) -> User:
    need_xdotool()
    config.widgets.rects = {}
    frames(config, 2)
    return User(config)


def keep_shot(config, tmp: Path, name: str) -> Path:
    """The window as the X server shows it, as tmp/name; also copied into
    $LIGHTING_EXPLORER_KEEP_SHOTS when set (docs/shots, for the issue's note)."""
    from PIL import Image
    path = tmp / name
    Image.fromarray(on_x_screen(config)).save(path)
    keep = os.environ.get("LIGHTING_EXPLORER_KEEP_SHOTS")
    if keep:
        shutil.copyfile(path, Path(keep) / name)
    return path


def view_centre(config) -> tuple[float, float]:
    x, y, w, h = config.layout.view_rect
    return x + w / 2, y + h / 2


@window_test
def test_ctrl_z_undoes_a_slider_drag_as_one_step(tmp):
    from test_ui_window import bring_into_view
    config = open_explorer()
    user = user_of(config)
    try:
        start = config.state.scene
        label = "strength##light0.diffuse"
        bring_into_view(config, label)
        user.slide(label, 0.2)  # a drag over many frames
        dragged = config.state.scene
        assert dragged.lights[0].diffuse != start.lights[0].diffuse and config.state.unsaved
        assert config.state.history.undo_label == "Diffuse Ld" and len(config.state.history.steps) == 2, \
            [s.label for s in config.state.history.steps]
        user.move(*view_centre(config))
        user.run("key", "2", frames_after=3)  # Gouraud: a second step
        assert config.state.scene.shading == "gouraud" and config.state.history.undo_label == "Shading"
        user.run("key", "ctrl+z", frames_after=3)
        assert config.state.scene == dragged and config.state.status.text == "Undone: Shading"
        user.run("key", "ctrl+z", frames_after=3)
        assert config.state.scene == start and not config.state.unsaved  # back at the saved scene
        assert config.wnd.title == "Lighting Explorer"
        user.run("key", "ctrl+shift+z", frames_after=3)
        assert config.state.scene == dragged
        user.run("key", "ctrl+y", frames_after=3)
        assert config.state.scene.shading == "gouraud" and config.state.history.redo_label is None
        user.run("key", "ctrl+z", frames_after=3)
        config.widgets.rects = {}
        frames(config, 2)
        user.click("Edit")  # the menu names the next undo
        frames(config, 3)
        assert "Undo Diffuse Ld###undo" in config.widgets.rects, sorted(config.widgets.rects)[:40]
        keep_shot(config, tmp, "issue21-undo-edit-menu.png")
        user.click("Undo Diffuse Ld###undo")
        assert config.state.scene == start and config.wnd.title == "Lighting Explorer"

        # A mesh replaced is a step too; undoing it shows the mesh before (its info too).
        teapot = config.state.mesh.triangles
        from app.ui.state.actions import apply_mesh_change
        sphere = config.state.with_(scene=config.state.scene.with_(
            mesh=replace(config.state.scene.mesh, source="builtin:icosphere:2")))
        config.state = apply_mesh_change(config.state, sphere, config.host)  # as a panel's change goes
        frames(config, 2)
        frames_until(config, lambda: config.state.loading is None and not config.host.loading)
        frames(config, 2)
        assert config.state.mesh.triangles == 320 and config.state.history.undo_label == "Mesh"
        user.move(*view_centre(config))
        user.run("key", "ctrl+z", frames_after=4)
        assert config.state.scene.mesh == start.mesh and config.state.mesh.triangles == teapot
    finally:
        close_explorer(config)


def projected_extent(scene, mesh, size) -> float:
    """The largest |x| or |y| of the mesh's vertices in normalised device
    coordinates (float64, the pane's own projection): inside the pane <= 1."""
    import numpy as np

    from app.render.frame import FrameMatrices
    matrices = FrameMatrices.of(scene, mesh, *size)
    points = np.c_[mesh.positions, np.ones(len(mesh.positions))] @ (matrices.projection @ matrices.model_view).T
    assert (points[:, 3] > 0).all(), "a vertex behind the eye"
    return float(np.abs(points[:, :2] / points[:, 3:4]).max())


def drawn_columns(screen, pane, background):
    import numpy as np
    left, bottom, width, height = pane.viewport
    top = screen.shape[0] - bottom - height
    picture = screen[top:top + height, left:left + width].astype(int)
    mesh = np.abs(picture - background).max(axis=2) > 3
    return np.flatnonzero(mesh.any(axis=0)), np.flatnonzero(mesh.any(axis=1)), width, height


@window_test
def test_every_pane_of_every_layout_frames_the_whole_mesh(tmp):
    import numpy as np

    from app.ui.analysis.contrast import MISTAKE, OPTION, pair_of
    from app.ui.analysis.draw import pane_scene
    from app.ui.view.panes import view_panes
    from ui_support import screen_after_frame
    config = open_explorer()
    user = user_of(config)
    try:
        config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))
        frames(config, 2)
        mesh = config.view.renderer.prepared_mesh(config.state.scene.mesh)
        view_size = tuple(config.layout.viewport()[2:])
        layouts = {"single": {"view_mode": "single"}, "shading modes": {"view_mode": "compare"},
                   "correct | mistake": {"view_mode": "compare", "contrast": MISTAKE},
                   "lecture | option": {"view_mode": "compare", "contrast": OPTION},
                   "error": {"view_mode": "error"}, "wipe": {"view_mode": "compare", "compare_layout": "wipe"}}
        background = np.round(np.asarray(config.state.scene.background) * 255)
        for name, choice in layouts.items():
            analysis = config.state.analysis.with_(**choice)
            pair = pair_of(config.state.scene, analysis)
            for pane in view_panes(config.layout, analysis):
                scene = config.state.scene if pane.side is None else pair[pane.side][1]
                extent = projected_extent(pane_scene(scene, pane, view_size), mesh, pane.size)
                assert extent < 0.98, f"{name}: the mesh reaches {extent:.3f} of the pane's half-width"
        user.move(*view_centre(config))
        for name, contrast in (("mistake", MISTAKE), ("option", OPTION)):
            config.state = config.state.with_(analysis=config.state.analysis.with_(view_mode="compare",
                                                                                   contrast=contrast))
            frames(config, 3)
            screen = screen_after_frame(config)
            panes = view_panes(config.layout, config.state.analysis)
            assert len(panes) == 2
            for pane in panes:
                columns, rows, width, height = drawn_columns(screen, pane, background)
                assert len(columns) > width / 3, f"{name}: the pane shows little of the mesh"
                assert columns[0] > 2 and columns[-1] < width - 3, \
                    f"{name}: the mesh is cut at the pane's side (columns {columns[0]}..{columns[-1]} of {width})"
                assert rows[0] > 2 and rows[-1] < height - 3, f"{name}: the mesh is cut at the top or bottom"
            keep_shot(config, tmp, f"issue21-two-pane-{name}.png")
    finally:
        close_explorer(config)


@window_test
def test_add_light_aims_at_the_target(tmp):
    import numpy as np

    from app.scene.model import Light
    from ui_support import screen_after_frame
    config = open_explorer()
    user = user_of(config)
    try:
        from test_ui_window import bring_into_view
        spot = Light(type="spot", position=(2.0, 2.0, 2.0), direction=(-1.0, -1.0, -1.0), cutoff_deg=30.0)
        scene = config.state.scene.with_(lights=(spot,))
        config.state = config.state.with_(scene=scene, settings=replace(config.state.settings, show_light=False))
        frames(config, 2)
        bring_into_view(config, "Add light")
        user.click("Add light")
        lights = config.state.scene.lights
        assert len(lights) == 2 and config.state.selected_light == 1
        new = lights[1]
        eye, target = np.asarray(scene.camera.eye), np.asarray(scene.camera.target)
        to_target = target - np.asarray(new.position)
        assert np.allclose(new.direction, to_target / np.linalg.norm(to_target), atol=1e-4), new
        assert np.asarray(new.position) @ (eye - target) > 0, "the new light is behind the mesh"
        assert new.position == (-2.0, 2.0, 2.0)  # light 1 mirrored across the view's vertical plane
        angle = np.degrees(np.arccos(np.clip(np.dot(new.direction, to_target) / np.linalg.norm(new.direction)
                                             / np.linalg.norm(to_target), -1, 1)))
        assert angle < 1e-2 < new.cutoff_deg
        keep_shot(config, tmp, "issue21-add-light.png")
        # The new light alone, no ambient: its cone lights the mesh.
        alone = config.state.scene.with_(lights=(replace(new, ambient=(0.0, 0.0, 0.0)),))
        config.state = config.state.with_(scene=alone, selected_light=0)
        screen = screen_after_frame(config, before_ui=True).astype(int)
        x, y, w, h = config.layout.viewport()
        view = screen[screen.shape[0] - y - h:screen.shape[0] - y, x:x + w]
        background = np.round(np.asarray(alone.background) * 255)
        lit = (view - background).max(axis=2) > 40
        assert lit.mean() > 0.05, f"the new light lights {lit.mean():.3f} of the view"
    finally:
        close_explorer(config)


@window_test
def test_error_map_auto_scale_is_99th_percentile(tmp):
    import numpy as np

    from app.accuracy.heat_map import UNCOVERED
    from ui_support import frames_until, screen_after_frame
    config = open_explorer()
    user = user_of(config)
    try:
        config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))
        user.move(*view_centre(config))
        user.run("key", "2", frames_after=2)  # Gouraud
        user.run("key", "v", frames_after=2)
        user.run("key", "v", frames_after=2)
        user.run("key", "v", frames_after=2)   # single -> compare -> terms -> error
        assert config.state.analysis.view_mode == "error" and config.state.analysis.error_scale == "auto"
        frames_until(config, lambda: config.state.analysis.error is not None)
        frames(config, 3)
        stats = config.state.analysis.error
        assert stats.p99_level < stats.max_level, stats  # a few pixels far off: the max is an outlier

        def map_brightness():
            screen = screen_after_frame(config, before_ui=True).astype(int)
            x, y, w, h = config.layout.viewport()
            view = screen[screen.shape[0] - y - h:screen.shape[0] - y, x:x + w]
            covered = np.abs(view - np.array(UNCOVERED)).max(axis=2) > 2
            return view[covered].mean()
        auto = map_brightness()
        config.state = config.state.with_(analysis=config.state.analysis.with_(error_scale="max"))
        frames(config, 2)
        by_max = map_brightness()
        assert auto > 1.5 * by_max, f"auto {auto:.1f} is no brighter than max {by_max:.1f}"
        config.state = config.state.with_(analysis=config.state.analysis.with_(error_scale="auto"))
        frames(config, 3)
        keep_shot(config, tmp, "issue21-error-auto-scale.png")
    finally:
        close_explorer(config)


@window_test
def test_save_error_names_the_path_not_a_staging_file(tmp):
    from app.ui.state.ui_state import SCREENSHOT
    (tmp / "sweep.png").mkdir()  # a folder named like a picture (a sweep saved into it): "missing" is not in it
    config = open_explorer()
    user = user_of(config)
    try:
        recent = (str(tmp / "earlier.json"),)  # the chooser opens in tmp
        config.state = config.state.with_(settings=replace(config.state.settings, recent=recent))
        user.move(*view_centre(config))
        user.run("key", "ctrl+s", frames_after=4)
        assert config.state.dialog is not None and config.state.dialog.folder == str(tmp)
        typed = "sweep.png/missing/scene.json"
        user.click("File name or path")
        user.run("key", "ctrl+a")  # over the name offered
        user.run("type", "--delay", "20", typed, frames_after=3 * len(typed) + 5)
        user.run("key", "Return", frames_after=5)
        message = config.state.status
        assert message.error and ".tmp" not in message.text, message
        assert message.text.startswith(str(tmp / "sweep.png" / "missing" / "scene.json") + ":"), message
        keep_shot(config, tmp, "issue21-message-names-the-path.png")
        shot = tmp / "sweep.png" / "missing" / "out.png"
        config.state = config.state.ask(SCREENSHOT, str(shot))
        frames(config, 4)
        message = config.state.status
        assert message.error and ".tmp" not in message.text and str(shot) in message.text, message
        assert all(".tmp" not in m.text for m in config.state.messages)
        assert list((tmp / "sweep.png").iterdir()) == []  # nothing half-written left behind
    finally:
        close_explorer(config)


@window_test
def test_lecture_after_opengl1_gives_back_la(tmp):
    from app.scene.model import Light
    from test_ui_window import bring_into_view
    config = open_explorer()
    user = user_of(config)
    try:
        lights = (Light(ambient=(0.2, 0.2, 0.2)), Light(position=(-2.0, 2.0, 2.0), ambient=(0.05, 0.1, 0.3)))
        config.state = config.state.with_(scene=config.state.scene.with_(lights=lights))
        frames(config, 2)
        bring_into_view(config, "OpenGL 1.x")
        user.click("OpenGL 1.x")
        assert [l.ambient for l in config.state.scene.lights] == [(0.0, 0.0, 0.0)] * 2
        assert "set to 0" in config.state.status.text and "Lecture gives them back" in config.state.status.text
        user.click("Lecture")
        assert [l.ambient for l in config.state.scene.lights] == [l.ambient for l in lights]
        assert config.state.status.text.endswith("lights[0] (0.2, 0.2, 0.2), lights[1] (0.05, 0.1, 0.3).")
        assert config.state.scene.lighting.specular == "phong"
        user.move(*view_centre(config))  # the button's tooltip would cover the status line
        frames(config, 3)
        keep_shot(config, tmp, "issue21-lecture-gives-back-la.png")
    finally:
        close_explorer(config)


@window_test
def test_lab_text_is_as_typed_and_a_view_click_takes_keys(tmp):
    from imgui_bundle.imgui_color_text_edit import TextEditor
    from ui_support import x_click
    config = open_explorer(size=(1400, 900))
    user = user_of(config)
    try:
        config.state = config.state.with_(lab=config.state.lab.with_(show=True),
                                          settings=replace(config.state.settings, show_light=False))
        frames(config, 3)
        editor = config.code_tools.lab_window.editor
        x_click(config, config.code_tools.lab_window.editor_rect)
        editor.set_cursor(TextEditor.DocPos(0, 0))  # the start of the text: what follows is one line
        frames(config, 2)
        first = editor.get_line_text(0)
        user.run("type", "--delay", "60", "for(;;){}", frames_after=30)
        user.run("key", "Return", frames_after=4)
        assert editor.get_line_text(0) == "for(;;){}", repr(editor.get_line_text(0))
        assert editor.get_line_text(1) == first, (editor.get_line_text(1), first)
        typed = editor.get_text()

        # A click in the 3D view takes the keys from the editor: "3" is Phong, not a character.
        config.state = config.state.with_(scene=config.state.scene.with_(shading="flat"))
        x, y, w, h = config.layout.view_rect
        x_click(config, (x + 40, y + h - 60, x + 40, y + h - 60))
        user.run("key", "3", frames_after=4)
        assert editor.get_text() == typed, "the key went into the shader"
        assert config.state.scene.shading == "phong"
        keep_shot(config, tmp, "issue21-lab-typed-over.png")
        # A click back in the editor gives it the keys again.
        x_click(config, config.code_tools.lab_window.editor_rect)
        user.run("key", "End", frames_after=2)
        user.run("type", "--delay", "60", "x", frames_after=6)
        assert editor.get_text() != typed and config.state.scene.shading == "phong"
        typed = editor.get_text()
        # With the pointer moved over the view (no click), a key is the view's too.
        user.move(x + 40, y + h - 60)
        user.run("key", "2", frames_after=4)
        assert editor.get_text() == typed and config.state.scene.shading == "gouraud"

        # A stray #else would end mesh.glsl's own #if: told at the editor's line, not line 617.
        import time

        from app.ui.state.lab import DEBOUNCE_S, exact_lighting, replaced
        config.state = config.state.with_(lab=replaced(config.state.lab, "#else\n" + exact_lighting()))
        frames(config, 2)
        time.sleep(DEBOUNCE_S + 0.05)
        frames(config, 4)
        assert [(m.line, m.text) for m in config.state.lab.messages] == \
            [(1, "#else without an #if before it in your function")], config.state.lab.messages
        assert editor.get_line_text(0) == "#else"
    finally:
        close_explorer(config)


@window_test
def test_unsaved_question_save_button_saves_then_quits(tmp):
    import json

    from app.scene.io import save_scene
    path = tmp / "scene.json"
    config = open_explorer()
    save_scene(config.state.scene, path)
    close_explorer(config)
    config = open_explorer(str(path))
    user = user_of(config)
    try:
        user.move(*view_centre(config))
        user.run("key", "1", frames_after=3)  # flat: unsaved
        assert config.state.unsaved
        user.run("key", "ctrl+q", frames_after=5)
        assert config.state.confirm is not None and config.state.confirm.title == "Unsaved changes"
        config.widgets.rects = {}
        frames(config, 2)
        assert "Save##confirm" in config.widgets.rects
        keep_shot(config, tmp, "issue21-unsaved-save-button.png")
        user.click("Save##confirm")
        frames(config, 3)
        # The file was opened, not yet saved to: replacing it is asked first, then saved, then quit.
        assert config.state.confirm is not None and config.state.confirm.title == "Replace file?"
        config.widgets.rects = {}
        frames(config, 2)
        user.click("Replace")
        frames(config, 3)
        assert json.loads(path.read_text())["shading"] == "flat"
        assert config.wnd.is_closing and not config.state.unsaved
    finally:
        close_explorer(config)


def grab_and_text_columns(screen, rect):
    """Columns (window units) of the slider's grab (its colour) and of its value text (near-white) inside its frame."""
    import numpy as np

    from app.ui.window.style import COLOURS
    x0, y0, x1, y1 = (round(v) for v in rect)
    frame = screen[y0 + 3:y1 - 3, x0 + 3:x1 - 3].astype(int)
    grab_rgb = np.round(np.asarray(COLOURS["slider_grab"][:3]) * 255)
    grab = (np.abs(frame - grab_rgb).max(axis=2) <= 6).any(axis=0)
    text = (frame.min(axis=2) > 200).any(axis=0)
    return np.flatnonzero(grab), np.flatnonzero(text)


@window_test
def test_a_slider_s_grab_never_sits_on_its_value_text(tmp):
    from test_ui_window import bring_into_view
    from ui_support import screen_after_frame
    config = open_explorer()
    user = user_of(config)
    try:
        label = "strength##light0.diffuse"
        for strength in (5.0, 4.7, 5.3, 0.0, 10.0):  # mid-track: where ImGui's centred text meets the grab
            light = replace(config.state.scene.lights[0], diffuse=(strength,) * 3)
            config.state = config.state.with_(scene=config.state.scene.with_(lights=(light,)))
            frames(config, 2)
            rect = bring_into_view(config, label)
            grab, text = grab_and_text_columns(screen_after_frame(config), rect)
            assert len(grab) >= 6 and len(text) >= 10, (strength, len(grab), len(text))
            assert not set(grab) & set(text), f"at {strength} the grab covers columns {sorted(set(grab) & set(text))}"
        user.move(*view_centre(config))
        light = replace(config.state.scene.lights[0], diffuse=(5.0,) * 3)
        config.state = config.state.with_(scene=config.state.scene.with_(lights=(light,)))
        frames(config, 3)
        keep_shot(config, tmp, "issue21-slider-text-clear.png")
    finally:
        close_explorer(config)


@window_test
def test_unchecked_checkbox_edge_has_text_contrast(tmp):
    from app.ui.window.style import CONTRASTS, contrast_ratio
    from ui_support import screen_after_frame
    assert ("border", "window_bg", 4.5) in CONTRASTS and ("border", "frame_bg", 4.5) in CONTRASTS
    config = open_explorer()
    user_of(config)
    try:
        config.state = config.state.with_(scene=config.state.scene.with_(two_sided=False))
        frames(config, 2)
        screen = screen_after_frame(config).astype(float) / 255.0
        x0, y0, x1, y1 = (round(v) for v in config.widgets.rects["Two-sided lighting"])
        middle = (y0 + y1) // 2
        edge = screen[middle - 3:middle + 3, x0].mean(axis=0)
        panel, fill = screen[middle, x0 - 3], screen[middle, x0 + 5]
        for what, behind in (("the panel", panel), ("the box's fill", fill)):
            ratio = contrast_ratio(edge, behind)
            assert ratio >= 4.5, f"the unchecked box's edge is {ratio:.2f}:1 against {what}"
        keep_shot(config, tmp, "issue21-unchecked-checkbox.png")
    finally:
        close_explorer(config)


@window_test
def test_light_drags_write_typed_decimals(tmp):
    import json

    import numpy as np

    from app.model.transforms import projection_matrix, view_matrix
    from app.ui.state.ui_state import SAVE_SCENE
    from world_support import screen_point
    config = open_explorer()
    user = user_of(config)
    try:
        camera = config.state.scene.camera
        halfway = np.add(camera.target, 0.5 * np.subtract(camera.eye, camera.target))
        light = replace(config.state.scene.lights[0], position=tuple(halfway + (0.15, 0.1, 0.0)))
        config.state = config.state.with_(world=config.state.world.with_(gizmo_in_view=True),
                                          scene=config.state.scene.with_(lights=(light,)))
        frames(config, 3)
        scene = config.state.scene
        _, _, vw, vh = config.layout.viewport()
        view, projection = view_matrix(scene.camera), projection_matrix(scene.camera, vw, vh)
        origin = screen_point(light.position, view, projection, config.layout.view_rect)
        ahead = screen_point(np.add(light.position, (0.05, 0.0, 0.0)), view, projection, config.layout.view_rect)
        along = (ahead - origin) / np.linalg.norm(ahead - origin)
        start = origin + along * 0.6 * 0.1 * config.layout.view_rect[3]  # on the +x arrow
        user.drag(tuple(start), tuple(start + along * 47), steps=5)
        frames(config, 3)
        moved = config.state.scene.lights[0]
        assert moved.position != light.position, "the gizmo did not move the light"
        for c in (*moved.position, *moved.direction):
            assert c == round(c, 3), f"{c!r} carries more decimals than a typed value"
        x, y, w, h = config.layout.view_rect
        away = (x + 20, y + h - 20)
        user.move(*away)
        user.run("keydown", "ctrl")
        user.drag(away, (away[0] + 37, away[1] - 13), steps=4)
        user.run("keyup", "ctrl")
        turned = config.state.scene.lights[0]
        assert turned.position != moved.position, "Ctrl+drag did not move the light"
        frames(config, 2)
        keep_shot(config, tmp, "issue21-gizmo-rounded.png")
        config.state = config.state.ask(SAVE_SCENE, str(tmp / "saved.json"))
        frames(config, 2)
        saved = json.loads((tmp / "saved.json").read_text())["lights"][0]
        for c in (*saved["position"], *saved.get("direction", ())):
            assert c == round(c, 3), f"the scene file holds {c!r}"
    finally:
        close_explorer(config)


@window_test
def test_a_burst_of_typing_is_applied_in_the_next_frame(tmp):
    from imgui_bundle.imgui_color_text_edit import TextEditor
    from ui_support import x_click
    config = open_explorer(size=(1400, 900))
    user = user_of(config)
    try:
        config.state = config.state.with_(lab=config.state.lab.with_(show=True))
        frames(config, 3)
        editor = config.code_tools.lab_window.editor
        x_click(config, config.code_tools.lab_window.editor_rect)
        editor.set_cursor(TextEditor.DocPos(0, 0))
        frames(config, 2)
        burst = "float burst_of_keys;"
        user.run("type", "--delay", "1", burst, frames_after=0)
        import time
        time.sleep(0.3)  # every key is in the X server's queue before the frames run
        frames(config, 2)  # one takes the events in (pyglet), the next applies them all
        assert editor.get_line_text(0).startswith(burst), repr(editor.get_line_text(0))
        keep_shot(config, tmp, "issue21-burst-of-keys.png")
    finally:
        close_explorer(config)
