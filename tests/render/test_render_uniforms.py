"""Uniforms go through set_uniforms: ints, bools and samplers as int32,
floats as float32, and a name the compiler dropped is skipped, never a
KeyError (the wipe, error map and both overlays included)."""
from __future__ import annotations

import numpy as np
import pytest

from app.model.probe import probe_pixel
from app.render.error_map import ErrorMap
from app.render.frame import FrameMatrices
from app.render.overlay import LightOverlay
from app.render.probe_overlay import ProbeOverlay
from app.render.renderer import Renderer
from app.render.targets import OffscreenTarget
from app.render.uniforms import as_float32, set_uniforms
from app.render.wipe import Wipe
from app.scene.model import Light, MeshSpec, Scene

VERTEX = """#version 330
uniform int u_count;
uniform bool u_on;
uniform uint u_mask;
uniform float u_gain;
uniform int u_types[3];
uniform sampler2D u_texture;
uniform int u_unused;           // the compiler drops this one
out vec4 v_colour;
void main() {
    float t = texture(u_texture, vec2(0.5)).r;
    v_colour = vec4(float(u_count) + (u_on ? 1.0 : 0.0) + float(u_mask) + u_gain + float(u_types[2]) + t);
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}"""
FRAGMENT = "#version 330\nin vec4 v_colour; out vec4 f; void main() { f = v_colour; }"

SIZE = (64, 48)
SPOT = Light(type="spot", position=(0.0, 3.0, 0.0), direction=(0.0, -1.0, 0.0), cutoff_deg=30.0)
SCENE = Scene(mesh=MeshSpec("builtin:icosphere:2"), lights=(SPOT, Light()))


def test_uniform_types_and_dropped_names(gl_context):
    """Each uniform gets its own type and dropped names are skipped."""
    program = gl_context.program(vertex_shader=VERTEX, fragment_shader=FRAGMENT)
    try:
        assert "u_unused" not in program
        set_uniforms(program, {"u_count": 7, "u_on": True, "u_mask": 5, "u_gain": 0.25,
                               "u_types": [1, 2, 3, 4], "u_texture": 3, "u_unused": 9})
        assert program["u_count"].value == 7 and program["u_on"].value == 1 and program["u_mask"].value == 5
        assert program["u_gain"].value == 0.25 and program["u_texture"].value == 3
        assert list(program["u_types"].value) == [1, 2, 3]   # trimmed to the array's length
    finally:
        program.release()


class DroppedUniform:
    """A program as seen after the compiler dropped `name`: absent from `in`,
    KeyError on lookup, like moderngl. Everything else is the real program."""

    def __init__(self, program, name: str):
        self._program, self._name = program, name

    def __contains__(self, name):
        return name != self._name and name in self._program

    def __getitem__(self, name):
        if name == self._name:
            raise KeyError(name)
        return self._program[name]

    def __getattr__(self, attribute):
        return getattr(self._program, attribute)


@pytest.fixture
def drawing(gl_context):
    renderer, target = Renderer(gl_context), OffscreenTarget(gl_context, *SIZE)
    yield renderer, target
    renderer.release()
    target.release()


@pytest.mark.parametrize("dropped", ["u_left", "u_right", "u_split", "u_line_width"])
def test_the_wipe_draws_with_an_int_uniform_dropped(drawing, dropped):
    renderer, target = drawing
    wipe = Wipe(renderer)
    try:
        wipe.program = DroppedUniform(wipe.program, dropped)
        wipe.draw(SCENE, ("flat", "phong"), 0.5, target.framebuffer, target.viewport)
        assert target.read().std() > 1   # the pictures were drawn
    finally:
        wipe.release()


@pytest.mark.parametrize("dropped", ["u_scale", "u_lut", "u_current_depth"])
def test_the_error_map_draws_with_an_int_uniform_dropped(drawing, dropped):
    renderer, target = drawing
    error_map = ErrorMap(renderer)
    try:
        error_map.update(SCENE.with_(shading="gouraud"), SIZE)
        error_map.program = DroppedUniform(error_map.program, dropped)
        error_map.draw(target.framebuffer, target.viewport, 4)
        assert target.read().std() > 1
    finally:
        error_map.release()


def test_both_overlays_draw_with_the_cone_switch_dropped(gl_context, drawing):
    renderer, target = drawing
    light_overlay, probe_overlay = LightOverlay(gl_context, renderer.programs), ProbeOverlay(
        gl_context, renderer.programs)
    try:
        mesh = renderer.prepared_mesh(SCENE.mesh)
        matrices = FrameMatrices.of(SCENE, mesh, *SIZE)
        probe = probe_pixel(SCENE, mesh, *SIZE, SIZE[0] // 2, SIZE[1] // 2)
        assert probe is not None
        for overlay in (light_overlay, probe_overlay):
            overlay.program = DroppedUniform(overlay.program, "u_is_cone")
        renderer.draw(SCENE, target.framebuffer, target.viewport)
        plain = target.read()
        light_overlay.draw(SCENE, matrices, target.framebuffer, target.viewport, selected=0)
        probe_overlay.draw(probe, matrices.projection, target.framebuffer, target.viewport)
        assert np.any(target.read() != plain)
    finally:
        light_overlay.release()
        probe_overlay.release()


def test_values_beyond_float32_upload_as_its_largest():
    """A float64 too large for float32 is clamped, not cast to ±inf (inf · 0 is NaN on the GPU)."""
    uploaded = np.frombuffer(as_float32([1e300, -1e300, 3.5]), dtype=np.float32)
    largest = np.finfo(np.float32).max
    assert uploaded.tolist() == [largest, -largest, 3.5]
