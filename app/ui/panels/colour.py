"""A colour's strength: the scalar slider beside each colour editor shows the
colour's largest channel and moving it rescales the colour, hue kept.

Scaling a colour to zero would lose its hue; the caller keeps the last tint
(`tint`) and passes it back so raising the strength again restores the hue.
"""
from __future__ import annotations

Rgb = tuple[float, float, float]
WHITE: Rgb = (1.0, 1.0, 1.0)


def strength(colour: Rgb) -> float:
    """The largest channel."""
    return max(colour)


def tint(colour: Rgb, remembered: Rgb = WHITE) -> Rgb:
    """The colour with its largest channel scaled to 1 (`remembered` when black)."""
    top = strength(colour)
    if top <= 0.0:
        return remembered
    return tuple(c / top for c in colour)


def with_strength(colour: Rgb, value: float, remembered: Rgb = WHITE) -> Rgb:
    """The colour's tint at strength `value` (negative counts as 0)."""
    value = max(0.0, float(value))
    return tuple(c * value for c in tint(colour, remembered))
