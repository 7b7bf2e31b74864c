"""The classic mistakes (spec: "Classic mistakes, on purpose"), in one table:
each one's name, the shading modes it acts in, a short title, one sentence
saying what it gets wrong, and why it has nothing to act on elsewhere. The
window's checklist and docs/lighting-model.md (whose "What it gets wrong:"
lines are these sentences; tests/ui/panels/test_ui_model_panel.py keeps the
two the same) read it; app.scene.model takes MISTAKE_MODES and MISTAKES from
here."""
from __future__ import annotations

from dataclasses import dataclass

from .shading_modes import SHADING_MODE_OF, SHADING_MODES


@dataclass(frozen=True)
class ClassicMistake:
    name: str
    modes: tuple[str, ...]  # where it acts; elsewhere it is ignored
    title: str
    wrong: str              # what it gets wrong
    why_not: str | None     # why it has nothing to act on outside `modes` (None: acts in every mode)


CLASSIC_MISTAKES = (
    ClassicMistake(
        "lecture_interpolation", ("phong",), "Lecture's interpolation (listing 1)",
        "L and V are not linear across a triangle, and the interpolated vectors are "
        "shorter than 1, so a close light's highlight moves and dims.",
        "only Phong shading interpolates vectors to each fragment"),
    ClassicMistake(
        "no_renormalize", ("phong",), "Normal not renormalised",
        "Faces go darker towards their middle and a highlight between vertices "
        "disappears; the coarser the mesh, the worse.",
        "only Phong shading interpolates the normal"),
    ClassicMistake(
        "model_view_normals", ("gouraud", "phong"), "Normals by the model-view matrix",
        "Wherever the scale is not uniform the normals lean towards the stretched "
        "axis, so light and highlight land in the wrong place.",
        "flat shading takes each face's normal from its eye-space corners, with no normal matrix"),
    ClassicMistake(
        "specular_everywhere", SHADING_MODES, "Specular on the unlit side",
        "The highlight leaks onto the unlit side, most with a broad lobe (small α) and with Blinn.",
        None),
    ClassicMistake(
        "affine_interpolation", ("gouraud", "phong"), "Affine (screen-space) interpolation",
        "Values slide towards the near corners of each triangle and kink along "
        "their shared edges; invisible on small triangles or far away.",
        "flat shading interpolates nothing"),
)
MISTAKE_OF = {mistake.name: mistake for mistake in CLASSIC_MISTAKES}
MISTAKES = tuple(MISTAKE_OF)
MISTAKE_MODES = {mistake.name: mistake.modes for mistake in CLASSIC_MISTAKES}
MISTAKE_TITLES = {mistake.name: mistake.title for mistake in CLASSIC_MISTAKES}
MISTAKE_WRONGS = {mistake.name: mistake.wrong for mistake in CLASSIC_MISTAKES}


def acts_in_text(name: str) -> str:
    """'Phong' / 'Gouraud and Phong' / 'every mode': where a mistake can happen."""
    modes = MISTAKE_OF[name].modes
    if len(modes) == len(SHADING_MODES):
        return "every mode"
    return " and ".join(SHADING_MODE_OF[m].in_text for m in modes)


def ignored_text(name: str, shading: str) -> str:
    """Why a mistake changes nothing in this shading mode (the scene keeps it)."""
    return (f"Ignored in {SHADING_MODE_OF[shading].in_text} shading: {MISTAKE_OF[name].why_not} "
            f"(acts in {acts_in_text(name)}; kept for when you switch back).")
