"""The mutation check of docs/testing.md: break each core function of
app/model, app/render, app/shaders/phong.glsl and app/scene/light_types.py in
one small way, on a temporary copy of the tree, run the tests that cover it
with -x, and say whether one failed. Not a test (pytest does not collect it):

    PYTHONPATH=$PWD python tests/mutation_check.py [NAME_PART ...]

runs every break (or those whose name holds one of the NAME_PARTs) and prints
one line each: caught (with the first failing test), SURVIVED, or NOT APPLIED
where the code has changed so that the broken text is not found once."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
REF = "tests/render/test_render_world_light.py tests/render/test_render_reference.py"
OPT = "tests/render/test_render_options.py tests/render/test_render_hard_cases.py"
FF = "tests/render/test_opengl1_fixed_function.py"
# (name, file, text, broken text, the tests that cover it)
MUTATIONS = [
 # app/model/lighting.py
 ("lighting.cos_cutoff degrees as radians", "app/model/lighting.py", "float(np.cos(np.radians(cutoff_deg)))", "float(np.cos(cutoff_deg))", REF),
 ("lighting.cos_inner cutoff+edge", "app/model/lighting.py", "np.radians(light.cutoff_deg - light.edge_deg)", "np.radians(light.cutoff_deg + light.edge_deg)", OPT),
 ("lighting.lights_in_eye_space drop translation", "app/model/lighting.py", "pos = view[:3, :3] @ pos + view[:3, 3]", "pos = view[:3, :3] @ pos", REF),
 ("lighting.lights_in_eye_space direction not rotated", "app/model/lighting.py", "            d = view[:3, :3] @ d\n", "", REF),
 ("lighting.lights_in_eye_space direction not normalised", "app/model/lighting.py", "d / norm if norm > 0 else d", "d", REF),
 ("lighting.lights_in_eye_space camera lights moved too", "app/model/lighting.py", 'if light.space == "world":', 'if light.space in ("world", "camera"):', REF),
 ("lighting.pow0 0**0 special case dropped", "app/model/lighting.py", "    if alpha == 0.0:\n        return np.ones_like(x)\n", "", "tests/render/test_render_hard_cases.py tests/model/test_probe.py " + OPT),
 ("lighting.unit_or divides by squared length", "app/model/lighting.py", "v / np.where(ok, length, 1.0)", "v / np.where(ok, length * length, 1.0)", REF),
 ("lighting.valid_normals always renormalises", "app/model/lighting.py", "if renormalize else 1.0", "if True else 1.0", OPT),
 ("lighting.valid_normals finite rows kept", "app/model/lighting.py", "finite = np.all(np.isfinite(N), axis=-1)", "finite = np.ones(N.shape[0], dtype=bool)", "tests/model/test_model_core.py tests/render/test_render_hard_cases.py"),
 ("lighting.edge_factor linear instead of smoothstep", "app/model/lighting.py", "return t * t * (3.0 - 2.0 * t)", "return t", OPT),
 ("lighting.spot_terms cos_theta sign flip", "app/model/lighting.py", "cos_theta = -L @ eye_light.direction", "cos_theta = L @ eye_light.direction", REF),
 ("lighting.spot_terms exponent dropped", "app/model/lighting.py", "return edge * pow0(np.maximum(cos_theta, 0.0), light.exponent), edge", "return edge, edge", REF),
 ("lighting.light_vector directional sign flip", "app/model/lighting.py", "L = np.broadcast_to(-eye_light.direction, P.shape)", "L = np.broadcast_to(eye_light.direction, P.shape)", REF),
 ("lighting.light_vector quadratic term c*d", "app/model/lighting.py", "a + b * d + c * d * d", "a + b * d + c * d", REF),
 ("lighting.surface_terms R without factor 2", "app/model/lighting.py", "R = 2.0 * N * n_dot_l[:, None] - L", "R = N * n_dot_l[:, None] - L", REF),
 ("lighting.surface_terms H = L - V", "app/model/lighting.py", "H = unit_or(L + V, N)", "H = unit_or(L - V, N)", OPT + " " + FF),
 ("lighting.surface_terms specular not cut at N.L<=0", "app/model/lighting.py", "else n_dot_l > 0.0", "else has_normal", REF),
 ("lighting.surface_terms ambient attenuated ignored", "app/model/lighting.py", '"ambient": att_spot[:, None] * ambient if lighting.ambient_attenuated else ambient', '"ambient": ambient', OPT + " " + FF),
 ("lighting.surface_terms diffuse not clamped", "app/model/lighting.py", "np.maximum(n_dot_l, 0.0)[:, None]", "n_dot_l[:, None]", REF),
 ("lighting.constant_terms global ambient dropped", "app/model/lighting.py", "return np.add(material.emission, np.multiply(material.ambient, lighting.global_ambient))", "return np.asarray(material.emission, dtype=np.float64)", OPT + " " + FF),
 ("lighting.view_vectors V = +P", "app/model/lighting.py", "return unit_or(-P, N)", "return unit_or(P, N)", REF),
 ("lighting.view_vectors infinite viewer -z", "app/model/lighting.py", "np.array([0.0, 0.0, 1.0]), P.shape)", "np.array([0.0, 0.0, -1.0]), P.shape)", OPT + " " + FF),
 ("lighting.shade no_renormalize inverted", "app/model/lighting.py", 'renormalize="no_renormalize" not in mistakes)', 'renormalize="no_renormalize" in mistakes)', REF),
 ("lighting.final_colour no lower clamp", "app/model/lighting.py", "return np.clip(intensity, 0.0, 1.0)", "return np.minimum(intensity, 1.0)", "tests/model/test_model_core.py " + "tests/render/test_render_hard_cases.py " + REF),
 ("lighting.to_8bit floor not round", "app/model/lighting.py", "return np.round(255.0 * final_colour(colour)).astype(np.uint8)", "return (255.0 * final_colour(colour)).astype(np.uint8)", "tests/model/test_model_core.py " + "tests/model/test_probe.py tests/model/test_probe_options.py tests/ui/analysis/test_analysis_probe.py tests/render/test_render_output.py"),
 # app/model/output.py
 ("output.srgb_encode gamma 2.2", "app/model/output.py", "1.0 / 2.4", "1.0 / 2.2", "tests/render/test_render_output.py tests/model/test_probe_options.py " + OPT),
 ("output.srgb_encode linear slope", "app/model/output.py", "12.92 * x", "12.0 * x", "tests/render/test_render_output.py tests/model/test_probe_options.py " + OPT),
 ("output.bayer_matrix swapped offsets", "app/model/output.py", "[[4 * b, 4 * b + 2], [4 * b + 3, 4 * b + 1]]", "[[4 * b, 4 * b + 3], [4 * b + 2, 4 * b + 1]]", "tests/render/test_render_output.py tests/model/test_probe_options.py"),
 ("output.dithered_8bit rows/cols swapped", "app/model/output.py", "offset = (bayer_matrix(8)[j % 8, i % 8] + 0.5) / 64.0", "offset = (bayer_matrix(8)[i % 8, j % 8] + 0.5) / 64.0", "tests/render/test_render_output.py tests/model/test_probe_options.py"),
 ("output.written_levels_at no 0.5 in offset", "app/model/output.py", "offset = (bayer_matrix(8)[row % 8, column % 8] + 0.5) / 64.0", "offset = bayer_matrix(8)[row % 8, column % 8] / 64.0", "tests/model/test_model_core.py " + "tests/model/test_probe_options.py tests/ui/analysis/test_analysis_probe.py tests/render/test_render_output.py"),
 # app/model/transforms.py
 ("transforms.look_at side = up x forward", "app/model/transforms.py", "side = _unit(cross3(forward, np.asarray(up, dtype=np.float64)))", "side = _unit(cross3(np.asarray(up, dtype=np.float64), forward))", "tests/model/test_transforms.py"),
 ("transforms.look_at translation sign", "app/model/transforms.py", "view[:3, 3] = -view[:3, :3] @ eye", "view[:3, 3] = view[:3, :3] @ eye", "tests/model/test_transforms.py"),
 ("transforms.perspective drops factor 2", "app/model/transforms.py", "proj[2, 3] = 2.0 * far * near / (near - far)", "proj[2, 3] = far * near / (near - far)", "tests/model/test_transforms.py"),
 ("transforms.perspective fov not halved", "app/model/transforms.py", "f = 1.0 / np.tan(np.radians(fov_y_deg) / 2.0)", "f = 1.0 / np.tan(np.radians(fov_y_deg))", "tests/model/test_transforms.py " + REF),
 ("transforms.model_matrix rotation order x.y.z", "app/model/transforms.py", "return translate @ rz @ ry @ rx @ scale", "return translate @ rx @ ry @ rz @ scale", "tests/model/test_transforms.py"),
 ("transforms.model_matrix scale before translate swapped", "app/model/transforms.py", "return translate @ rz @ ry @ rx @ scale", "return scale @ translate @ rz @ ry @ rx", "tests/model/test_transforms.py"),
 ("transforms._rotation sign flip", "app/model/transforms.py", "rot[i, i], rot[i, j], rot[j, i], rot[j, j] = c, -s, s, c", "rot[i, i], rot[i, j], rot[j, i], rot[j, j] = c, s, -s, c", "tests/model/test_transforms.py"),
 ("transforms.normal_matrix no transpose", "app/model/transforms.py", "inv_t = np.linalg.inv(model_view[:3, :3]).T", "inv_t = np.linalg.inv(model_view[:3, :3])", "tests/model/test_transforms.py"),
 ("transforms.transform_points w not divided", "app/model/transforms.py", "    return homo / w[:, None]", "    return homo", "tests/model/test_transforms.py"),
 ("transforms.cross3 component sign", "app/model/transforms.py", "a[2] * b[0] - a[0] * b[2]", "a[0] * b[2] - a[2] * b[0]", "tests/model/test_transforms.py"),
 # app/model/raycast.py
 ("raycast.pixel_rays no half-pixel", "app/model/raycast.py", "x_ndc = 2.0 * (i + 0.5) / width - 1.0", "x_ndc = 2.0 * i / width - 1.0", REF),
 ("raycast.pixel_rays y not flipped", "app/model/raycast.py", "y_ndc = 1.0 - 2.0 * (j + 0.5) / height", "y_ndc = 2.0 * (j + 0.5) / height - 1.0", REF),
 ("raycast.pixel_rays aspect dropped", "app/model/raycast.py", "x_ndc * half_h * width / height", "x_ndc * half_h", REF),
 ("raycast.nearest_hits far plane ignored", "app/model/raycast.py", "(t >= near) & (t <= far)", "(t >= near)", "tests/model/test_model_core.py tests/render/test_render_hard_cases.py " + REF),
 ("raycast.surface_hits front test flipped", "app/model/raycast.py", "front = np.einsum(\"ij,ij->i\", on_screen, points) < 0.0", "front = np.einsum(\"ij,ij->i\", on_screen, points) > 0.0", REF),
 ("raycast.eye_normals mistake matrix swapped", "app/model/raycast.py", "matrix = model_view[:3, :3] if model_view_normals else normal_matrix(model_view)", "matrix = normal_matrix(model_view) if model_view_normals else model_view[:3, :3]", REF),
 ("raycast.screen_barycentrics u/v swapped", "app/model/raycast.py", "return np.stack([1.0 - u - v, u, v], axis=1)\n\n\ndef _shade_hits", "return np.stack([1.0 - u - v, v, u], axis=1)\n\n\ndef _shade_hits", OPT),
 ("raycast._shade_hits flat uses first corner", "app/model/raycast.py", "centroid = hits.eye_vertices[faces].mean(axis=1)", "centroid = hits.eye_vertices[faces[:, 0]]", REF),
 # app/model/interpolation.py
 ("interpolation.shade_gouraud colours not clamped", "app/model/interpolation.py", "corners = [final_colour(shade(", "corners = [(shade(", REF),
 ("interpolation.shade_phong normals not flipped", "app/model/interpolation.py", "normals = hits.side * interpolate(bary, hits.vertex_normals[hits.faces])", "normals = interpolate(bary, hits.vertex_normals[hits.faces])", REF),
 ("interpolation.lecture_phong R not normalised", "app/model/interpolation.py", "mistakes, normalize_r=True)", "mistakes, normalize_r=False)", OPT),
 ("interpolation.lecture_phong V per fragment", "app/model/interpolation.py", "view = interpolate(bary, unit_or(-P, N).reshape(shape))", "view = unit_or(-interpolate(bary, P.reshape(shape)), normal)", OPT),
 # app/model/probe.py / probe_arrows / sphere
 ("probe._evaluate world position without translation", "app/model/probe.py", "to_world[:3, :3] @ point + to_world[:3, 3]", "to_world[:3, :3] @ point", "tests/model/test_probe.py tests/ui/analysis/test_analysis_probe.py"),
 ("probe._evaluate total misses constant", "app/model/probe.py", "total = constant_terms(m, lighting).copy()", "total = np.zeros(3)", "tests/model/test_probe.py tests/ui/analysis/test_analysis_probe.py"),
 ("probe_arrows.eye_to_pixel y not flipped", "app/model/probe_arrows.py", "(1.0 - y_ndc) * 0.5 * height", "(1.0 + y_ndc) * 0.5 * height", "tests/ui/analysis/test_analysis_probe.py tests/model/test_probe.py"),
 ("probe_arrows.arrow R replaced by L", "app/model/probe_arrows.py", 'Arrow("R" + suffix, P, light.R, COLOURS["R"])', 'Arrow("R" + suffix, P, light.L, COLOURS["R"])', "tests/ui/analysis/test_analysis_probe.py tests/model/test_probe.py"),
 ("sphere.sphere_hits discriminant 2ac", "app/model/sphere.py", "disc = b * b - 4.0 * a * c", "disc = b * b - 2.0 * a * c", "tests/render/test_render_properties.py"),
 ("sphere.render_sphere_truth no two-sided flip", "app/model/sphere.py", "normals = np.where(facing_away[:, None], -normals, normals)", "normals = normals", "tests/model/test_model_core.py " + "tests/render/test_render_properties.py"),
 # app/render
 ("frame.FrameMatrices view@model swapped", "app/render/frame.py", "model_view = view @ model_matrix(scene.transform) @ mesh.to_object", "model_view = model_matrix(scene.transform) @ view @ mesh.to_object", REF),
 ("frame.constant_terms light ambient summed twice/never", "app/render/frame.py", "    if not lighting.ambient_attenuated:\n        constant", "    if lighting.ambient_attenuated:\n        constant", REF),
 ("frame.light_uniforms diffuse uses specular", "app/render/frame.py", '"u_light_diffuse": [np.multiply(m.diffuse, l.diffuse)', '"u_light_diffuse": [np.multiply(m.diffuse, l.specular)', REF),
 ("frame.light_uniforms no-cone marker dropped", "app/render/frame.py", "[NO_CONE_COS if l.cutoff_deg == NO_CONE_DEG else cos_cutoff(l.cutoff_deg)", "[cos_cutoff(l.cutoff_deg)", OPT + " " + REF),
 ("frame.frame_uniforms front sign flipped", "app/render/frame.py", '"u_front_sign": -1.0 if mirrors(matrices.model_view) else 1.0', '"u_front_sign": 1.0', REF),
 ("frame.cull_mode wrong face under mirror", "app/render/frame.py", 'return "front" if mirrors(matrices.model_view) else "back"', 'return "back"', REF),
 ("frame._near_reach ignores width", "app/render/frame.py", "np.sqrt(1.0 + half_h ** 2 + half_w ** 2)", "np.sqrt(1.0 + half_h ** 2)", "tests/render/test_render_hard_cases.py tests/render/test_render_variants.py " + REF),
 ("frame.clear_colour not encoded", "app/render/frame.py", "encode_output(np.asarray(scene.background, dtype=np.float64),\n                                                 scene.lighting.output)", "np.asarray(scene.background, dtype=np.float64)", "tests/render/test_render_output.py " + OPT),
 ("uniforms.column_major not transposed", "app/render/uniforms.py", "np.asarray(matrix, dtype=np.float64).T)", "np.asarray(matrix, dtype=np.float64))", "tests/render/test_render_uniforms.py " + REF),
 ("uniforms.as_float32 no clip", "app/render/uniforms.py", "np.clip(array, -FLOAT32_MAX, FLOAT32_MAX).astype(np.float32)", "array.astype(np.float32)", "tests/render/test_render_uniforms.py tests/render/test_render_hard_cases.py"),
 ("uniforms.written_values no trim", "app/render/uniforms.py", "value = value[:uniform.array_length]", "pass", "tests/render/test_render_uniforms.py tests/render/test_render_variants.py " + REF),
 ("uniforms._packed ints as float", "app/render/uniforms.py", 'if kind in "iI":', 'if kind in "I":', "tests/render/test_render_uniforms.py tests/render/test_render_output.py tests/accuracy/test_analysis_error.py"),
 ("readback.rows_top_first no flip", "app/render/readback.py", "reshape(shape)[::-1].copy()", "reshape(shape).copy()", "tests/render/test_render_readback.py " + REF),
 ("variant.option_defines soft edge ignores cone", "app/render/variant.py", '"SOFT_EDGE": any(has_soft_edge(l) for l in scene.lights)', '"SOFT_EDGE": any(l.edge_deg > 0.0 for l in scene.lights)', "tests/render/test_render_variants.py tests/render/test_render_options.py tests/scene/test_scene_light_types.py"),
 ("light_types.has_soft_edge omits the no-cone check", "app/scene/light_types.py", "return has_active_cone(light) and light.edge_deg > 0.0", "return kind_of(light).has_cone and light.edge_deg > 0.0", "tests/scene/test_scene_light_types.py " + OPT),
 ("light_types.has_active_cone ignores the type", "app/scene/light_types.py", "return kind_of(light).has_cone and light.cutoff_deg != NO_CONE_DEG", "return light.cutoff_deg != NO_CONE_DEG", REF),
 ("light_types.DIRECTIONAL given a position", "app/scene/light_types.py", 'DIRECTIONAL = LightKind("directional", has_position=False', 'DIRECTIONAL = LightKind("directional", has_position=True', REF),
 ("light_types.SPOT drawn by point_light", "app/scene/light_types.py", 'glsl_function="spot_light"', 'glsl_function="point_light"', REF),
 ("light_types.type_has_cone true for point", "app/scene/light_types.py", "and LIGHT_KINDS[type_name].has_cone", "and LIGHT_KINDS[type_name].name != 'directional'", "tests/scene/test_scene_light_types.py tests/scene/test_scene_save.py tests/sweep/test_sweep.py"),
 ("transforms.mirrors sign inverted", "app/model/transforms.py", "return bool(sign < 0.0)", "return bool(sign > 0.0)", "tests/model/test_transforms.py " + REF),
 ("variant.light_sum off-by-one index", "app/render/variant.py", 'f"{fn}({i}, P, N, V)"', 'f"{fn}({min(i + 1, len(functions) - 1)}, P, N, V)"', REF),
 ("variant.defines HAS_ type sorted wrong (first only)", "app/render/variant.py", "for kind in sorted(set(self.light_types)):", "for kind in sorted(set(self.light_types))[:1]:", "tests/render/test_render_variants.py " + REF),
 ("variant.lecture_vertex wrong varying index", "app/render/variant.py", 'v_to_light[{i}]);"', 'v_to_light[0]);"', OPT),
 ("draw_order.cache_order vertex remap inverted", "app/render/draw_order.py", "vertices[new_index[kept]] = kept", "vertices[:len(kept)] = kept", "tests/render/test_draw_order.py"),
 ("draw_order.index_dtype off-by-one", "app/render/draw_order.py", "return np.uint16 if vertex_count <= MAX_SHORT_INDEX_VERTICES else np.uint32", "return np.uint16 if vertex_count <= MAX_SHORT_INDEX_VERTICES + 1 else np.uint32", "tests/render/test_draw_order.py"),
 ("gpu_mesh.GpuMesh never reorders / reorders at first draw", "app/render/gpu_mesh.py", "REORDER_AT_DRAW = 2", "REORDER_AT_DRAW = 1", "tests/render/test_draw_order.py"),
 ("screen_box.projected_box margin dropped", "app/render/screen_box.py", "x0 = max(0, math.floor((x_min + 1.0) / 2.0 * width) - MARGIN_PX)", "x0 = max(0, math.floor((x_min + 1.0) / 2.0 * width))", "tests/render/test_render_small_parts.py " + "tests/render/test_render_screen_box.py"),
 ("screen_box.ball_outside radius ignored", "app/render/screen_box.py", "reach = radius * (1.0 + 1e-9) + 1e-12", "reach = 1e-12", "tests/render/test_render_screen_box.py"),
 ("screen_box.enclosing_points last row off by one", "app/render/screen_box.py", "for x in (first, last + 1)", "for x in (first, last)", "tests/render/test_render_screen_box.py"),
 ("screen_box.union ignores b's width", "app/render/screen_box.py", "x1, y1 = max(a[0] + a[2], b[0] + b[2])", "x1, y1 = max(a[0] + a[2], b[0])", "tests/render/test_render_screen_box.py"),
 ("overlay._eye_pose direction translated", "app/render/overlay.py", "_through(rows, direction, translate=False)", "_through(rows, direction)", "tests/render/test_render_small_parts.py " + "tests/render/test_render_screen_box.py tests/render/test_render_uniforms.py"),
 ("overlay.light_shapes rim uses cutoff+edge", "app/render/overlay.py", "inner = math.radians(light.cutoff_deg - light.edge_deg)", "inner = math.radians(light.cutoff_deg + light.edge_deg)", "tests/render/test_render_small_parts.py " + "tests/render/test_render_screen_box.py tests/render/test_render_uniforms.py"),
 ("wipe.split_column floor", "app/render/wipe.py", "return max(0, min(width, round(split * width)))", "return max(0, min(width, int(split * width)))", "tests/render/test_render_small_parts.py " + "tests/render/test_render_uniforms.py"),
 ("error_map.measure covered uses one side", "app/render/error_map.py", "        covered = self.current.covered() & self.reference.covered()\n        self.stats", "        covered = self.current.covered()\n        self.stats", "tests/accuracy/test_analysis_error.py"),
 ("texture_target.covered <= 1", "app/render/texture_target.py", "return self.read_depth() < 1.0", "return self.read_depth() <= 1.0", "tests/accuracy/test_analysis_error.py tests/render/test_render_readback.py"),
 ("renderer._set_state depth func <=", "app/render/renderer.py", 'self.ctx.depth_func = "<"', 'self.ctx.depth_func = ">"', REF),
 ("renderer._write_frame cache key misses scene", "app/render/renderer.py", "key = (scene, viewport, id(mesh), write_uniforms, program)", "key = (viewport, id(mesh), write_uniforms, program)", "tests/render/test_render_variants.py tests/render/test_render_uniforms.py " + REF),
 ("programs.prelude defines unsorted/dropped last", "app/render/programs.py", 'lines += [f"#define {key} {value}" for key, value in sorted(defines.items())]', 'lines += [f"#define {key} {value}" for key, value in sorted(defines.items())[:-1]]', "tests/render/test_render_variants.py " + REF),
 ("targets.read no resolve", "app/render/targets.py", "        if resolve:\n            self.resolve()\n", "", "tests/render/test_render_readback.py tests/render/test_render_output.py tests/render/test_render_contexts.py"),
 ("lab.with_lighting resume line off by one", "app/render/lab.py", "guard(number + 1)]", "guard(number)]", "tests/render/test_render_small_parts.py " + "tests/render/test_render_lab.py"),
 # GLSL
 ("phong.glsl attenuation c*d", "app/shaders/phong.glsl", "abc.x + abc.y * d + abc.z * d * d", "abc.x + abc.y * d + abc.z * d", REF),
 ("phong.glsl R without 2", "app/shaders/phong.glsl", "    vec3 R = 2.0 * N * n_dot_l - L;  // unit", "    vec3 R = N * n_dot_l - L;  // unit", REF),
 ("phong.glsl blinn H = L - V", "app/shaders/phong.glsl", "vec3 h = L + V;", "vec3 h = L - V;", OPT + " " + FF),
 ("phong.glsl spot >= to >", "app/shaders/phong.glsl", "return cos_theta >= cos_cutoff ? pow0", "return cos_theta > cos_cutoff + 0.01 ? pow0", REF),
 ("phong.glsl smoothstep linear", "app/shaders/phong.glsl", "edge = t * t * (3.0 - 2.0 * t);", "edge = t;", OPT),
 ("phong.glsl V = +P", "app/shaders/phong.glsl", "-P / p_length : N;", "P / p_length : N;", REF),
 ("phong.glsl no renormalise", "app/shaders/phong.glsl", "    vec3 N = n / n_length;\n", "    vec3 N = n;\n", REF),
 ("phong.glsl ambient clamp lost", "app/shaders/phong.glsl", "|| isinf(n_length)) return clamp(u_ambient, 0.0, 1.0);", "|| isinf(n_length)) return u_ambient;", "tests/render/test_render_hard_cases.py " + OPT),
]


def run(name: str, path: str, old: str, new: str, tests: str, copy: Path) -> tuple[str, str]:
    target = copy / path
    original = target.read_text(encoding="utf-8")
    if original.count(old) != 1:
        return "NOT APPLIED", f"text found {original.count(old)} times"
    target.write_text(original.replace(old, new), encoding="utf-8")
    try:
        env = dict(os.environ, PYTHONPATH=str(copy), PYTHONDONTWRITEBYTECODE="1")
        done = subprocess.run([sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *tests.split()],
                              cwd=copy, env=env, capture_output=True, text=True)
    finally:
        target.write_text(original, encoding="utf-8")
    failed = [line.split(" ", 1)[1] for line in done.stdout.splitlines() if line.startswith(("FAILED ", "ERROR "))]
    if done.returncode == 1 and failed:
        return "caught", failed[0]
    return ("SURVIVED" if done.returncode == 0 else f"rc={done.returncode}"), done.stdout[-200:]


def main(parts: list[str]) -> int:
    with tempfile.TemporaryDirectory(prefix="mutation-check-") as scratch:
        copy = Path(scratch) / "tree"
        shutil.copytree(ROOT, copy, ignore=shutil.ignore_patterns(".git", "__pycache__", ".venv", "*.egg-info"))
        survived = 0
        for name, path, old, new, tests in MUTATIONS:
            if parts and not any(p in name for p in parts):
                continue
            status, where = run(name, path, old, new, tests, copy)
            survived += status != "caught"
            print(f"{status:12} {name}: {where.strip()}", flush=True)
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
