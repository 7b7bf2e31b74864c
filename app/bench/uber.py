"""The one program that holds every feature (app/shaders/mesh_uber.glsl), drawn
with the same meshes, uniforms and GL state as the specialised variants."""
from __future__ import annotations

import moderngl
import numpy as np

from app.render.renderer import Renderer
from app.render.variant import light_sum
from app.render.uniforms import as_float32
from app.scene.model import LIGHT_TYPES, MAX_LIGHTS, SHADING_MODES, Scene

UBER_DEFINES = {"NUM_LIGHTS": str(MAX_LIGHTS), "HAS_POINT": "1", "HAS_DIRECTIONAL": "1",
                "HAS_SPOT": "1", "LIGHT_SUM(P, N, V)": light_sum(["uber_light"] * MAX_LIGHTS)}


def uber_program(renderer: Renderer) -> moderngl.Program:
    """The uber program, compiled once in the renderer's program cache."""
    return renderer.programs.get("mesh_uber", UBER_DEFINES, geometry=True)


def switch_uniforms(scene: Scene) -> dict[str, list[int]]:
    """The integer uniforms that stand in for the variant's #defines."""
    return {"u_shading": [SHADING_MODES.index(scene.shading)],
            "u_two_sided": [int(scene.two_sided)],
            "u_num_lights": [len(scene.lights)],
            "u_light_type": [LIGHT_TYPES.index(light.type) for light in scene.lights]}


def _padded(data: bytes, uniform) -> bytes:
    """Per-light arrays hold the scene's lights; the rest of the 8 slots are zero."""
    size = uniform.array_length * uniform.element_size
    return data[:size].ljust(size, b"\0")


def write_uber_uniforms(program: moderngl.Program, scene: Scene, uniforms: dict) -> None:
    """The frame's uniforms (as float32) plus the switches (as int32); names the
    compiler dropped are skipped."""
    for uniform, value in _present(program, uniforms):
        uniform.write(_padded(as_float32(value), uniform))
    for uniform, value in _present(program, switch_uniforms(scene)):
        uniform.write(_padded(np.asarray(value, np.int32).tobytes(), uniform))


def _present(program: moderngl.Program, values: dict):
    """(uniform, value) for each name the program has. Not `name in program`:
    Program has no __contains__, so that walks every member (render/uniforms.py)."""
    for name, value in values.items():
        try:
            uniform = program[name]
        except KeyError:
            continue
        yield uniform, value


def draw_uber(renderer: Renderer, scene: Scene, target: moderngl.Framebuffer,
              viewport: tuple[int, int, int, int]) -> None:
    """Renderer.draw with the uber program in place of the scene's variant."""
    renderer.draw_with(uber_program(renderer), lambda program, uniforms: write_uber_uniforms(program, scene, uniforms),
                       scene, target, viewport)
