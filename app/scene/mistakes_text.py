"""The classic mistakes in words: a short name and one sentence saying what
each gets wrong. One table for the window's checklist and
docs/lighting-model.md (whose "What it gets wrong:" lines are these
sentences; tests/ui/panels/test_ui_model_panel.py keeps the two the same)."""
from __future__ import annotations

from .model import MISTAKE_MODES, MISTAKES

MISTAKE_TITLES = {
    "lecture_interpolation": "Lecture's interpolation (listing 1)",
    "no_renormalize": "Normal not renormalised",
    "model_view_normals": "Normals by the model-view matrix",
    "specular_everywhere": "Specular on the unlit side",
    "affine_interpolation": "Affine (screen-space) interpolation",
}
MISTAKE_WRONGS = {
    "lecture_interpolation": "L and V are not linear across a triangle, and the interpolated vectors are "
                             "shorter than 1, so a close light's highlight moves and dims.",
    "no_renormalize": "Faces go darker towards their middle and a highlight between vertices "
                      "disappears; the coarser the mesh, the worse.",
    "model_view_normals": "Wherever the scale is not uniform the normals lean towards the stretched "
                          "axis, so light and highlight land in the wrong place.",
    "specular_everywhere": "The highlight leaks onto the unlit side, most with a broad lobe (small α) "
                           "and with Blinn.",
    "affine_interpolation": "Values slide towards the near corners of each triangle and kink along "
                            "their shared edges; invisible on small triangles or far away.",
}
assert tuple(MISTAKE_TITLES) == tuple(MISTAKE_WRONGS) == MISTAKES, "a mistake without its words"

# Why a mistake has nothing to act on outside its modes.
MISTAKE_WHY_NOT = {
    "lecture_interpolation": "only Phong shading interpolates vectors to each fragment",
    "no_renormalize": "only Phong shading interpolates the normal",
    "model_view_normals": "flat shading takes each face's normal from its eye-space corners, "
                          "with no normal matrix",
    "affine_interpolation": "flat shading interpolates nothing",
}
MODE_NAMES = {"flat": "flat", "gouraud": "Gouraud", "phong": "Phong"}


def acts_in_text(name: str) -> str:
    """'Phong' / 'Gouraud and Phong' / 'every mode': where a mistake can happen."""
    modes = MISTAKE_MODES[name]
    if len(modes) == len(MODE_NAMES):
        return "every mode"
    return " and ".join(MODE_NAMES[m] for m in modes)


def ignored_text(name: str, shading: str) -> str:
    """Why a mistake changes nothing in this shading mode (the scene keeps it)."""
    return (f"Ignored in {MODE_NAMES[shading]} shading: {MISTAKE_WHY_NOT[name]} "
            f"(acts in {acts_in_text(name)}; kept for when you switch back).")
