"""Each light type's rules, from the one table in app/scene/light_types.py,
and the one definition of "a spot with a cone and a soft edge" that every
place using it agrees with."""
from __future__ import annotations

import re

import numpy as np
import pytest

from app.model.lighting import cos_cutoff, cos_inner
from app.model.transforms import view_matrix
from app.render.overlay import light_shapes
from app.render.programs import shader_source
from app.render.variant import Variant, option_defines
from app.scene.light_types import LIGHT_KINDS, has_active_cone, has_soft_edge, kind_of, type_has_cone
from app.scene.model import LIGHT_TYPES, Light, Scene
from app.ui.code.formula import not_formula_six
from app.ui.world.geometry import EDGE_COLOUR, light_lines


def test_every_type_has_a_kind_with_what_the_spec_gives_it():
    """Spec (scene format): `position` is unused by directional lights,
    `direction` by point lights; only a spot has a cone (cutoff, exponent, edge)."""
    assert tuple(LIGHT_KINDS) == LIGHT_TYPES
    has = {name: (k.has_position, k.has_direction, k.has_cone) for name, k in LIGHT_KINDS.items()}
    assert has == {"point": (True, False, False), "directional": (False, True, False), "spot": (True, True, True)}


def test_each_kinds_glsl_functions_are_defined_in_phong_glsl():
    source = shader_source("phong")
    for kind in LIGHT_KINDS.values():
        for function in (kind.glsl_function, kind.glsl_vertex_function):
            assert re.search(rf"\b(vec3|float) {function}\(int i, vec3 P, vec3 N", source), function


def test_type_has_cone_takes_any_value_a_file_may_hold():
    assert [type_has_cone(t) for t in ("spot", "point", "directional", "lamp", None, ["spot"], 3)] == \
        [True, False, False, False, False, False, False]


# (light, has an active cone, has a soft edge), worked out from the spec's rules.
CASES = [
    (Light(type="spot", cutoff_deg=30.0, edge_deg=10.0), True, True),
    (Light(type="spot", cutoff_deg=30.0, edge_deg=0.0), True, False),
    (Light(type="spot", cutoff_deg=180.0, edge_deg=10.0), False, False),  # no cone: nothing to soften
    (Light(type="spot", cutoff_deg=180.0, edge_deg=0.0), False, False),
    (Light(type="point", cutoff_deg=30.0, edge_deg=10.0), False, False),  # a point has no cone at all
    (Light(type="directional", cutoff_deg=30.0, edge_deg=10.0), False, False),
]


@pytest.mark.parametrize("light, cone, soft", CASES)
def test_soft_edge_is_one_rule_everywhere(light, cone, soft):
    """The predicate, the SOFT_EDGE define, cos γ, the drawn rims and the code
    view's note on formula (6) all agree: a spot with cutoff 180° and edge 10°
    has no cone to soften (the note once called it "a soft spot edge")."""
    assert has_active_cone(light) == cone
    assert has_soft_edge(light) == soft
    scene = Scene(lights=(light,))
    assert ("SOFT_EDGE" in option_defines(scene)) == soft
    assert ("SOFT_EDGE" in Variant.of(scene).defines()) == soft
    assert (cos_inner(light) != cos_cutoff(light.cutoff_deg)) == soft
    shapes = [shape for _, shape, _, _ in light_shapes(scene, view_matrix(scene.camera))]
    assert ("cone" in shapes) == cone
    assert ("rim" in shapes) == soft
    assert ("arrow" in shapes) == (not kind_of(light).has_position)
    assert ("a soft spot edge" in (not_formula_six(scene) or "")) == soft
    world = light_lines(light, (0.0, 0.0, 0.0), 0.1, (1.0, 1.0, 1.0))  # the world view's gizmo lines
    assert bool(np.all(world.colours == EDGE_COLOUR, axis=1).any()) == soft


def test_cos_inner_of_a_soft_spot_is_the_inner_angle():
    """γ = δ − edge: 60° − 15° = 45°."""
    assert cos_inner(Light(type="spot", cutoff_deg=60.0, edge_deg=15.0)) == pytest.approx(np.sqrt(0.5))
