"""Strict conversion of a parsed scene (JSON object) into the Scene dataclasses.

Every field is optional and defaults to the dataclass default (which is the
spec's example scene). Each section is read by a table of field readers;
checks that involve more than one field follow the table.
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

from .checks import (Where, check_file_name, choice, number, read_bool, read_list, read_record,
                     read_string, read_whole, vec3)
from .geometry import is_zero, parallel, subtract
from .light_types import kind_of
from .lighting import read_lighting
from .materials import material_from_value
from .model import (LIGHT_SPACES, LIGHT_TYPES, MAX_LIGHTS, NO_CONE_DEG, SHADING_MODES, Camera,
                    ImageSize, Light, MeshSpec, Scene, Transform)

DEFAULT_MAX_SIZE = 16384  # the caller passes the GL maximum framebuffer size when known
BUILTIN_PREFIX = "builtin:"

_NON_NEGATIVE = (lambda x: x >= 0.0, "a number >= 0")
_POSITIVE = (lambda x: x > 0.0, "a number > 0")
_UNIT = (lambda x: 0.0 <= x <= 1.0, "a number in [0, 1]")


def _valid_cutoff(deg: float) -> bool:
    return 0.0 < deg <= 90.0 or deg == NO_CONE_DEG


def read_mesh_source(value: Any, where: Where, base_dir: Path) -> str:
    """A built-in name kept as written, or a file path made absolute."""
    source = read_string(value, where)
    if source.startswith(BUILTIN_PREFIX):
        if source == BUILTIN_PREFIX:
            where.fail('expected "builtin:NAME", got "builtin:"')
        return source  # the mesh loader knows the built-in names
    if not source:
        where.fail("expected a mesh file path (.obj, .ply, .stl, .off, .gltf, .glb) or builtin:NAME, got an empty string")
    check_file_name(source, where)
    # abspath, not resolve(): keep symlinked folders as the user named them.
    return os.path.abspath(base_dir / source)


def read_mesh(value: Any, where: Where, base_dir: Path) -> MeshSpec:
    return read_record(value, where, MeshSpec, {
        "source": lambda v, w: read_mesh_source(v, w, base_dir),
        "normalize": read_bool,
        "crease_angle_deg": number(lambda x: 0.0 <= x <= 180.0, "a number in [0, 180]"),
    })


# The GPU draws in float32, which holds at most 3.4e38: a larger scale makes
# the model-view matrix infinite there, and the mesh vanishes (or worse).
MAX_SCALE = 1e38
# The depth buffer's 24 bits: a point at distance d from the eye gets the
# depth 1 - near / d (far barely matters), which rounds to the clear value
# 1.0 of "nothing drawn" once d passes about near * 2**24: there the mesh
# vanishes. Measured: the teapot 3 away is whole at near 1e-6, half gone at
# 1e-7, gone at 1e-8, whatever far is (0.01 with far 1e300 draws exactly).
DEPTH_STEPS = 2.0 ** 24


# The smallest normal float32 (2**-126): a scale below it is zero on the GPU
# (or a denormal that GPUs flush to zero), so the model matrix drawn with is
# not invertible there: the mesh collapses and only ambient light is left
# (a scale of 1e-320 rendered so, issue 20).
MIN_SCALE = 2.0 ** -126


def _valid_scale(x: float) -> bool:
    # A zero scale collapses the mesh and makes the normal matrix singular.
    return MIN_SCALE <= abs(x) <= MAX_SCALE


def read_transform(value: Any, where: Where) -> Transform:
    return read_record(value, where, Transform, {
        "translate": vec3(),
        "rotate_deg": vec3(),
        "scale": vec3(_valid_scale, f"a number of either sign from {MIN_SCALE:.8g} to {MAX_SCALE:g} in size "
                                    "(the GPU's float32 holds no more than 3.4e+38, and a smaller scale "
                                    "makes a matrix it cannot invert)"),
    })


def read_camera(value: Any, where: Where) -> Camera:
    camera: Camera = read_record(value, where, Camera, {
        "eye": vec3(), "target": vec3(), "up": vec3(),
        "fov_y_deg": number(lambda x: 0.0 < x < 180.0, "a number in (0, 180)"),
        "near": number(*_POSITIVE), "far": number(*_POSITIVE),
    })
    _check_camera(camera, where)
    return camera


def _check_camera(camera: Camera, where: Where) -> None:
    if not camera.far > camera.near:
        where.key("far").fail(f"expected a number > near ({camera.near!r}), got {camera.far!r}")
    reach = math.dist(camera.eye, camera.target)
    if math.isfinite(reach) and reach > camera.near * DEPTH_STEPS:
        where.key("near").fail(f"expected a number at least |target - eye| / 2^24 ({reach / DEPTH_STEPS!r}: "
                               f"a 24-bit depth buffer tells nothing {reach!r} away from the background "
                               f"with a nearer near plane), got {camera.near!r}")
    if camera.eye == camera.target:
        where.key("target").fail("must differ from camera.eye")
    view = subtract(camera.target, camera.eye)
    if not all(map(math.isfinite, view)):
        where.key("target").fail("too far from camera.eye (target - eye overflows)")
    if parallel(camera.up, view):
        where.key("up").fail("must not be zero or parallel to the view direction (target - eye)")


def read_light(value: Any, where: Where) -> Light:
    light: Light = read_record(value, where, Light, {
        "type": choice(LIGHT_TYPES), "space": choice(LIGHT_SPACES),
        "position": vec3(), "direction": vec3(),
        "ambient": vec3(*_NON_NEGATIVE), "diffuse": vec3(*_NON_NEGATIVE),
        "specular": vec3(*_NON_NEGATIVE), "attenuation": vec3(*_NON_NEGATIVE),
        "cutoff_deg": number(_valid_cutoff, "a number in (0, 90] or exactly 180"),
        "exponent": number(*_NON_NEGATIVE),
        "edge_deg": number(*_NON_NEGATIVE),
    })
    _check_edge(light, value, where)
    if is_zero(light.attenuation):
        where.key("attenuation").fail("must not be all zero (the light would be infinitely bright)")
    if kind_of(light).has_direction and is_zero(light.direction):
        where.key("direction").fail(f"a {light.type} light needs a non-zero direction")
    return light


def _check_edge(light: Light, value: Any, where: Where) -> None:
    """edge_deg only on a spot light, from 0 to its cutoff_deg."""
    if "edge_deg" not in value:
        return
    if not kind_of(light).has_cone:
        where.key("edge_deg").fail(f"only a spot light has a soft edge (this light is {light.type})")
    if light.edge_deg > light.cutoff_deg:
        where.key("edge_deg").fail(f"expected a number from 0 to cutoff_deg ({light.cutoff_deg!r}), "
                                   f"got {light.edge_deg!r}")


def read_lights(value: Any, where: Where) -> tuple[Light, ...]:
    items = read_list(value, where, range(1, MAX_LIGHTS + 1), f"a list of 1 to {MAX_LIGHTS} lights")
    return tuple(read_light(v, where.index(i)) for i, v in enumerate(items))


def read_image(value: Any, where: Where, max_size: int) -> ImageSize:
    expected = f"a whole number from 1 to {max_size}"
    side = lambda v, w: read_whole(v, w, lambda n: 1 <= n <= max_size, expected)  # noqa: E731
    return read_record(value, where, ImageSize, {"width": side, "height": side})


def scene_from_dict(data: Any, *, source: str = "<scene>", base_dir: str | os.PathLike | None = None,
                    max_size: int = DEFAULT_MAX_SIZE) -> Scene:
    """Validate a parsed scene and build the Scene; raise SceneError on the first problem.

    source:   what errors name as the file ('<scene>' for data not from a file).
    base_dir: folder that relative mesh and material paths are relative to
              (the scene file's folder; the cwd when None).
    max_size: the largest image width/height allowed (the GL framebuffer limit).
    """
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    return read_record(data, Where(source), Scene, {
        "format": lambda v, w: read_whole(v, w, lambda n: n == 1, "1 (the only format version)"),
        "mesh": lambda v, w: read_mesh(v, w, base),
        "transform": read_transform,
        "shading": choice(SHADING_MODES),
        "two_sided": read_bool,
        "camera": read_camera,
        "lights": read_lights,
        "material": lambda v, w: material_from_value(v, w, base),
        "lighting": read_lighting,
        "background": vec3(*_UNIT),
        "image": lambda v, w: read_image(v, w, max_size),
    })
