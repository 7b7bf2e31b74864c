"""The View panel's rows that pick what the compare and error views set side
by side (app.ui.analysis.contrast), and the words over the view for it."""
from __future__ import annotations

from app.scene.materials import list_presets
from app.scene.mistakes import MISTAKE_TITLES
from app.ui.analysis.contrast import (CONTRAST_LABELS, MISTAKE, OPTION, OPTION_LABELS, material_label, note_of,
                                      pair_of, value_label)
from app.ui.state.analysis import CURRENT, VARY, VARY_PANES, AnalysisState
from app.ui.state.shading import SHADING_LABELS
from app.ui.widgets import Widgets


def _choice(ui: Widgets, label: str, labels: dict, current: str) -> str:
    names = list(labels)
    shown = ui.combo(label, [labels[n] for n in names], labels[current])
    return names[[labels[n] for n in names].index(shown)]


def contrast_rows(scene, analysis: AnalysisState, ui: Widgets, label: str) -> AnalysisState:
    """Shading modes / correct | this mistake / lecture | this option, and which one."""
    contrast = _choice(ui, label, CONTRAST_LABELS, analysis.contrast)
    analysis = analysis.with_(contrast=contrast)
    if contrast == MISTAKE:
        analysis = analysis.with_(contrast_mistake=_choice(ui, "Mistake", MISTAKE_TITLES,
                                                           analysis.contrast_mistake))
    elif contrast == OPTION:
        analysis = analysis.with_(contrast_option=_choice(ui, "Option", OPTION_LABELS, analysis.contrast_option))
    elif contrast == VARY:
        analysis = vary_rows(scene, analysis, ui)
    note = note_of(scene, analysis)
    if note:
        ui.text(note, dim=True)
    return analysis


def material_choices(scene) -> dict[str, str]:
    """The current material and every preset, by the name the VARY panes take."""
    return {CURRENT: material_label(CURRENT, scene), **{n: material_label(n, scene) for n, _ in list_presets()}}


def vary_rows(scene, analysis: AnalysisState, ui: Widgets) -> AnalysisState:
    """Materials side by side: how many panes (2–4) and each pane's material.
    A tour step's other key (α = 3, 10, 100) is shown as it is, with a way back to materials."""
    if analysis.vary_key != "material":
        ui.text(", ".join(value_label(analysis.vary_key, v, scene) for v in analysis.vary_values), dim=True)
        if ui.button("Materials instead"):
            analysis = analysis.with_(vary_key="material", vary_values=AnalysisState().vary_values)
        return analysis
    values = list(analysis.vary_values)
    count = ui.slider_int("Panes", len(values), VARY_PANES[0], VARY_PANES[-1])
    choices, spare = material_choices(scene), [n for n in AnalysisState().vary_values if n not in values]
    values = (values + spare + ["jade", "ruby"])[:count]
    for i, value in enumerate(values):
        values[i] = _choice(ui, f"Pane {i + 1}", choices, value if value in choices else CURRENT)
    return analysis.with_(vary_values=tuple(values))


def difference_title(scene, analysis: AnalysisState) -> str:
    """What the error view measures, as |shown - reference|."""
    pair = pair_of(scene, analysis)
    if pair is None:
        return f"|{SHADING_LABELS[scene.shading]} - Phong on the finer surface|"
    (reference, _), (shown, _) = pair[0], pair[1]
    return f"|{shown} - {reference}|"


def side_labels(scene, analysis: AnalysisState) -> tuple[str, ...] | None:
    """The sides' names for a contrast (two, or a VARY's 2–4), None for the shading modes."""
    pair = pair_of(scene, analysis)
    return None if pair is None else tuple(label for label, _ in pair)

