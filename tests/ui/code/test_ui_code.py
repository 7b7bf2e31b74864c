"""The code view's and the shader lab's logic as functions (no window): the
listing is the render core's own prelude and lighting function, each uniform
row is the value the frame writes and a drag on a scene value edits the
scene, formula (6) with the probe's numbers adds up to the probe's colour,
the lab's debounce and last-good rule, its buttons and its .glsl files."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from app.model.probe import probe_pixel
from app.render.frame import FrameMatrices, frame_uniforms
from app.render.lab import CompileMessage
from app.render.programs import LIGHTING_INCLUDE, STAGE_OF_SHADING, prelude, shader_source, stage_source
from app.render.uniforms import written_values
from app.render.variant import UNKNOWN_REASON, Variant, define_reason
from app.scene.model import Light, Scene
from app.ui.code.formula import formula_terms, term_latex, term_text
from app.ui.code.listing import program_listing
from app.ui.code.panels import uniform_table
from app.ui.code.uniform_rows import CONE, POSITION, edited_scene, uniform_rows
from app.ui.lab.files import LOAD_LIGHTING, SAVE_LIGHTING
from app.ui.lab.panels import LOAD, RESET, SAVE, drawing_line, lab_toolbar
from app.ui.state.lab import DEBOUNCE_S, LabState, compiled, drawing_text, due, edited, exact_lighting
from app.ui.state.actions import run_requests
from app.ui.state.ui_state import CHOOSE, UiState
from ui_support import ScriptedWidgets, TextureBook

SPOT = Light(type="spot", position=(0.5, 2.0, 2.0), direction=(-0.2, -0.7, -0.7), cutoff_deg=25.0, exponent=4.0)


def two_light_scene() -> Scene:
    scene = Scene()
    return scene.with_(lights=(scene.lights[0], SPOT))


class TableWidgets(ScriptedWidgets):
    """ScriptedWidgets with the code view's table and formula."""

    def begin_table(self, label, columns): self.seen.append(label); return True
    def matrix(self, label, lines): self.seen.append(("matrix", label, tuple(lines)))
    def next_cell(self): pass
    def end_table(self): pass
    def formula(self, latex, text): self.seen.append(("formula", text))


# -- the listing ---------------------------------------------------------------

@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_listing_is_prelude_then_function(shading):
    """The listing is the compiled prelude then the lighting function."""
    variant = Variant.of(two_light_scene().with_(shading=shading))
    listing = program_listing(variant, shader_source(LIGHTING_INCLUDE))
    lines = listing.text.split("\n")
    head = prelude(STAGE_OF_SHADING[shading], variant.defines())
    assert lines[:len(head)] == head
    # ...and that prelude is how the stage the renderer compiles begins.
    compiled_source = stage_source(shader_source("mesh"), listing.stage, variant.defines())
    assert compiled_source.startswith("\n".join(head) + "\n")
    assert "\n".join(lines[listing.lighting_line:]) == shader_source(LIGHTING_INCLUDE).rstrip("\n")
    for define in listing.defines:
        assert lines[define.line] == f"#define {define.key} {define.value}"
        assert define.reason == define_reason(define.key, define.value) != UNKNOWN_REASON
    keys = [d.key for d in listing.defines]
    assert keys[0] == listing.stage and "HAS_SPOT" in keys and "HAS_POINT" in keys
    assert "2 light" in next(d.reason for d in listing.defines if d.key == "NUM_LIGHTS")


def test_the_listing_shows_the_labs_function_when_it_draws():
    text = exact_lighting().replace("return clamp(sum, 0.0, 1.0);", "return clamp(0.5 * sum, 0.0, 1.0);")
    listing = program_listing(Variant.of(Scene()), text)
    assert "0.5 * sum" in listing.text and listing.text.endswith(text.rstrip("\n"))


def every_variant():
    """Each shading mode, one- and two-sided, with every light type, with no option,
    each option or mistake alone, and all of them: every define a prelude can hold."""
    from app.render.variant import option_defines
    from app.scene.model import MISTAKES, Lighting
    everything = Lighting(specular="blinn", viewer="infinite", ambient_attenuated=True, output="srgb",
                          dither=True, mistakes=MISTAKES)
    lights = (Light(), Light(type="directional"), replace(Light(type="spot"), edge_deg=4.0))
    for shading in ("flat", "gouraud", "phong"):
        options = option_defines(Scene(shading=shading, lighting=everything, lights=lights))
        for two_sided in (False, True):
            for chosen in ((), options, *((o,) for o in options)):
                yield Variant(shading, two_sided, ("point", "directional", "spot"), chosen)


@pytest.fixture
def imgui_fonts():
    """A bare ImGui context (no window: the atlas reads font files on the CPU)."""
    from imgui_bundle import imgui

    from app.ui.code import editor
    context = imgui.create_context()
    yield imgui
    editor._fonts.pop(id(context), None)  # the next context may get this one's address
    imgui.destroy_context(context)


def missing_glyphs(font, text: str) -> set[str]:
    """The characters of `text` that `font` would draw as its fallback (a line break is no glyph)."""
    return {c for c in set(text) - {"\n"} if not font.is_glyph_in_font(ord(c))}


def test_editor_font_has_every_glyph(imgui_fonts):
    """The Code view's listing (every variant, every stage) and the Shader lab's text are drawn
    in code_font(); a character it lacks shows as a replacement box (the ⊙ once did)."""
    from app.ui.code.editor import code_font
    from app.ui.window.style import FONT_SIZE, font_path
    font = code_font()
    assert font is not None, "Inconsolata is missing from imgui_bundle's assets"
    texts = {"shader lab": exact_lighting()}
    reasons = set()
    for variant in every_variant():
        listing = program_listing(variant, shader_source(LIGHTING_INCLUDE))
        texts[f"code view {variant}"] = listing.text
        reasons |= {d.reason for d in listing.defines}
    for name, text in texts.items():
        assert not missing_glyphs(font, text), (name, missing_glyphs(font, text))
    # The reasons beside the listing are drawn in the UI font (Roboto).
    ui_font = imgui_fonts.get_io().fonts.add_font_from_file_ttf(font_path(), FONT_SIZE)
    assert not missing_glyphs(ui_font, "".join(reasons))


# -- the uniform table -------------------------------------------------------------

def frame_values(scene, size=(320, 240)):
    from app.mesh.load import load_mesh
    mesh = load_mesh(scene.mesh.source, scene.mesh.normalize, scene.mesh.crease_angle_deg)
    return frame_uniforms(scene, FrameMatrices.of(scene, mesh, *size))


def test_only_scene_values_are_editable():
    """Rows list every array entry and only scene values are editable."""
    scene = two_light_scene()
    rows = {row.label: row for row in uniform_rows(frame_values(scene), scene)}
    assert rows["u_shininess"].value == (scene.material.shininess,) and rows["u_shininess"].param
    assert rows["u_light_attenuation[1]"].value == SPOT.attenuation
    assert rows["u_spot_cos_cutoff[1]"].param == CONE
    assert rows["u_spot_cos_cutoff[1]"].value[0] == pytest.approx(math.cos(math.radians(25.0)))
    assert rows["u_light_position[0]"].param == POSITION
    assert rows["u_light_diffuse[0]"].param is None and rows["u_ambient"].param is None
    assert rows["u_model_view"].shape == (4, 4) and rows["u_model_view"].param is None
    # shown as the matrix (rows), though uploaded column-major
    matrix = np.array(rows["u_model_view"].value).reshape(4, 4)
    assert matrix[3].tolist() == [0.0, 0.0, 0.0, 1.0] and matrix[2, 3] != 0.0


def test_a_matrix_is_drawn_one_line_per_row_its_columns_aligned():
    scene = two_light_scene()
    ui = TableWidgets()
    uniform_table(UiState(scene=scene), uniform_rows(frame_values(scene), scene), ui)
    matrices = {seen[1]: seen[2] for seen in ui.seen if isinstance(seen, tuple) and seen[0] == "matrix"}
    assert set(matrices) == {"u_model_view", "u_projection", "u_normal_matrix"}
    model_view = matrices["u_model_view"]
    assert len(model_view) == 4 and len(matrices["u_normal_matrix"]) == 3
    assert len({len(line) for line in model_view}) == 1          # right-aligned columns
    values = np.array([[float(v) for v in line.split()] for line in model_view])
    rows = {row.label: row for row in uniform_rows(frame_values(scene), scene)}
    assert np.allclose(values, np.array(rows["u_model_view"].value).reshape(4, 4), atol=5e-5)
    assert "-0.0000" not in "".join(model_view)


def test_dragged_value_edits_the_scene():
    """A drag on a scene value edits the scene and the uniform follows."""
    scene = two_light_scene()
    state = UiState(scene=scene)
    rows = uniform_rows(frame_values(scene), scene)
    ui = TableWidgets({"##u_shininess": 12.5, "##u_spot_cos_cutoff[1]": 0.5,
                       "##u_light_attenuation[1]": (1.0, 0.25, 0.0)})
    after = uniform_table(state, rows, ui)
    assert after.scene.material.shininess == 12.5 and after.scene.material.name is None
    assert after.scene.lights[1].cutoff_deg == pytest.approx(60.0)
    assert after.scene.lights[1].attenuation == (1.0, 0.25, 0.0)
    values = frame_values(after.scene)
    assert values["u_shininess"] == 12.5
    assert values["u_spot_cos_cutoff"][1] == pytest.approx(0.5)
    assert "u_light_diffuse[0]" in ui.seen or ("text", "(0.0757, 0.6142, 0.0757)", False) in ui.seen
    assert uniform_table(state, rows, TableWidgets()) == state   # nothing dragged: nothing changes


def test_dragging_an_eye_space_position_moves_the_light_there():
    scene = two_light_scene()
    rows = {row.label: row for row in uniform_rows(frame_values(scene), scene)}
    target = (0.3, -0.2, -1.5)
    moved = edited_scene(scene, rows["u_light_position[0]"], target)
    assert np.allclose(frame_values(moved)["u_light_position"][0], target)
    headlight = scene.with_(lights=(replace(scene.lights[0], space="camera"),))
    row = next(r for r in uniform_rows(frame_values(headlight), headlight) if r.label == "u_light_position[0]")
    assert edited_scene(headlight, row, target).lights[0].position == target


def test_edits_the_scene_cannot_hold_change_nothing():
    scene = two_light_scene()
    rows = {row.label: row for row in uniform_rows(frame_values(scene), scene)}
    assert edited_scene(scene, rows["u_light_attenuation[0]"], (0.0, 0.0, 0.0)) == scene
    assert edited_scene(scene, rows["u_light_diffuse[0]"], (1.0, 1.0, 1.0)) == scene
    assert edited_scene(scene, rows["u_shininess"], -4.0).material.shininess == 0.0


def test_the_rows_are_what_the_program_is_written(gl_context):
    from app.render.renderer import Renderer
    renderer = Renderer(gl_context)
    try:
        scene = two_light_scene()
        values = renderer.frame_uniforms(scene, (0, 0, 320, 240))
        program = renderer.frame_program(Variant.of(scene))
        assert values.keys() == written_values(program, frame_values(scene)).keys()
        assert len(uniform_rows(values, scene)) == sum(len(v) if isinstance(v, list) else 1 for v in values.values())
    finally:
        renderer.release()


# -- formula (6) ------------------------------------------------------------------

def test_formula_six_adds_up_to_the_probe():
    """Formula six with the probes numbers adds up to the probe."""
    from app.mesh.load import load_mesh
    scene = two_light_scene().with_(material=replace(Scene().material, shininess=20.0))
    mesh = load_mesh(scene.mesh.source, scene.mesh.normalize, scene.mesh.crease_angle_deg)
    probes = [probe_pixel(scene, mesh, 160, 120, x, y) for x, y in ((80, 60), (70, 50), (95, 70))]
    probes = [p for p in probes if p is not None]
    assert probes
    for probe in probes:
        terms = formula_terms(scene, probe)
        assert len(terms) == 2
        for term, light in zip(terms, probe.lights):
            assert np.allclose(term.value, light.terms["total"], rtol=0, atol=1e-12)
        assert np.allclose(sum(t.value for t in terms), probe.unclamped, rtol=0, atol=1e-12)
        latex, text = "\n".join(term_latex(0, terms[0])), term_text(0, terms[0])
        assert f"{terms[0].attenuation:.3f}" in latex and f"{terms[0].attenuation:.3f}" in text
        assert "^{20}" in latex or "0 \\big)" in latex


def test_formula_six_is_shown_only_for_the_lectures_model():
    from app.scene.model import OPENGL1, Lighting
    from app.ui.code.formula import not_formula_six
    assert not_formula_six(Scene()) is None
    assert not_formula_six(Scene().with_(lighting=Lighting(output="srgb", dither=True))) is None
    assert "blinn" in not_formula_six(Scene().with_(lighting=OPENGL1))
    assert "no_renormalize" in not_formula_six(Scene().with_(lighting=Lighting(mistakes=("no_renormalize",))))


# -- the shader lab ---------------------------------------------------------------

def test_edit_compiles_after_a_pause():
    """An edit compiles only after a quiet spell and a failure keeps the last good."""
    lab = LabState(show=True)
    good_text = exact_lighting().replace("clamp(sum", "clamp(0.5 * sum")
    lab = edited(lab, good_text, now=10.0)
    assert not due(lab, 10.0 + DEBOUNCE_S / 2) and due(lab, 10.0 + DEBOUNCE_S * 1.01)
    lab = edited(lab, good_text + "\n", now=10.2)        # still typing: the wait starts again
    assert not due(lab, 10.0 + DEBOUNCE_S * 1.01)
    lab = compiled(lab, True, ())
    assert lab.good == good_text + "\n" and drawing_text(lab) == lab.good and not due(lab, 99.0)
    lab = compiled(edited(lab, "garbage", now=20.0), False, (CompileMessage(1, "error: syntax error"),))
    assert lab.good == good_text + "\n" and lab.failed
    assert drawing_line(UiState(scene=Scene(), lab=lab))[1] is True
    assert drawing_text(lab.with_(show=False)) is None            # a closed lab draws nothing
    assert drawing_text(compiled(edited(lab, exact_lighting(), 30.0), True, ())) is None  # exact: the exact program


def test_toolbar_files_and_reset():
    """The toolbar asks for the files and reset puts the exact function back."""
    state = UiState(scene=Scene(), lab=LabState(show=True, text="float f;", good=None))
    after = lab_toolbar(state, ScriptedWidgets(clicks={SAVE}))
    assert [(r.kind, r.path) for r in after.requests] == [(CHOOSE, SAVE_LIGHTING)]
    after = lab_toolbar(state, ScriptedWidgets(clicks={LOAD}))
    assert [(r.kind, r.path) for r in after.requests] == [(CHOOSE, LOAD_LIGHTING)]
    after = lab_toolbar(state, ScriptedWidgets(clicks={RESET}))
    assert after.lab.text == exact_lighting() and after.lab.revision == 1 and due(after.lab, 0.0 + DEBOUNCE_S)


class NoHost:
    def choose(self, state, purpose):
        return state.with_(dialog=purpose)


def test_save_and_load_a_lighting_function(tmp_path):
    text = exact_lighting().replace("clamp(sum", "clamp(0.25 * sum")
    state = UiState(scene=Scene(), lab=LabState(show=True, text=text))
    path = tmp_path / "mine"
    saved = run_requests(state.ask(SAVE_LIGHTING, str(path)), NoHost())
    assert (tmp_path / "mine.glsl").read_text() == text and not saved.status.error
    again = run_requests(saved.ask(SAVE_LIGHTING, str(path)), NoHost())
    assert again.confirm is not None and (tmp_path / "mine.glsl").read_text() == text   # asks before replacing
    loaded = run_requests(UiState(scene=Scene()).ask(LOAD_LIGHTING, str(tmp_path / "mine.glsl")), NoHost())
    assert loaded.lab.text == text and loaded.lab.show and loaded.lab.file == str(tmp_path / "mine.glsl")


@pytest.mark.parametrize("content", [b"\xff\xfe not utf-8", None], ids=["not-utf8", "missing"])
def test_bad_file_is_one_red_line(tmp_path, content):
    """A bad file is one red line and the editor keeps its text."""
    path = tmp_path / "bad.glsl"
    if content is not None:
        path.write_bytes(content)
    state = UiState(scene=Scene(), lab=LabState(show=True, text="float keep;"))
    after = run_requests(state.ask(LOAD_LIGHTING, str(path)), NoHost())
    assert after.status.error and str(path) in after.status.text and "\n" not in after.status.text
    assert after.lab == state.lab


def test_a_message_at_a_line_is_clicked_to_show_that_line():
    from app.ui.lab.panels import lab_messages
    messages = (CompileMessage(12, "error: syntax error"), CompileMessage(None, "error: unresolved reference"))
    state = UiState(scene=Scene(), lab=LabState(show=True, text="x", messages=messages))
    ui = ScriptedWidgets(clicks={"line 12: error: syntax error##message0"})
    assert lab_messages(state, ui) == 12
    assert ("text", "error: unresolved reference", True) in ui.seen
    assert lab_messages(state, ScriptedWidgets()) is None


def test_lab_host_compiles_when_due(gl_context):
    """The lab host compiles when due and a function that fails in another mode leaves it exact."""
    from app.render.renderer import Renderer
    from app.ui.lab.host import LabHost
    renderer, book = Renderer(gl_context), TextureBook()
    host = LabHost(renderer, book)
    try:
        # gl_FragCoord exists in the fragment stage only: fine for Phong, not for Gouraud (vertex stage).
        fragment_only = exact_lighting().replace("    return clamp(sum, 0.0, 1.0);",
                                                 "    return clamp(sum * step(0.0, gl_FragCoord.x), 0.0, 1.0);", 1)
        state = UiState(scene=Scene(), lab=edited(LabState(show=True), fragment_only, now=5.0))
        state = host.update(state, (160, 120), now=5.0 + DEBOUNCE_S / 2)
        assert renderer.lighting_override is None and state.lab.edited_at == 5.0   # not yet
        state = host.update(state, (160, 120), now=5.0 + 2 * DEBOUNCE_S)
        assert state.lab.good == fragment_only and not state.lab.messages
        variant = Variant.of(state.scene)
        assert renderer.frame_program(variant) is host.lab.program(variant) is not None
        assert state.lab.error is not None and state.lab.error.max_level == 0   # same pixels as exact
        assert host.heat_texture().glo in book.textures
        gouraud = state.with_(scene=state.scene.with_(shading="gouraud"))
        after = host.update(gouraud, (160, 120), now=20.0)
        assert host.variant_messages and any(m.error for m in host.variant_messages)
        assert renderer.frame_program(Variant.of(after.scene)) is renderer.program(Variant.of(after.scene))
        closed = host.update(after.with_(lab=after.lab.with_(show=False)), (160, 120), now=21.0)
        assert renderer.lighting_override is None and closed.lab.good == fragment_only
    finally:
        host.release()
        renderer.release()
    assert not book.textures
