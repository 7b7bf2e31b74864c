"""The window as a user meets it (issue 11), each behaviour in the real
window under Xvfb with real X input from xdotool where the input is the
point: Escape cancels and never quits, quitting asks while there are unsaved
changes, windows stay inside the main window, the mesh never silently
vanishes, status messages stay whole, the file chooser takes Enter and
folders, compare panes frame the mesh, controls have contrast, the light
list at its limit, and the smaller things."""
from __future__ import annotations

from dataclasses import replace

from test_ui_session import User
from ui_support import close_explorer, frames, frames_until, open_explorer, window_test, xvfb_display  # noqa: F401


def user_of(config) -> User:
    config.widgets.rects = {}
    frames(config, 2)
    return User(config)


@window_test
def test_escape_cancels_and_quit_asks(tmp):
    """Escape cancels and quitting asks while changes are unsaved."""
    from app.scene.io import save_scene

    config = open_explorer()
    user = user_of(config)
    try:
        x, y, w, h = config.layout.view_rect
        centre = (x + w / 2, y + h / 2)
        user.move(*centre)
        user.run("key", "Escape")
        assert not config.wnd.is_closing, "Escape over the 3D view quit the window"
        user.run("key", "ctrl+o", frames_after=4)
        assert config.state.dialog is not None
        user.click("File name or path")
        user.run("type", "--delay", "20", "abc", frames_after=12)
        user.run("key", "Escape", frames_after=3)  # cancels the edit, not the window
        assert not config.wnd.is_closing and config.state.dialog is not None
        user.run("key", "Escape", frames_after=3)  # and then the dialog
        assert config.state.dialog is None and not config.wnd.is_closing

        assert config.wnd.title == "Lighting Explorer" and not config.state.unsaved
        user.move(*centre)
        user.run("key", "1")
        assert config.state.scene.shading == "flat" and config.wnd.title == "*Lighting Explorer"

        save_scene(config.state.scene.with_(shading="gouraud"), tmp / "other.json")
        config.state = config.state.ask("open", str(tmp / "other.json"))
        frames(config, 4)
        assert config.state.confirm is not None and config.state.scene.shading == "flat"
        user.run("key", "Escape", frames_after=3)
        assert config.state.confirm is None and config.state.scene.shading == "flat"

        user.run("key", "ctrl+q", frames_after=4)
        assert config.state.confirm is not None and config.state.confirm.title == "Unsaved changes"
        assert not config.wnd.is_closing
        user.run("key", "Escape", frames_after=3)
        assert config.state.confirm is None and not config.wnd.is_closing

        config.wnd._window.dispatch_event("on_close")  # what pyglet does for the close button
        frames(config, 4)
        assert config.state.confirm is not None and not config.wnd.is_closing
        user.click("Quit without saving")
        assert config.wnd.is_closing
    finally:
        close_explorer(config)

    config = open_explorer()  # unchanged since it opened: Ctrl+Q quits at once
    user = user_of(config)
    try:
        user.move(*centre)
        user.run("key", "ctrl+q", frames_after=3)
        assert config.wnd.is_closing and config.state.confirm is None
    finally:
        close_explorer(config)


def window_rect(title: str) -> tuple[float, float, float, float]:
    """Where ImGui drew the window `title` in the last frame (window units)."""
    from imgui_bundle import imgui
    found = imgui.internal.find_window_by_name(title)
    assert found is not None and found.was_active, f"no window {title!r} drawn"
    return found.pos.x, found.pos.y, found.size.x, found.size.y


def inside(rect, area) -> bool:
    (x, y, w, h), (ax, ay, aw, ah) = rect, area
    return ax - 0.5 <= x and ay - 0.5 <= y and x + w <= ax + aw + 0.5 and y + h <= ay + ah + 0.5


def resize(config, size) -> None:
    config.wnd.size = size
    frames(config, 4)
    assert config.wnd.size == size


@window_test
def test_column_resizable_and_remembered(tmp):
    """Windows stay inside and the column is resizable and remembered."""
    config = open_explorer()
    user = user_of(config)
    try:
        config.state = config.state.with_(analysis=config.state.analysis.with_(show_window=True))
        frames(config, 3)
        for size in ((800, 600), (1600, 1000), (1280, 720)):  # docked: beside the view, at the window's right edge
            resize(config, size)
            x, y, w, h = window_rect("Analysis")
            vx, vy, vw, vh = config.layout.view_rect
            dx, dy, dw, dh = config.layout.dock_rect
            assert inside((x, y, w, h), config.layout.dock_rect), (size, (x, y, w, h))
            assert x >= vx + vw - 0.5, f"at {size} the docked Analysis window covers the view"
            assert abs((x + w) - (dx + dw)) < 1, f"at {size} the Analysis window left the window's right edge"

        x, y, w, h = window_rect("Analysis")
        user.drag((x + 60, y + 8), (x - 300, y + 80))  # by its title bar: now it floats
        moved = window_rect("Analysis")
        assert moved[0] < x - 200
        resize(config, (800, 600))
        assert inside(window_rect("Analysis"), config.layout.float_area), "a floating window left the screen"
        config.state = config.state.with_(show_help=True)
        resize(config, (500, 400))
        assert inside(window_rect("Help"), config.layout.float_area), "the Help window is bigger than the screen"
        assert inside(window_rect("Analysis"), config.layout.float_area)
        _, _, view_width, _ = config.layout.view_rect
        assert view_width >= 0.4 * 500, f"at 500x400 the 3D view is only {view_width} px wide"

        config.state = config.state.with_(show_help=False, analysis=config.state.analysis.with_(show_window=False))
        resize(config, (1100, 750))
        edge_x, edge_y, _, edge_h = config.layout.splitter_rect
        user.drag((edge_x + 3, edge_y + edge_h / 2), (edge_x + 103, edge_y + edge_h / 2))
        assert abs(config.layout.view_rect[0] - (edge_x + 106)) <= 2, "dragging the column's edge did not widen it"
        wide = config.state.settings.side_width
        config.wnd.position = (150, 90)
        frames(config, 2)
    finally:
        close_explorer(config)
    config = open_explorer(size=None)
    try:
        assert config.wnd.size == (1100, 750) and config.wnd.position == (150, 90)
        assert config.state.settings.side_width == wide and config.layout.column_width == wide
    finally:
        close_explorer(config)


def cube_obj(path, size: float, offset=(0.0, 0.0, 0.0)):
    corners = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    quads = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
    lines = [f"v {x * size + offset[0]!r} {y * size + offset[1]!r} {z * size + offset[2]!r}" for x, y, z in corners]
    path.write_text("\n".join(lines + ["f " + " ".join(map(str, q)) for q in quads]) + "\n")
    return str(path)


def mesh_cover(config) -> float:
    """The share of the 3D view's pixels that are not background (markers off)."""
    import numpy as np
    from test_ui_window import view_region
    from ui_support import screen_after_frame
    view = view_region(config, screen_after_frame(config)).astype(int)
    background = np.round(np.asarray(config.state.scene.background) * 255)
    return float((np.abs(view - background).max(axis=2) > 3).mean())


@window_test
def test_frame_and_normalise_show_the_mesh(tmp):
    """Frame and normalise always bring a finite mesh into view."""
    from app.scene.io import save_scene
    from app.scene.model import MeshSpec, Scene
    from app.ui.panels.mesh import mesh_panel
    from ui_support import ScriptedWidgets

    meshes = {"huge": cube_obj(tmp / "huge.obj", 1e20), "utm": cube_obj(tmp / "utm.obj", 50.0, (5e5, 4.65e6, 200.0)),
              "far_off": cube_obj(tmp / "far_off.obj", 3e19, (1e20, 0.0, 0.0))}
    for name, source in meshes.items():
        save_scene(Scene(mesh=MeshSpec(source=source, normalize=False)), tmp / f"{name}.json")
        config = open_explorer(str(tmp / f"{name}.json"))
        user = user_of(config)
        try:
            config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))
            assert mesh_cover(config) == 0.0, f"{name}: the default camera sees it: the test proves nothing"
            x, y, w, h = config.layout.view_rect
            user.move(x + w / 2, y + h / 2)
            user.run("key", "f", frames_after=3)
            assert mesh_cover(config) > 0.05, f"{name}: F did not bring the mesh into view"
            assert not config.state.status.error, config.state.status
            config.state = config.state.with_(scene=config.state.scene.with_(camera=Scene().camera))
            frames(config, 2)
            assert mesh_cover(config) == 0.0
            config.state = mesh_panel(config.state, ScriptedWidgets({"Normalise (centre, radius 1)": True}))
            frames(config, 3)
            assert config.state.scene.mesh.normalize and mesh_cover(config) > 0.05, \
                f"{name}: ticking Normalise left the view empty"
            config.state = mesh_panel(config.state, ScriptedWidgets({"Normalise (centre, radius 1)": False}))
            frames(config, 3)
            assert not config.state.scene.mesh.normalize and mesh_cover(config) > 0.05, \
                f"{name}: unticking Normalise left the view empty"
        finally:
            close_explorer(config)

    save_scene(Scene(mesh=MeshSpec(source=cube_obj(tmp / "speck.obj", 1.0, (1e20, 0.0, 0.0)), normalize=False)),
               tmp / "speck.json")
    config = open_explorer(str(tmp / "speck.json"))
    try:  # a 1-unit cube 1e20 from the origin: float32 cannot place it; the window says so
        config.state = config.state.ask("frame_mesh")
        frames(config, 2)
        status = config.state.status
        assert status.error and "float32" in status.text and "Normalise" in status.text, status
    finally:
        close_explorer(config)


def test_fit_text_keeps_both_ends_and_cuts_only_when_needed():
    from app.ui.panels.messages import fit_text
    measure = lambda text: 7.0 * len(text)  # noqa: E731
    path = "Saved /home/someone/projects/lighting/scenes/myscene.json"
    assert fit_text(path, 7.0 * len(path), measure) == path
    cut = fit_text(path, 7.0 * 30, measure)
    assert len(cut) == 30 and cut.endswith("myscene.json") and cut.startswith("Saved") and "…" in cut


@window_test
def test_status_messages_stay_whole(tmp):
    """Status messages stay whole on hover and in the messages window."""
    folder = tmp / "config" / "lighting-explorer"
    folder.mkdir(parents=True)
    (folder / "session.json").write_text("{\n  \"shading\": \"phong\",,\n}")
    config = open_explorer(size=(800, 600))
    user = user_of(config)
    drawn = []
    original = config.widgets.line
    config.widgets.line = lambda text, error=False, dim=False: (drawn.append(text), original(text, error, dim))
    try:
        notice = config.state.status.text
        assert config.state.status.error and "line 2" in notice and notice.endswith(notice.rstrip()), notice
        long = "Saved " + str(tmp / "a folder with a long name" / "another one, longer still" / "myscene.json")
        config.state = config.state.report(long)
        frames(config, 2)
        shown = drawn[-1]
        assert shown != long and shown.endswith("myscene.json") and "…" in shown, shown
        x, y, w, h = config.layout.status_rect
        user.move(w - 40, y + h / 2)
        frames(config, 3)
        from imgui_bundle import imgui
        tooltip = imgui.internal.find_window_by_name("##Tooltip_00")
        assert tooltip is not None and tooltip.was_active, "no tooltip with the whole message"
        assert inside(window_rect("##Tooltip_00"), (0, 0, 800, 600))
        user.run("click", "1", frames_after=4)
        assert config.state.show_messages
        assert [m.text for m in config.state.messages] == [notice, long]
        assert inside(window_rect("Messages"), config.layout.float_area)
    finally:
        close_explorer(config)


def test_every_control_colour_stands_out_from_what_is_behind_it():
    from imgui_bundle import imgui

    from app.ui.window.style import CONTRASTS, apply_style, contrast_ratio
    context = imgui.create_context()
    try:
        apply_style()
        style = imgui.get_style()
        colour = lambda name: style.color_(getattr(imgui.Col_, name))  # noqa: E731
        for name, behind, least in CONTRASTS:
            fg, bg = colour(name), colour(behind)
            assert fg.w == 1.0 and bg.w == 1.0, f"{name} or {behind} is translucent: its contrast would vary"
            ratio = contrast_ratio((fg.x, fg.y, fg.z), (bg.x, bg.y, bg.z))
            assert ratio >= least, f"{name} on {behind}: {ratio:.2f}:1, below {least}:1"
        assert style.frame_border_size >= 1.0, "controls have no outline"
    finally:
        imgui.destroy_context(context)


@window_test
def test_widget_edges_visible(tmp):
    """An unchecked checkbox and a slider track show their edges on screen."""
    import numpy as np

    from app.ui.window.style import contrast_ratio
    from ui_support import screen_after_frame
    config = open_explorer()
    user_of(config)
    try:
        config.state = config.state.with_(scene=config.state.scene.with_(two_sided=False))
        frames(config, 2)
        screen = screen_after_frame(config).astype(float) / 255.0
        for label in ("Two-sided lighting", "Shininess α"):
            x0, y0, x1, y1 = (round(v) for v in config.widgets.rects[label])
            middle = (y0 + y1) // 2
            edge = screen[middle - 3:middle + 3, x0].mean(axis=0)
            outside = screen[middle, x0 - 3]
            ratio = contrast_ratio(edge, outside)
            assert ratio >= 3.0, f"{label}: its edge is {ratio:.2f}:1 against the panel"
            assert np.abs(outside - np.array([0.11, 0.11, 0.12])).max() < 2 / 255, "not sampling the panel"
    finally:
        close_explorer(config)


@window_test
def test_file_chooser_enter_and_typed_folder(tmp):
    """The file chooser takes enter and goes into a typed folder."""
    folder = tmp / "meshes"
    folder.mkdir()
    cube_obj(folder / "cube.obj", 1.0)
    config = open_explorer()
    user = user_of(config)
    try:
        recent = (str(tmp / "earlier.json"),)  # the chooser opens in the last file's folder: tmp
        config.state = config.state.with_(settings=replace(config.state.settings, recent=recent))
        x, y, w, h = config.layout.view_rect
        user.move(x + w / 2, y + h / 2)
        user.run("key", "ctrl+o", frames_after=4)
        assert config.state.dialog.folder == str(tmp)
        user.click("File name or path")
        user.run("type", "--delay", "20", "meshes", frames_after=3 * len("meshes") + 5)
        user.click("Open")
        dialog = config.state.dialog
        assert dialog is not None and dialog.folder == str(folder) and dialog.name == "", \
            f"Open on a typed folder should enter it: {config.state.status}"
        assert [e.name for e in dialog.entries] == ["cube.obj"]
        user.click("File name or path")
        user.run("type", "--delay", "20", "cube.obj", frames_after=3 * len("cube.obj") + 5)
        user.run("key", "Return", frames_after=4)
        assert config.state.dialog is None and config.state.scene.mesh.source == str(folder / "cube.obj"), \
            config.state.status
        assert config.state.mesh.triangles == 12
    finally:
        close_explorer(config)


def double_click(user: User, label: str) -> None:
    """A real X double click (xdotool) at the middle of a widget, then the
    frames ImGui needs to see its four button events one by one."""
    x0, y0, x1, y1 = user.config.widgets.rects[label]
    user.move((x0 + x1) / 2, (y0 + y1) / 2)
    user.run("click", "--repeat", "2", "--delay", "60", "1", frames_after=8)


@window_test
def test_a_double_click_enters_a_folder_once_and_opens_a_file(tmp):
    outer = tmp / "outer"
    (outer / "inner").mkdir(parents=True)
    (outer / "files").mkdir()
    cube_obj(outer / "files" / "a.obj", 1.0)
    (outer / "files" / "empty.obj").write_text("")
    config = open_explorer()
    # A slow software-GL frame must not split the double click into two clicks.
    config.gui.io.mouse_double_click_time = 1.0
    config.gui.io.mouse_single_click_delay = 1.5  # ImGui wants it longer than the double click
    user = user_of(config)
    try:
        recent = (str(outer / "inner" / "earlier.json"),)  # the chooser opens in outer/inner
        config.state = config.state.with_(settings=replace(config.state.settings, recent=recent))
        x, y, w, h = config.layout.view_rect
        user.move(x + w / 2, y + h / 2)
        user.run("key", "ctrl+o", frames_after=4)
        assert config.state.dialog.folder == str(outer / "inner")
        double_click(user, "../")
        assert config.state.dialog.folder == str(outer), "a double click on ../ went up more than once"
        double_click(user, "files/##entry")  # the second row; in files/ a.obj is there
        dialog = config.state.dialog
        assert dialog.folder == str(outer / "files"), "a double click on files/ did not enter it once"
        assert dialog.name == "", f"the double click's second click picked {dialog.name!r} in the new listing"
        double_click(user, "a.obj##entry")
        assert config.state.dialog is None, "a double click on a file did not open it"
        frames_until(config, lambda: config.state.loading is None and not config.host.loading)
        assert config.state.scene.mesh.source == str(outer / "files" / "a.obj"), config.state.status
        assert config.state.mesh.triangles == 12
    finally:
        close_explorer(config)


def label_in_view(config, label: str) -> str:
    """`label`, once the panel column is scrolled to show it (for User.click)."""
    from test_ui_window import bring_into_view
    bring_into_view(config, label)
    return label


def overlaps(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


@window_test
def test_eight_lights_and_new_spot_aim(tmp):
    """Eight lights a new spot aims and its cone stays near the mesh."""
    import numpy as np

    from app.model.transforms import view_matrix
    from app.render.overlay import CONE_LENGTH, light_shapes
    from app.scene.model import MAX_LIGHTS
    from app.ui.panels.lights import light_panel
    from app.ui.view.draw import mesh_radius
    from app.render.frame import FrameMatrices
    from ui_support import ScriptedWidgets
    config = open_explorer()
    user_of(config)
    try:
        while len(config.state.scene.lights) < MAX_LIGHTS:
            config.state = light_panel(config.state, ScriptedWidgets(clicks={"Add light"}))
        widgets = ScriptedWidgets()
        light_panel(config.state, widgets)
        assert "Add light" not in widgets.seen and ("text", "8 lights, the most a scene has", False) in widgets.seen
        config.state = config.state.with_(selected_light=7)
        frames(config, 3)
        rects = config.widgets.rects
        from test_ui_window import bring_into_view
        remove = bring_into_view(config, "Remove light")
        last_row = config.widgets.rects["8: point##light7"]
        assert not overlaps(remove, last_row), f"Remove light {remove} is drawn over the last light {last_row}"
        assert rects["Remove light"][1] >= last_row[3] - 0.5

        config.state = light_panel(config.state, ScriptedWidgets({"Type##light7": "spot"}))
        spot, scene = config.state.scene.lights[7], config.state.scene
        to_target = np.subtract(scene.camera.target, spot.position)
        assert np.allclose(np.asarray(spot.direction), to_target / np.linalg.norm(to_target)), \
            "a light switched to spot does not point at the target"
        frames(config, 2)
        mesh = config.view.renderer.prepared_mesh(scene.mesh)
        size = mesh_radius(mesh, scene.transform)
        matrices = FrameMatrices.of(scene, mesh, 900, 676)  # the spectral norm the radius stands for
        spectral = 0.5 * float(np.linalg.norm(np.subtract(mesh.bounds_max, mesh.bounds_min))) \
            * float(np.linalg.norm(matrices.model_view[:3, :3], 2))
        assert abs(size - spectral) <= 1e-12 * spectral
        assert 0.5 < size < 2.0  # the normalised teapot
        (cone,) = [place for index, shape, place, _ in light_shapes(scene, view_matrix(scene.camera), size)
                   if shape == "cone"]
        length = float(np.linalg.norm(cone[:3, 2]))
        assert length <= CONE_LENGTH * size + 1e-9 < float(np.linalg.norm(to_target))
    finally:
        close_explorer(config)


@window_test
def test_small_window_details(tmp):
    """Smaller things: the Replace box shows whole names, screenshots leave the tooltip out,
    the view's marks, Ctrl+click, and no float32 residue in what is saved."""
    import json

    import numpy as np
    from PIL import Image

    from app.ui.panels.menu import menu_panel
    from app.ui.state.ui_state import SAVE_SCENE
    from test_ui_window import bring_into_view, new_shots
    from ui_support import ScriptedWidgets, screen_after_frame
    folder = tmp / "some_folder" / "another_rather_long_folder_name" / "and_one_more_level"
    folder.mkdir(parents=True)
    existing = folder / "a_scene_file_with_a_long_name.json"
    existing.write_text("{}")
    config = open_explorer()
    user = user_of(config)
    lines = []
    original_line = config.widgets.line
    config.widgets.line = lambda text, error=False, dim=False: (lines.append(text), original_line(text, error, dim))
    try:
        config.state = config.state.ask(SAVE_SCENE, str(existing))
        frames(config, 4)
        assert config.state.confirm is not None
        question = [line for line in lines[-12:] if line and not line.startswith("GPU")]
        names = [part for part in str(existing).split("/") if part]
        for part in names:  # every folder and file name whole on one line
            assert any(part in line for line in question), f"{part!r} was broken across lines: {question}"
        assert inside(window_rect("Replace file?###confirm"), (0, 0, 1280, 720))
        user.run("key", "Escape", frames_after=3)
        assert config.state.confirm is None and existing.read_text() == "{}"

        user.click(label_in_view(config, "Screenshot"))  # its header opens the panel
        x0, y0, x1, y1 = bring_into_view(config, "Whole window")
        user.move((x0 + x1) / 2, (y0 + y1) / 2)
        frames(config, 30)  # long enough for the button's tooltip to show
        from imgui_bundle import imgui
        assert imgui.internal.find_window_by_name("##Tooltip_00").was_active, "no tooltip to leave out"
        user.run("click", "1", frames_after=6)
        (shot,) = new_shots(tmp)
        with Image.open(shot) as png:
            taken = np.asarray(png.convert("RGB")).astype(int)
        user.move(x1 + 600, (y0 + y1) / 2)  # away: the tooltip goes
        frames(config, 3)
        later = screen_after_frame(config).astype(int)
        changed = np.abs(taken - later).max(axis=2) > 8
        changed[round(y0) - 2:round(y1) + 2, round(x0) - 2:round(x1) + 2] = False  # the button's hover colour
        changed[round(config.layout.status_rect[1]):] = False  # the status line's numbers and message
        assert changed.sum() < 200, f"the whole-window shot has the button's tooltip ({changed.sum()} pixels)"

        widgets = ScriptedWidgets()
        state = config.state.with_(analysis=config.state.analysis.with_(view_mode="compare"))
        menu_panel(state, widgets)
        assert "Compare view" in widgets.selected_items and "Single view" not in widgets.selected_items
        assert "Phong shading" in widgets.selected_items

        x0, y0, x1, y1 = bring_into_view(config, "Shininess α")
        user.move(x0 + 20, (y0 + y1) / 2)
        user.run("keydown", "ctrl")
        user.run("click", "1", frames_after=4)
        user.run("keyup", "ctrl")
        user.run("key", "ctrl+a")
        user.run("type", "--delay", "20", "300.25", frames_after=3 * 6 + 5)
        user.run("key", "Return", frames_after=4)
        assert config.state.scene.material.shininess == 300.2, \
            f"Ctrl+click did not start text entry: α is {config.state.scene.material.shininess}"

        user.slide("Shininess α", 0.63)
        alpha = config.state.scene.material.shininess
        assert alpha != 300.2 and alpha == round(alpha, 1), f"α {alpha!r} carries float32 residue"
        config.state = config.state.ask(SAVE_SCENE, str(tmp / "saved.json"))
        frames(config, 2)
        saved = json.loads((tmp / "saved.json").read_text())
        assert saved["material"]["shininess"] == round(saved["material"]["shininess"], 1), saved["material"]
    finally:
        close_explorer(config)


@window_test
def test_compare_panes_and_f12(tmp):
    """Compare panes frame the mesh f12 saves the screen and phong error has a reference."""
    import numpy as np
    from PIL import Image

    from app.scene.model import MeshSpec
    from app.ui.analysis.view_rows import reference_text
    from app.ui.view.panes import view_panes
    from test_ui_window import new_shots, view_region
    from ui_support import screen_after_frame
    config = open_explorer()
    user = user_of(config)
    try:
        config.state = config.state.with_(settings=replace(config.state.settings, show_light=False))
        x, y, w, h = config.layout.view_rect
        user.move(x + w / 2, y + h / 2)
        user.run("key", "v", frames_after=3)
        assert config.state.analysis.view_mode == "compare"
        screen = screen_after_frame(config)
        background = np.round(np.asarray(config.state.scene.background) * 255)
        for pane in view_panes(config.layout, config.state.analysis):
            left, bottom, width, height = pane.viewport
            top = screen.shape[0] - bottom - height
            picture = screen[top:top + height, left:left + width].astype(int)
            mesh = np.abs(picture - background).max(axis=2) > 3
            columns = np.flatnonzero(mesh.any(axis=0))
            assert mesh.mean() > 0.05, f"{pane.shading}: the pane shows no mesh"
            assert columns[0] > 2 and columns[-1] < width - 3, \
                f"{pane.shading}: the mesh is cut at the pane's edge (columns {columns[0]}..{columns[-1]} of {width})"

        user.run("key", "F12", frames_after=2)
        (shot,) = new_shots(tmp)
        with Image.open(shot) as png:
            saved = np.asarray(png.convert("RGB")).astype(int)
        shown = view_region(config, screen_after_frame(config, before_ui=True)).astype(int)
        assert saved.shape == shown.shape, f"the compare shot is {saved.shape}, the view {shown.shape}"
        assert (np.abs(saved - shown).max(axis=2) <= 2).mean() > 0.99, "F12 in compare mode did not save the screen"

        user.run("key", "v", frames_after=3)                       # Compare -> Terms
        assert config.state.analysis.view_mode == "terms"
        user.run("key", "v", frames_after=3)
        assert config.state.analysis.view_mode == "error" and config.state.scene.shading == "phong"
        assert "Newell's Bezier patches" in reference_text(config.state.scene)
        config.state = config.state.with_(scene=config.state.scene.with_(
            mesh=MeshSpec(source="builtin:icosphere:2")))
        frames(config, 1)                                          # the sphere is built off the UI thread
        frames_until(config, lambda: config.state.analysis.error is not None)
        stats = config.state.analysis.error
        assert "sphere itself" in reference_text(config.state.scene)
        assert stats is not None and stats.covered > 1000 and stats.max_level > 5, \
            f"Phong on a level-2 icosphere against the sphere should differ: {stats}"
    finally:
        close_explorer(config)


def press_on_arrival(user: User, x: float, y: float, button: str = "1") -> None:
    """Move onto (x, y) and press there in one xdotool call, so that both reach
    the window in the same batch of events (one frame's), before ImGui has
    seen the pointer there: what a quick user's drag of a window does."""
    ox, oy = user.origin
    user.run("mousemove", str(int(ox + x)), str(int(oy + y)), "mousedown", button)


def drag_on_arrival(user: User, start, end, steps: int = 3) -> None:
    press_on_arrival(user, *start)
    for i in range(1, steps + 1):
        user.move(start[0] + (end[0] - start[0]) * i / steps, start[1] + (end[1] - start[1]) * i / steps)
    user.run("mouseup", "1")


def assert_camera_kept(config, camera, unsaved: bool, what: str) -> None:
    assert config.state.scene.camera == camera, f"{what} moved the main camera: eye {config.state.scene.camera.eye}"
    assert config.state.unsaved == unsaved, f"{what} marked the scene changed"


@window_test
def test_press_on_window_not_camera(tmp):
    """A press that arrives with the pointer on a window is the windows not the cameras."""
    config = open_explorer()
    user = user_of(config)
    try:
        x, y, w, h = config.layout.view_rect
        user.move(x + w / 2, y + h / 2)
        user.run("key", "r")
        user.run("key", "F1", frames_after=4)
        camera, unsaved = config.state.scene.camera, config.state.unsaved
        hx, hy, _, _ = window_rect("Help")
        away = (x + 20, y + h - 20)  # in the view, clear of every window
        user.move(*away)
        drag_on_arrival(user, (hx + 60, hy + 8), (hx + 160, hy + 120))
        assert window_rect("Help")[:2] != (hx, hy), "the drag did not move the Help window: the test proves nothing"
        assert_camera_kept(config, camera, unsaved, "dragging the Help window by its title")
        hx, hy, hw, hh = window_rect("Help")
        user.move(*away)  # back in the view, then the wheel on the window with the move
        press_on_arrival(user, hx + hw / 2, hy + hh / 2, button="4")
        assert_camera_kept(config, camera, unsaved, "the wheel over the Help window")

        config.state = config.state.with_(show_help=False, world=config.state.world.with_(show=True))
        config.world.widgets.rects = {}
        frames(config, 3)
        wx, wy, _, _ = window_rect("World view")
        # It docks beside the view: floated first by its tab, over the view, as a user would.
        user.drag((wx + 60, wy + 8), (x + w / 2, y + h / 3))
        wx, wy, _, _ = window_rect("World view")
        user.move(*away)
        drag_on_arrival(user, (wx + 60, wy + 8), (wx - 100, wy - 60))
        assert window_rect("World view")[:2] != (wx, wy), "the World view did not move: the test proves nothing"
        assert_camera_kept(config, camera, unsaved, "dragging the World view by its title")
        world = config.state.world
        x0, y0, x1, y1 = config.world.widgets.rects["##world"]
        user.move(*away)
        drag_on_arrival(user, (x0 + 20, y1 - 20), (x0 + 80, y1 - 40))
        assert config.state.world.yaw_deg != world.yaw_deg, "the drag did not orbit the World camera"
        assert_camera_kept(config, camera, unsaved, "dragging on the World view's picture")

        drag_on_arrival(user, away, (away[0] + 90, away[1] - 30))  # a press in the open view still orbits
        assert config.state.scene.camera != camera, "a drag in the 3D view no longer orbits"
    finally:
        close_explorer(config)


@window_test
def test_press_on_gizmo_moves_light(tmp):
    """The light's gizmo over the 3D view is no ImGui window: a press that came
    with the pointer's move onto it orbited the camera while ImGuizmo moved
    the light. Now such a press waits a frame for ImGuizmo's answer."""
    import numpy as np
    from world_support import screen_point
    from app.model.transforms import projection_matrix, view_matrix

    config = open_explorer()
    user = user_of(config)
    try:
        camera = config.state.scene.camera
        halfway = np.add(camera.target, 0.5 * np.subtract(camera.eye, camera.target))  # in sight, before the mesh
        light = replace(config.state.scene.lights[0], position=tuple(halfway + (0.15, 0.1, 0.0)))
        config.state = config.state.with_(world=config.state.world.with_(gizmo_in_view=True),
                                          scene=config.state.scene.with_(lights=(light,)))
        frames(config, 3)
        x, y, w, h = config.layout.view_rect
        away = (x + 20, y + h - 20)  # in the view, far from the light
        user.move(*away)
        scene = config.state.scene
        _, _, vw, vh = config.layout.viewport()
        view, projection = view_matrix(scene.camera), projection_matrix(scene.camera, vw, vh)
        camera, light = scene.camera, scene.lights[0]
        # On the gizmo's +x arrow, as test_ui_world's drag does, but moved onto and pressed at once.
        origin = screen_point(light.position, view, projection, config.layout.view_rect)
        ahead = screen_point(np.add(light.position, (0.05, 0.0, 0.0)), view, projection, config.layout.view_rect)
        along = (ahead - origin) / np.linalg.norm(ahead - origin)
        start = origin + along * 0.6 * 0.1 * config.layout.view_rect[3]  # ImGuizmo's size: a tenth of the height
        drag_on_arrival(user, tuple(start), tuple(start + along * 60))
        assert config.state.scene.lights[0].position != light.position, "the gizmo did not move the light"
        assert config.state.scene.camera == camera, f"the gizmo's drag orbited the camera: {config.state.scene.camera.eye}"

        drag_on_arrival(user, away, (away[0] + 90, away[1] - 30))  # away from the gizmo the view still orbits
        assert config.state.scene.camera != camera, "with the gizmo shown, a drag in the view no longer orbits"
        assert np.isfinite(config.state.scene.camera.eye).all()
    finally:
        close_explorer(config)


def close_button(title: str) -> tuple[float, float]:
    """The middle of the window's close button, as ImGui places it: the
    title bar's right end, less the frame padding and half a line."""
    from imgui_bundle import imgui
    bar = imgui.internal.find_window_by_name(title).title_bar_rect()
    return bar.max.x - imgui.get_style().frame_padding.x - imgui.get_font_size() / 2, (bar.min.y + bar.max.y) / 2


def is_docked(title: str) -> bool:
    from imgui_bundle import imgui
    return imgui.internal.find_window_by_name(title).dock_id != 0


def drawn(title: str) -> bool:
    from imgui_bundle import imgui
    found = imgui.internal.find_window_by_name(title)
    return found is not None and found.active


FLOATING_WINDOWS = {  # title: the state with it open
    "World view": lambda s: s.with_(world=s.world.with_(show=True)),
    "Code view": lambda s: s.with_(code=s.code.with_(show=True)),
    "Shader lab": lambda s: s.with_(lab=s.lab.with_(show=True)),
    "Sweep": lambda s: s.with_(sweep=s.sweep.with_(show=True)),
    "Messages": lambda s: s.with_(show_messages=True),
}


@window_test
def test_floating_windows_stay_inside(tmp):
    """Every floating window dragged past the edges stays inside and closable."""
    config = open_explorer()
    user = user_of(config)
    closed = config.state
    try:
        for title, opened in FLOATING_WINDOWS.items():
            config.state = opened(closed)
            frames(config, 3)
            x, y, _, _ = window_rect(title)
            docked = is_docked(title)
            user.drag((x + 60, y + 8), (x + 60 + 900, y + 8 + 700))  # by its title or tab, down and right, far
            # A docked one (in the bottom right corner it may stay where it was) floats now.
            assert window_rect(title)[:2] != (x, y) or (docked and not is_docked(title)), \
                f"{title} did not move: the test proves nothing"
            assert inside(window_rect(title), config.layout.float_area), \
                f"{title} left the area between the menu bar and the status line: {window_rect(title)}"
            user.move(*close_button(title))
            user.run("click", "1", frames_after=4)
            assert not drawn(title), f"{title}'s close button did not close it"
            config.state = closed
            frames(config, 2)
        for opened in FLOATING_WINDOWS.values():
            config.state = opened(config.state)
        frames(config, 3)
        resize(config, (500, 400))
        for title in FLOATING_WINDOWS:
            assert inside(window_rect(title), config.layout.float_area), f"at 500x400 {title} is off the area"
    finally:
        close_explorer(config)


@window_test
def test_the_chooser_takes_typing_at_once(tmp):
    """Ctrl+O and Ctrl+S open the in-window chooser with its name field
    focused: typed letters land there with no click first."""
    config = open_explorer()
    user = user_of(config)
    try:
        for key in ("ctrl+o", "ctrl+s"):
            user.run("key", key, frames_after=4)
            assert config.state.dialog is not None, key
            user.run("type", "--delay", "20", "abc", frames_after=12)
            assert config.state.dialog.name == "abc", (key, config.state.dialog)
            user.run("key", "Escape", frames_after=3)  # the edit
            user.run("key", "Escape", frames_after=3)  # the dialog
            assert config.state.dialog is None, key
    finally:
        close_explorer(config)
