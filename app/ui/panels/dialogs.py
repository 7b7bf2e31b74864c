"""Modal popups: the in-window file chooser (where the desktop has no native
dialog) and the confirmation asked before anything is replaced."""
from __future__ import annotations

import os
from dataclasses import replace

from app.ui.panels.messages import wrap_lines
from app.ui.state.commands import save_then
from app.ui.state.ui_state import PathDialog, UiState
from app.ui.widgets import Widgets

DIALOG_ID = "###path_dialog"  # one imgui id whatever the title says
LIST_ROWS = 12
QUESTION_WIDTH = 460.0  # a confirmation's lines, window units (fits a 500 px window)
OK_LABELS = {"open": "Open", "save": "Save", "folder": "Choose this folder"}


def chosen_path(dialog: PathDialog) -> str:
    """The typed name, relative to the listed folder unless absolute ('~' expanded)."""
    name = os.path.expanduser(dialog.name.strip())
    return os.path.normpath(os.path.join(dialog.folder, name)) if name else dialog.folder


def folder_list(dialog: PathDialog, ui: Widgets) -> tuple[PathDialog, bool]:
    """(the dialog, whether a file was double-clicked: chosen as OK would).

    Folders first (a click enters), then the files that fit (a click picks,
    a double click chooses). The first click of a double click on a folder
    has entered it, so the second one lands on the new listing, on whatever
    row is under the pointer there: it does nothing."""
    chosen = False
    if ui.begin_list("##entries", LIST_ROWS):
        if ui.selectable("../", False) and not ui.double_clicked():
            dialog = replace(dialog, folder=os.path.dirname(dialog.folder.rstrip(os.sep)) or os.sep)
        for entry in dialog.entries:
            label = entry.name + (os.sep if entry.is_dir else "")
            if not ui.selectable(f"{label}##entry", entry.name == dialog.name):
                continue
            if not ui.double_clicked():
                dialog = (replace(dialog, folder=os.path.join(dialog.folder, entry.name), name="")
                          if entry.is_dir else replace(dialog, name=entry.name))
            elif not entry.is_dir and entry.name == dialog.name:  # its first click picked this file
                chosen = True
        ui.end_list()
    return dialog, chosen


def path_dialog_panel(state: UiState, ui: Widgets) -> UiState:
    """On OK the dialog's purpose becomes a request for the chosen path."""
    dialog = state.dialog
    if dialog is None:
        return state
    escape = ui.escape_pressed()  # asked before the name field: Escape there cancels the edit only
    if not ui.begin_modal(dialog.title + DIALOG_ID):
        return state
    ui.line(dialog.folder, dim=True)
    if dialog.extensions:
        ui.line("Showing " + ", ".join(dialog.extensions), dim=True)
    dialog, double_clicked_file = folder_list(dialog, ui)
    label = "Folder name" if dialog.mode == "folder" else "File name or path"
    ui.focus_on_appearing()  # typing goes to the name at once, no click first
    dialog = replace(dialog, name=ui.input_text(label, dialog.name))
    entered = ui.submitted()  # Enter in the name field is the OK button
    if dialog.error:
        ui.text(dialog.error, error=True)
    if ui.button(OK_LABELS[dialog.mode]) or entered or double_clicked_file:
        if dialog.mode != "folder" and os.path.isdir(chosen_path(dialog)):  # a folder typed: go in
            state = state.with_(dialog=replace(dialog, folder=chosen_path(dialog), name=""))
        else:
            state = state.with_(dialog=None).ask(dialog.purpose, chosen_path(dialog))
            ui.close_modal()
    else:
        ui.same_line()
        if ui.button("Cancel") or escape:
            dialog = None
            ui.close_modal()
        state = state.with_(dialog=dialog)
    ui.end_modal()
    return state


def confirm_panel(state: UiState, ui: Widgets) -> UiState:
    """Yes (Replace, Quit without saving...) / Cancel; only yes issues the
    pending request. Escape cancels."""
    confirm = state.confirm
    if confirm is None:
        return state
    escape = ui.escape_pressed()
    if not ui.begin_modal(confirm.title + "###confirm"):
        return state
    for line in wrap_lines(confirm.question, QUESTION_WIDTH, ui.text_width):
        ui.line(line)  # paths break after a separator, never inside a name
    if confirm.offers_save:
        if ui.button("Save##confirm"):
            state = save_then(state.with_(confirm=None), confirm.request)
            ui.close_modal()
        ui.same_line()
    if ui.button(confirm.yes):
        state = state.with_(confirm=None, requests=(*state.requests, confirm.request))
        ui.close_modal()
    ui.same_line()
    if ui.button("Cancel##confirm") or escape:
        state = state.with_(confirm=None).report(confirm.cancelled)
        ui.close_modal()
    ui.end_modal()
    return state
