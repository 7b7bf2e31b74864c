"""What each light type has, in one table: every place that asks "does this
light sit somewhere, point somewhere, have a cone?" reads it here instead of
comparing `light.type` with a name. The names themselves (and their order)
are app.scene.model.LIGHT_TYPES, which the validator checks a file against."""
from __future__ import annotations

from dataclasses import dataclass

from .model import LIGHT_TYPES, NO_CONE_DEG, Light


@dataclass(frozen=True)
class LightKind:
    name: str
    # A position: the light sits somewhere, is attenuated with distance, is
    # moved by the gizmo and drawn as a marker where it sits. Without one it
    # only has a direction, drawn as arrows towards the target.
    has_position: bool
    # A direction: the way the light travels (a directional light's light, a spot's axis).
    has_direction: bool
    # cutoff_deg, exponent and edge_deg act (the cone, its falloff, its soft edge).
    has_cone: bool
    glsl_function: str         # its function in app/shaders/phong.glsl
    glsl_vertex_function: str  # its per-vertex half there, for the lecture_interpolation mistake


POINT = LightKind("point", has_position=True, has_direction=False, has_cone=False,
                  glsl_function="point_light", glsl_vertex_function="point_vertex")
DIRECTIONAL = LightKind("directional", has_position=False, has_direction=True, has_cone=False,
                        glsl_function="directional_light", glsl_vertex_function="directional_vertex")
SPOT = LightKind("spot", has_position=True, has_direction=True, has_cone=True,
                 glsl_function="spot_light", glsl_vertex_function="spot_vertex")
LIGHT_KINDS = {kind.name: kind for kind in (POINT, DIRECTIONAL, SPOT)}
assert tuple(LIGHT_KINDS) == LIGHT_TYPES, "a light type without its kind"


def kind_of(light: Light) -> LightKind:
    return LIGHT_KINDS[light.type]


def type_has_cone(type_name) -> bool:
    """Whether a light of this type (a name as a file gives it, maybe not a
    valid one) takes a cone and its soft edge."""
    return isinstance(type_name, str) and type_name in LIGHT_KINDS and LIGHT_KINDS[type_name].has_cone


def has_active_cone(light: Light) -> bool:
    """A spot whose cone cuts: cutoff_deg 180 means no cone (spot factor 1, as in OpenGL)."""
    return kind_of(light).has_cone and light.cutoff_deg != NO_CONE_DEG


def has_soft_edge(light: Light) -> bool:
    """A spot with a cone and a soft edge: the one definition of when the
    cone's rim fades (the SOFT_EDGE define, cos γ, the rim drawn, the edge
    factor shown)."""
    return has_active_cone(light) and light.edge_deg > 0.0
