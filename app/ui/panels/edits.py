"""A panel's edit of a typed scene value (a Light, a Material) without a new
one where nothing changed: the panels run in every frame they are shown, and
each new Light or Material is checked as it is made (app/scene/typed.py)."""
from __future__ import annotations

from dataclasses import replace


def unless_same(value, **changes):
    """`value` itself where every change is the value it holds; else a copy with them."""
    if all(getattr(value, name) == new for name, new in changes.items()):
        return value
    return replace(value, **changes)
