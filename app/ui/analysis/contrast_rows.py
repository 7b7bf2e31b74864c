"""The View panel's rows that pick what the compare and error views set side
by side (app.ui.analysis.contrast), and the words over the view for it."""
from __future__ import annotations

from app.scene.mistakes import MISTAKE_TITLES
from app.ui.analysis.contrast import CONTRAST_LABELS, MISTAKE, OPTION, OPTION_LABELS, note_of, pair_of
from app.ui.state.analysis import AnalysisState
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
    note = note_of(scene, analysis)
    if note:
        ui.text(note, dim=True)
    return analysis


def difference_title(scene, analysis: AnalysisState) -> str:
    """What the error view measures, as |shown - reference|."""
    pair = pair_of(scene, analysis)
    if pair is None:
        return f"|{SHADING_LABELS[scene.shading]} - Phong on the finer surface|"
    (reference, _), (shown, _) = pair
    return f"|{shown} - {reference}|"


def side_labels(scene, analysis: AnalysisState) -> tuple[str, str] | None:
    """The two sides' names for a contrast, None for the shading modes."""
    pair = pair_of(scene, analysis)
    return None if pair is None else (pair[0][0], pair[1][0])

