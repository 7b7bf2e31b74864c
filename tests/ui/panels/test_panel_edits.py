"""A panel's edit keeps the very Light (or Material) where no value changed,
so a frame that shows the panel makes (and checks) no new one."""
from __future__ import annotations

import pytest

from app.scene.errors import SceneError
from app.scene.model import Light, Material
from app.ui.panels.edits import unless_same


def test_unchanged_values_keep_the_object():
    light = Light(type="spot", position=(1.0, 2.0, 3.0), exponent=4.0)
    assert unless_same(light, position=(1.0, 2.0, 3.0), exponent=4.0, type="spot") is light
    material = Material()
    assert unless_same(material, shininess=76.8) is material


def test_a_changed_value_makes_a_checked_copy():
    light = Light(position=(1.0, 2.0, 3.0))
    moved = unless_same(light, position=(1.0, 2.0, 3.5), exponent=0.0)
    assert moved is not light and moved.position == (1.0, 2.0, 3.5) and light.position == (1.0, 2.0, 3.0)
    with pytest.raises(SceneError, match=r"^Light: exponent: "):
        unless_same(light, exponent=-1.0)
