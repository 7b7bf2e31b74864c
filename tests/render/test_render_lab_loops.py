"""No shader-lab edit can keep a draw running on (app/render/lab_loops.py):
every loop of the user's text counts its turns and stops past LOOP_LIMIT in
one call, and that call's pixel shows LOOP_STOPPED_COLOUR. GLSL has no
recursion, so a loop is the only way a shader can run without end: a GPU
resets the context, llvmpipe runs 65,535 turns at every pixel (seconds a
frame, the window frozen meanwhile)."""
from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.render.lab import LightingLab
from app.render.lab_loops import BREAK_HEAD, LOOP_LIMIT, LOOP_STOPPED_COLOUR, LoopGuardError, guard_loops
from app.render.programs import LIGHTING_INCLUDE, shader_source
from app.render.variant import Variant
from app.scene.model import Scene
from repo_paths import ROOT

EXACT = shader_source(LIGHTING_INCLUDE)
G = BREAK_HEAD


@pytest.mark.parametrize("source, expected", [
    ("for (int i = 0; i < 4; ++i) { x += 1.0; }", f"for (int i = 0; i < 4; ++i){G} {{ x += 1.0; }}"),
    ("for (int i = 0, j = 2; i < j; ++i) x += 1.0;", f"for (int i = 0, j = 2; i < j; ++i){G} x += 1.0;"),
    ("while (true) {}", f"while (true){G} {{}}"),
    ("while (true);", f"while (true){G};"),
    ("do { x += 1.0; } while (x < 9.0);", f"do{G} {{ x += 1.0; }} while (x < 9.0);"),
    ("do x += 1.0; while (x < 9.0);", f"do{G} x += 1.0; while (x < 9.0);"),
    ("for (;;) while (f(g(1))) x = 1.0;", f"for (;;){G} while (f(g(1))){G} x = 1.0;"),
    ("do if (a) x = 1.0; else x = 2.0; while (b);", f"do{G} if (a) x = 1.0; else x = 2.0; while (b);"),
    ("do do x++; while (a); while (b);", f"do{G} do{G} x++; while (a); while (b);"),
    ("do for (;;) {} while (a);", f"do{G} for (;;){G} {{}} while (a);"),
    ("do switch (k) { case 1: break; } while (a);", f"do{G} switch (k) {{ case 1: break; }} while (a);"),
    ("float format = 1.0; // for (;;) {}\n/* while (true) */", "float format = 1.0; // for (;;) {}\n/* while (true) */"),
    ("#define LIGHTS 3\nfor (int i = 0; i < LIGHTS; i++) {}", f"#define LIGHTS 3\nfor (int i = 0; i < LIGHTS; i++){G} {{}}"),
])
def test_every_loop_head_gets_the_break_and_nothing_else_changes(source, expected):
    assert guard_loops(source) == expected
    assert guard_loops(source).count("\n") == source.count("\n")  # the compiler's lines stay the editor's


def test_a_loop_on_a_preprocessor_line_is_refused_at_its_line():
    with pytest.raises(LoopGuardError) as caught:
        guard_loops("float a;\n#define SPIN while (true) {}\nvoid f() { SPIN }")
    assert caught.value.line == 2 and "#define" in str(caught.value)
    with pytest.raises(LoopGuardError):
        guard_loops("#define SPIN \\\n    for (;;) {}\n")


def test_too_deep_nesting_refused():
    """Statements nested too deep are refused not compiled unguarded."""
    with pytest.raises(LoopGuardError):
        guard_loops("do " * 5000 + "x++;" + " while (a);" * 5000)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(["for", "while", "do", "if", "else", "switch", "(", ")", "{", "}", ";", "x", "1.0",
                                 "+=", "#define A", "\n", "//", "/*", "*/", " "]), max_size=40).map("".join))
def test_any_text_is_guarded_or_refused_and_keeps_its_lines(text):
    try:
        guarded = guard_loops(text)
    except LoopGuardError as exc:
        assert exc.line >= 1
        return
    assert guarded.count("\n") == text.count("\n")
    assert guarded.replace(BREAK_HEAD, "") == text


def test_unbalanced_brackets_are_left_for_the_compiler():
    assert guard_loops("for (int i = 0; i < 3; ++i { }") == "for (int i = 0; i < 3; ++i { }"


@pytest.mark.parametrize("added, why", [
    ("#define SPIN for (;;) {}", "#define"),
    ("#define CAT(a, b) a ## b", "token pasting"),     # issue 20: CAT(f,or) ran unguarded
    ("float spin() { wh\\\nile (true) {} return 0.0; }", "backslash"),  # issue 20: wh\ newline ile
])
def test_a_refused_text_is_a_message_at_its_line_and_no_program(gl_context, added, why):
    lab = LightingLab(gl_context)  # refused before any compile: no includes needed
    source = EXACT.replace("vec3 phong(", added + "\nvec3 phong(", 1)
    line = source.split("\n").index(added.split("\n")[0]) + 1
    build = lab.build(source, Variant.of(Scene()))
    assert not build.ok and build.messages[0].line == line and why in build.messages[0].text
    lab.release()


def test_loop_at_the_limit_runs_whole(gl_context):
    """A loop of exactly LOOP_LIMIT turns at the top of the exact function:
    the picture is still the exact one; one turn more and every call is
    stopped and shown as such."""
    import numpy as np
    from app.render.renderer import Renderer
    from app.render.targets import OffscreenTarget
    renderer, lab = Renderer(gl_context), LightingLab(gl_context)
    target = OffscreenTarget(gl_context, 96, 72, dtype="f4")
    scene = Scene()
    # The sum's phong() body, the one a plain scene compiles (the last
    # definition in the text, should an #if branch ever hold another).
    head, _, tail = EXACT.rpartition("vec3 phong(vec3 P, vec3 n) {")
    counted = head + ("vec3 phong(vec3 P, vec3 n) {\n"
                      f"    float turns = 0.0;\n    for (int i = 0; i < {LOOP_LIMIT}; ++i) turns += 1.0;\n"
                      f"    if (turns < {LOOP_LIMIT}.0) return vec3(0.0);") + tail
    try:
        assert counted != EXACT and "phong(vec3 P, vec3 n) {\n    float turns" in counted
        renderer.draw(scene, target.framebuffer, target.viewport)
        exact = target.read()
        lab.use(counted)
        renderer.lighting_override = lab
        renderer.draw(scene, target.framebuffer, target.viewport)
        assert lab.build(counted, Variant.of(scene)).ok
        assert np.array_equal(target.read(), exact)
        stopped = counted.replace(f"i < {LOOP_LIMIT};", f"i < {LOOP_LIMIT + 1};")
        lab.use(stopped)
        renderer.draw(scene, target.framebuffer, target.viewport)
        picture = target.read()
        covered = (picture != np.float32(scene.background[0])).any(axis=2)
        assert covered.any() and np.allclose(picture[covered], LOOP_STOPPED_COLOUR)
    finally:
        renderer.lighting_override = None
        target.release()
        lab.release()
        renderer.release()


CHILD = textwrap.dedent("""
    import sys, numpy as np
    sys.path.insert(0, {root!r})
    from app.render.context import create_headless_context
    from app.render.lab import LightingLab
    from app.render.lab_loops import LOOP_LIMIT, LOOP_STOPPED_COLOUR
    from app.render.programs import LIGHTING_INCLUDE, shader_source
    from app.render.renderer import Renderer
    from app.render.targets import OffscreenTarget
    from app.scene.model import Scene
    ctx = create_headless_context()
    renderer, lab = Renderer(ctx), LightingLab(ctx)
    target = OffscreenTarget(ctx, 96, 72, dtype="f4")
    exact = shader_source(LIGHTING_INCLUDE)
    # Each loop has an exit its condition never takes: Mesa drops a loop with
    # no exit at all (`while (true) {{}}`: endless, so undefined), not these.
    only = sys.argv[1] if len(sys.argv) > 1 else None
    for shading, spin in [("phong", "for (float x = 0.0; x >= 0.0; x += 1.0) sum.r += 1e-9;"),
                          ("gouraud", "float k = 1.0; while (k > 0.0) {{ k += 1.0; sum += 1e-9; }}"),
                          ("flat", "float k = 0.0; do k += 1.0; while (k >= 0.0); sum += k * 1e-30;")]:
        if only not in (None, shading):
            continue
        text = exact.replace("    return clamp(sum, 0.0, 1.0);", "    " + spin + "\\n    return clamp(sum, 0.0, 1.0);")
        assert text != exact
        scene = Scene().with_(shading=shading)
        lab.use(text)
        renderer.lighting_override = lab
        renderer.draw(scene, target.framebuffer, target.viewport)
        picture = target.read()
        covered = (picture != np.float32(scene.background[0])).any(axis=2)
        assert covered.mean() > 0.1, shading
        assert np.allclose(picture[covered], LOOP_STOPPED_COLOUR), (shading, picture[covered][:3])
    print("ENDED")
""")


def test_a_loop_that_never_ends_is_stopped_and_shown(tmp_path):
    """In a child process with a time limit, in case a GL runs the loop
    without end. Without the guard, llvmpipe draws the lit colour after its
    own cap of 65,535 turns, and this test fails."""
    script = tmp_path / "spin.py"
    script.write_text(CHILD.format(root=str(ROOT)))
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and "ENDED" in proc.stdout, proc.stderr[-3000:]


# What the preprocessor could turn into a loop the scan does not see (issue
# 20: `wh\` newline `ile` and `CAT(f,or)` ran unguarded, 9.6 s a frame).
@pytest.mark.parametrize("source, line, why", [
    ("float x;\nwh\\\nile (true) {}", 2, "backslash"),
    ("wh\\\r\nile (true) {}", 1, "backslash"),
    ("#define CAT(a, b) a ## b\nvoid f() { CAT(f, or) (;;) {} }", 1, "##"),
    ("#define CAT(a, b) a##b\nCAT(wh, ile) (true) {}", 1, "##"),
    ("#define H (true)\nwhile H {}", 2, "do not balance"),
    ("#define OPEN (\nwhile OPEN true) {}", 1, "#define"),
    ("#define X(a) a\nX(for) (;;) {}", 2, "do not balance"),
    ("#define E else\ndo if (a) x; E y; while (true) {}", 1, "statement word"),
    ("#define L while\nL (true) {}", 1, "#define"),
    ("#define for if\nfor (true) {}", 1, "#define"),
    ("/**/ #define W while\nW (true) {}", 1, "comment"),
    ("/* a\n */ #define W while\nW (true) {}", 1, "comment"),
    ("#define A /*\n*/ while\nA (true) {}", 1, "comment"),
    ("for\n#if 0\n(int i = 0; i < 1; ++i)\n#endif\n(;;) {}", 2, "inside a loop's head"),
    ("do x++;\n#if 0\nwhile (false);\n#endif\nwhile (true);", 2, "between a 'do'"),
    ("#define lab_loop_turn() true\nwhile (true) {}", 1, "guard's own name"),
    ("float f() {\n  lab_loop_turns = -100000;\n  for (;;) {}\n}", 2, "guard's own name"),
])
def test_preprocessor_tricks_hiding_a_loop_are_refused(source, line, why):
    with pytest.raises(LoopGuardError) as caught:
        guard_loops(source)
    assert caught.value.line == line and why in str(caught.value), str(caught.value)


@pytest.mark.parametrize("source, expected", [
    # A comment inside a word splits it, for the compiler as for the scan: no loop.
    ("wh/**/ile (true) {}", "wh/**/ile (true) {}"),
    ("#define SQ(x) ((x) * (x))\nfor (;;) { y = SQ(y); }", f"#define SQ(x) ((x) * (x))\nfor (;;){G} {{ y = SQ(y); }}"),
    ("#define ID(a) a\nID(for (;;)) {}", f"#define ID(a) a\nID(for (;;){G}) {{}}"),  # still guarded when expanded
    ("#ifdef A\nfor (;;) {}\n#else\nwhile (b) {}\n#endif", f"#ifdef A\nfor (;;){G} {{}}\n#else\nwhile (b){G} {{}}\n#endif"),
])
def test_harmless_preprocessor_use_is_guarded_as_written(source, expected):
    assert guard_loops(source) == expected
