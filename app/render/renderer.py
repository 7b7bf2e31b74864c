"""Draws a scene into a framebuffer it is given. Owns no window: the GUI hands
it the window's context, headless code a standalone EGL one."""
from __future__ import annotations

import math
import os
from collections.abc import Callable

import moderngl

from app.accuracy.reference import coarse_spec
from app.mesh.errors import MeshError
from app.mesh.levels import cached_levels, levels_of
from app.mesh.load import load_mesh
from app.mesh.model import PreparedMesh
from app.render.frame import (FrameMatrices, background_defines, clear_colour, cull_mode, frame_uniforms,
                              output_uniforms)
from app.render.gpu_mesh import GpuMesh
from app.render.lod import Choice, choose
from app.render.programs import LIGHTING_INCLUDE, ProgramCache
from app.render.uniforms import set_uniforms, written_values
from app.render.variant import TERMS, Variant
from app.scene.model import MeshSpec, Scene


def file_identity(spec: MeshSpec) -> tuple | None:
    """What changes when a mesh file is edited (one stat); None for built-ins
    and for a file that cannot be stat'ed (load_mesh then says why). A finer
    reference surface changes with the file it is made from."""
    spec = coarse_spec(spec)
    if spec.source.startswith("builtin:"):
        return None
    try:
        st = os.stat(spec.source)
    except (OSError, ValueError):  # ValueError: a name no file can have (app.file_names)
        return None
    return (st.st_mtime_ns, st.st_size)


class Renderer:
    """Meshes uploaded once per mesh, programs compiled once per variant; a
    frame sets uniforms and draws, nothing more."""

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self.programs = ProgramCache(ctx)
        self._meshes: dict[MeshSpec, tuple[tuple | None, GpuMesh]] = {}  # spec -> (file identity, mesh)
        self._variants: dict[Variant, moderngl.Program] = {}
        # Per program: the (scene, viewport, mesh) its uniforms were last written
        # for, and that frame's cull mode. A frame that changes nothing (an idle
        # GUI frame, a benchmark) then costs no Python work beyond the draw.
        self._written: dict[int, tuple[tuple, str | None, FrameMatrices]] = {}
        self.upload_count = 0  # meshes uploaded so far: tests check sliders never re-upload
        # The shader lab's programs (app.render.lab.LightingLab) while it draws
        # the frame in place of the exact lighting function; None: the exact one.
        self.lighting_override = None
        self._background_vaos: dict[int, moderngl.VertexArray] = {}
        # Levels of detail (max_error > 0): built when first asked for (None),
        # or the caller builds them elsewhere (the window, on a worker thread):
        # then this is called with the prepared mesh whose levels are missing,
        # and frames draw the full mesh until they exist.
        self.levels_wanted: Callable[[PreparedMesh], None] | None = None
        self.last_choice: Choice | None = None  # what the last draw drew (level, triangles, bound)
        # A level every draw uses whatever its error (benchmarks and tests
        # measure each level's picture against the full mesh's); None: chosen.
        self.forced_level = None

    def gpu_mesh(self, spec: MeshSpec) -> GpuMesh:
        """The mesh on the GPU, uploaded once; reloaded when its file is edited.
        A file that fails to reload (half written, removed) keeps the mesh
        already shown, and is not read again until it changes once more."""
        identity = file_identity(spec)
        held = self._meshes.get(spec)
        if held is not None and held[0] == identity:
            return held[1]
        try:
            prepared = load_mesh(spec.source, spec.normalize, spec.crease_angle_deg)
        except MeshError:
            if held is None:
                raise
            self._meshes[spec] = (identity, held[1])
            return held[1]
        return self.adopt_mesh(spec, prepared, identity)

    def holds_mesh(self, spec: MeshSpec) -> bool:
        """Whether drawing `spec` needs no loading: uploaded, its file unchanged since."""
        held = self._meshes.get(spec)
        return held is not None and held[0] == file_identity(spec)

    def adopt_mesh(self, spec: MeshSpec, prepared: PreparedMesh, identity: tuple | None) -> GpuMesh:
        """Upload a mesh prepared elsewhere (the window reads files on a worker
        thread) as `spec`'s; `identity`: file_identity(spec) from before it was read."""
        held = self._meshes.get(spec)
        if held is not None:
            held[1].release()
            self._written.clear()  # uniforms were written for the old mesh's placement
        mesh = GpuMesh(self.ctx, prepared)
        self._meshes[spec] = (identity, mesh)
        self.upload_count += 1
        return mesh

    def prepared_mesh(self, spec: MeshSpec) -> PreparedMesh:
        return self.gpu_mesh(spec).mesh

    def program(self, variant: Variant) -> moderngl.Program:
        program = self._variants.get(variant)
        if program is None:
            program = self._variants[variant] = self.programs.get(
                "mesh", variant.defines(), geometry=variant.has_geometry_stage)
        return program

    def frame_program(self, variant: Variant) -> moderngl.Program:
        """The program `draw` uses: the shader lab's when it has one for this
        variant, else the exact one. The terms view's panes are always the
        exact model's (a lab's function has no terms to switch off)."""
        if self.lighting_override is not None and variant.terms == "sum":
            program = self.lighting_override.program(variant)
            if program is not None:
                return program
        return self.program(variant)

    def lighting_source(self, variant: Variant) -> str:
        """The text of the lighting function in `frame_program(variant)`."""
        if self.lighting_override is not None and self.lighting_override.program(variant) is not None:
            return self.lighting_override.source
        return self.programs.include(LIGHTING_INCLUDE)

    def frame_uniforms(self, scene: Scene, viewport: tuple[int, int, int, int]) -> dict:
        """Every uniform `draw(scene, …, viewport)` writes, by name, with the
        float64 value it uploads (the very values and program of the draw)."""
        matrices = self.frame_matrices(scene, viewport)
        return written_values(self.frame_program(Variant.of(scene)), frame_uniforms(scene, matrices, viewport))

    def frame_matrices(self, scene: Scene, viewport: tuple[int, int, int, int]) -> FrameMatrices:
        """The matrices `draw(scene, …, viewport)` uses: those of the last
        draw when it drew exactly this (what the window draws over the scene
        asks in every frame), else worked out."""
        mesh = self.gpu_mesh(scene.mesh)
        written = self._written.get(self.frame_program(Variant.of(scene)).glo)
        if written is not None and written[0][:3] == (scene, tuple(viewport), id(mesh)):
            return written[2]
        return FrameMatrices.of(scene, mesh.mesh, viewport[2], viewport[3])

    def draw(self, scene: Scene, target: moderngl.Framebuffer, viewport: tuple[int, int, int, int],
             terms: str = "sum", max_error: float = 0.0) -> FrameMatrices:
        """Clear `viewport` of `target` to the background and draw the scene in
        it; the matrices it drew with (what frame_matrices gives, at no cost).
        `terms`: one pane of the terms view (app.render.variant.TERMS), the
        other terms switched off by #define; "sum" is the ordinary picture.
        `max_error` > 0: the coarsest level of detail whose picture app.render.lod
        bounds within that many 8-bit levels of the full mesh's (0: the full mesh)."""
        return self.draw_with(self.frame_program(Variant.of(scene, terms)), set_uniforms, scene, target, viewport,
                              max_error)

    def draw_terms(self, scene: Scene, target: moderngl.Framebuffer,
                   viewports: tuple[tuple[int, int, int, int], ...]) -> None:
        """The terms view: pane TERMS[k] (ambient, diffuse, specular, sum) into
        viewports[k] of `target`, each pane its own program variant."""
        if len(viewports) != len(TERMS):
            raise ValueError(f"draw_terms: expected {len(TERMS)} viewports, got {len(viewports)}")
        for terms, viewport in zip(TERMS, viewports):
            self.draw(scene, target, viewport, terms)

    def draw_with(self, program: moderngl.Program, write_uniforms: Callable[[moderngl.Program, dict], None],
                  scene: Scene, target: moderngl.Framebuffer, viewport: tuple[int, int, int, int],
                  max_error: float = 0.0) -> FrameMatrices:
        """`draw` with another program (the benchmarks' all-features one) and
        its own way of writing the frame's uniforms."""
        mesh = self.gpu_mesh(scene.mesh)
        # Every level is in the full mesh's frame (same placement, bounds and
        # closedness): the uniforms and cull mode are the full mesh's.
        cull, matrices = self._write_frame(program, write_uniforms, scene, mesh, tuple(viewport))
        drawn = self._level_to_draw(scene, mesh, matrices, viewport[3], max_error)
        target.use()
        target.viewport = viewport
        self.ctx.scissor = viewport
        target.clear(*clear_colour(scene), 1.0, depth=1.0)
        self.ctx.scissor = None
        if scene.lighting.dither:
            self._draw_dithered_background(scene, viewport)
        self._set_state(cull)
        drawn.draw(program)
        return matrices

    def lod_levels(self, spec: MeshSpec) -> tuple:
        """The mesh's levels of detail, coarsest first, if built (else ()):
        each with .triangles, .distance, .normal_angle."""
        return cached_levels(self.gpu_mesh(spec).mesh) or ()

    def _level_to_draw(self, scene: Scene, mesh: GpuMesh, matrices: FrameMatrices, height: int,
                       max_error: float) -> GpuMesh:
        if self.forced_level is not None:
            self.last_choice = Choice(self.forced_level, self.forced_level.triangles, math.nan)
            return mesh.level(self.forced_level)
        levels = ()
        if max_error > 0 and self.levels_wanted is None:
            levels = levels_of(mesh.mesh)
        elif max_error > 0:
            levels = cached_levels(mesh.mesh)
            if levels is None:
                self.levels_wanted(mesh.mesh)
                levels = ()
        self.last_choice = choose(scene, levels, mesh.mesh.faces.shape[0], matrices, height, max_error)
        return mesh if self.last_choice.level is None else mesh.level(self.last_choice.level)

    def _write_frame(self, program, write_uniforms, scene: Scene, mesh: GpuMesh,
                     viewport: tuple) -> tuple[str | None, FrameMatrices]:
        """Write the frame's uniforms unless they already hold exactly these;
        (the cull mode, the frame's matrices)."""
        # The program object itself is in the key: the shader lab releases
        # programs, and GL may give a later one the same name (glo).
        key = (scene, viewport, id(mesh), write_uniforms, program)
        written = self._written.get(program.glo)
        if written is not None and written[0] == key:
            return written[1], written[2]
        matrices = FrameMatrices.of(scene, mesh.mesh, viewport[2], viewport[3])
        write_uniforms(program, frame_uniforms(scene, matrices, viewport))
        cull = cull_mode(scene, mesh.mesh, matrices)
        self._written[program.glo] = (key, cull, matrices)
        return cull, matrices

    def _draw_dithered_background(self, scene: Scene, viewport: tuple[int, int, int, int]) -> None:
        """Each background pixel dithered where it sits (a clear writes one value)."""
        program = self.programs.get("background", background_defines(scene))
        set_uniforms(program, output_uniforms(scene, tuple(viewport)))
        self.ctx.enable_only(moderngl.NOTHING)
        vao = self._background_vaos.get(program.glo)
        if vao is None:
            vao = self._background_vaos[program.glo] = self.ctx.vertex_array(program, [])
        vao.render(moderngl.TRIANGLES, vertices=3)

    def _set_state(self, cull: str | None) -> None:
        flags = moderngl.DEPTH_TEST
        if cull is not None:
            flags |= moderngl.CULL_FACE
            self.ctx.cull_face = cull
        self.ctx.enable_only(flags)
        self.ctx.front_face = "ccw"
        self.ctx.depth_func = "<"

    def forget_mesh(self, spec: MeshSpec) -> None:
        """Drop one uploaded mesh (a headless renderer's last in-memory one)."""
        held = self._meshes.pop(spec, None)
        if held is not None:
            held[1].release()
            self._written.clear()

    def forget_meshes(self) -> None:
        """Drop every uploaded mesh (e.g. when the GUI opens another file)."""
        for _, mesh in self._meshes.values():
            mesh.release()
        self._meshes.clear()
        self._written.clear()

    def release(self) -> None:
        self.forget_meshes()
        for vao in self._background_vaos.values():
            vao.release()
        self._background_vaos.clear()
        self.programs.release()
        self._variants.clear()
