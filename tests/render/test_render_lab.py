"""The shader lab's core (app/render/lab.py) and the render core's accessors
the code view reads: a lighting function compiled in place of phong.glsl
draws the exact pixels when it is the exact text, a bad edit is a message
at its line and no program, and no NaN reaches a pixel whatever it returns."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.render.lab import NAN_COLOUR, LightingLab, parse_messages
from app.render.programs import LIGHTING_INCLUDE, shader_source
from app.render.variant import UNKNOWN_REASON, Variant, define_reason
from app.scene.model import OPENGL1, Light, Lighting, Scene

EXACT = shader_source(LIGHTING_INCLUDE)
SIZE = (96, 72)


def scenes():
    base = Scene()
    spot = Light(type="spot", position=(0.5, 2.0, 2.0), direction=(-0.2, -0.7, -0.7), cutoff_deg=25.0, exponent=4)
    yield base
    yield base.with_(shading="gouraud", lights=(base.lights[0], Light(type="directional")))
    yield base.with_(shading="flat", two_sided=False, lights=(spot,))
    soft = replace(spot, edge_deg=5.0)
    yield base.with_(lighting=OPENGL1, lights=(base.lights[0], soft))
    yield base.with_(lighting=Lighting(mistakes=("lecture_interpolation", "specular_everywhere")),
                     lights=(base.lights[0], spot))


def draw(renderer, scene, target):
    renderer.draw(scene, target.framebuffer, target.viewport)
    return target.read()


@pytest.fixture(scope="module")
def lab_renderer(gl_context):
    from app.render.renderer import Renderer
    from app.render.targets import OffscreenTarget
    renderer = Renderer(gl_context)
    lab = LightingLab(gl_context)
    target = OffscreenTarget(gl_context, *SIZE, dtype="f4")
    yield renderer, lab, target
    renderer.lighting_override = None
    target.release()
    lab.release()
    renderer.release()


@pytest.mark.parametrize("scene", list(scenes()), ids=["phong", "gouraud-two-lights", "flat-spot", "opengl1-soft-spot", "lecture-mistakes"])
def test_the_exact_text_in_the_lab_draws_the_exact_pixels(lab_renderer, scene):
    renderer, lab, target = lab_renderer
    renderer.lighting_override = None
    exact = draw(renderer, scene, target)
    lab.use(EXACT)
    renderer.lighting_override = lab
    try:
        labbed = draw(renderer, scene, target)
        assert renderer.frame_program(Variant.of(scene)) is lab.program(Variant.of(scene))
    finally:
        renderer.lighting_override = None
    assert np.array_equal(exact, labbed)
    assert (exact != np.float32(scene.background[0])).any()  # the mesh is in the picture


def test_a_syntax_error_is_a_message_at_its_line_and_no_program(gl_context):
    lab = LightingLab(gl_context)
    lines = EXACT.split("\n")
    broken_at = next(i for i, line in enumerate(lines) if "vec3 sum = u_ambient + LIGHT_SUM(P, N, V);" in line)
    lines[broken_at] = lines[broken_at].replace(";", "")
    build = lab.build("\n".join(lines), Variant.of(Scene()))
    assert not build.ok
    errors = [m for m in build.messages if m.error]
    # The compiler meets the missing ';' at the next token: this line or the next.
    assert errors and errors[0].line in (broken_at + 1, broken_at + 2), build.messages
    assert "syntax error" in errors[0].text
    lab.release()


def test_a_link_error_is_a_message_without_a_line(gl_context):
    lab = LightingLab(gl_context)
    source = EXACT.replace("float pow0(float x, float a) {", "float missing(float x);\nfloat pow0(float x, float a) {\n"
                           "    if (x > 2.0) return missing(x);", 1)
    build = lab.build(source, Variant.of(Scene()))
    assert not build.ok
    assert any("missing" in m.text and m.line is None for m in build.messages), build.messages
    lab.release()


def test_a_nan_never_reaches_a_pixel(lab_renderer):
    """A function that returns NaN (0/0) on the lit side and Inf elsewhere:
    the float32 target holds only finite values, NAN_COLOUR where it was bad."""
    renderer, lab, target = lab_renderer
    source = EXACT.replace("    return clamp(sum, 0.0, 1.0);",
                           "    float zero = sum.r - sum.r;\n"
                           "    return sum.g > 0.3 ? vec3(zero / zero) : vec3(1.0 / zero);")
    for scene in scenes():
        assert lab.build(source, Variant.of(scene)).ok
        lab.use(source)
        renderer.lighting_override = lab
        try:
            picture = draw(renderer, scene, target)
        finally:
            renderer.lighting_override = None
        assert np.isfinite(picture).all()
        covered = (picture != np.float32(scene.background[0])).any(axis=2)
        assert covered.any()
        assert np.allclose(picture[covered], NAN_COLOUR)


def test_a_build_is_compiled_once_per_text_and_variant(gl_context):
    lab = LightingLab(gl_context)
    variant = Variant.of(Scene())
    first = lab.build(EXACT, variant)
    assert lab.build(EXACT, variant) is first and lab.compile_count == 1
    lab.build(EXACT, replace(variant, shading="flat"))
    assert lab.compile_count == 2
    lab.release()


def test_compiler_messages_are_mapped_to_the_users_lines():
    log = ("GLSL Compiler failed\n\nfragment_shader\n===============\n"
           "1:12(5): error: `lab_user_phong' undeclared\n0:40(3): error: x\n2:3(1): error: y\n")
    messages = parse_messages(log)
    assert messages[0].line == 12 and messages[0].text == "error: `phong' undeclared"
    assert messages[1].line is None and "line 40 outside your function" in messages[1].text
    assert "the prelude was broken by the edit" in messages[1].text
    assert messages[2].line is None and "guard" in messages[2].text


def test_every_define_of_every_variant_has_a_reason():
    """Every option and mistake on, in every mode: a define added without a reason fails here."""
    from app.render.programs import STAGES, stage_defines
    from app.render.variant import option_defines
    from app.scene.model import MISTAKES
    everything = Lighting(specular="blinn", viewer="infinite", ambient_attenuated=True, output="srgb",
                          dither=True, mistakes=MISTAKES)
    lights = (Light(), Light(type="directional"), replace(Light(type="spot"), edge_deg=4.0))
    for shading in ("flat", "gouraud", "phong"):
        options = option_defines(Scene(shading=shading, lighting=everything, lights=lights))
        assert "SPECULAR_BLINN" in options and "SOFT_EDGE" in options
        for two_sided in (False, True):
            variant = Variant(shading, two_sided, ("point", "directional", "spot"), options)
            for stage in STAGES.values():
                for key, value in stage_defines(stage, variant.defines()):
                    assert define_reason(key, value) != UNKNOWN_REASON, key
    assert "3 light" in define_reason("NUM_LIGHTS", "3")
    assert define_reason("NOT_A_DEFINE", "1") == UNKNOWN_REASON


def test_frame_uniforms_are_the_values_the_draw_writes(lab_renderer):
    renderer, _, target = lab_renderer
    scene = Scene()
    values = renderer.frame_uniforms(scene, target.viewport)
    program = renderer.frame_program(Variant.of(scene))
    assert set(values) == {name for name in values if name in program}
    assert values["u_shininess"] == scene.material.shininess
    draw(renderer, scene, target)
    assert np.isclose(program["u_shininess"].value, scene.material.shininess)
    assert "u_spot_exponent" not in values   # no spot light: compiled out, so not written


@pytest.mark.parametrize("text, expected", [
    ('#include "nothere"\n' + EXACT, "cannot include"), ("", "must define vec3 phong"),
    ("#version 450\n" + EXACT, "#version"), ("#if 1\n" + EXACT, "#if not closed by an #endif"),
], ids=["unknown-include", "empty", "version", "unterminated-if"])
def test_any_text_is_messages_never_an_exception(gl_context, text, expected):
    lab = LightingLab(gl_context)
    build = lab.build(text, Variant.of(Scene()))
    assert not build.ok and any(expected in m.text for m in build.messages), build.messages
    lab.release()


def test_the_lighting_source_is_the_one_the_frame_draws_with(lab_renderer):
    renderer, lab, _ = lab_renderer
    variant = Variant.of(Scene())
    half = EXACT.replace("    return clamp(sum, 0.0, 1.0);", "    return clamp(0.5 * sum, 0.0, 1.0);")
    assert renderer.lighting_source(variant) == EXACT
    renderer.lighting_override = lab
    try:
        lab.use(half)
        assert renderer.lighting_source(variant) == half
        assert renderer.frame_program(variant) is lab.program(variant) is not renderer.program(variant)
        lab.use("vec3 phong(vec3 P, vec3 n) { return oops; }")   # no program: the exact one draws
        assert renderer.lighting_source(variant) == EXACT
        assert renderer.frame_program(variant) is renderer.program(variant)
    finally:
        renderer.lighting_override = None
        lab.use(None)


def test_many_edits_in_a_row_each_draw_with_their_own_uniforms(lab_renderer):
    """The lab releases old programs and a GL may reuse their names (Mesa
    did not, here): every new program must still get the frame's uniforms,
    which the renderer skips writing only for the very program it wrote."""
    from app.render.lab import KEPT_BUILDS
    renderer, lab, target = lab_renderer
    scene = Scene()
    exact = draw(renderer, scene, target)
    names = set()
    renderer.lighting_override = lab
    try:
        for k in range(KEPT_BUILDS + 2):
            lab.use(EXACT + f"\n// edit {k}\n")
            names.add(lab.program(Variant.of(scene)).glo)
            assert np.array_equal(draw(renderer, scene, target), exact), f"edit {k}"
    finally:
        renderer.lighting_override = None
        lab.use(None)
    assert lab.kept <= KEPT_BUILDS


def test_stray_directives_told_at_the_editors_line(gl_context):
    from app.render.lab_directives import directive_problems
    text = "\n".join(["#ifdef FOO", "#else", "#elif BAR", "#endif", "#endif", "/* #else */", "#if 1"])
    assert directive_problems(text) == [(3, "#elif after #else (the #if is at line 1)"),
                                        (5, "#endif without an #if before it in your function"),
                                        (7, "#if not closed by an #endif in your function")]
    assert directive_problems("#if A\n#elif B\n#else\n#endif\n") == []
    lab = LightingLab(gl_context)
    build = lab.build(EXACT + "\n#else\n", Variant.of(Scene()))
    line = len((EXACT + "\n").split("\n"))  # the #else's own line in the editor
    assert not build.ok and [(m.line, m.text) for m in build.messages] == \
        [(line, "#else without an #if before it in your function")]
    lab.release()
