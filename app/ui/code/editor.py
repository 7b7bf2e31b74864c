"""The GLSL editor both code windows show (imgui_color_text_edit): GLSL
colouring on the dark palette, whitespace not drawn."""
from __future__ import annotations

from imgui_bundle.imgui_color_text_edit import TextEditor


def glsl_editor() -> TextEditor:
    editor = TextEditor()
    editor.set_language(TextEditor.Language.glsl())
    editor.set_palette(TextEditor.get_dark_palette())
    editor.set_show_whitespaces_enabled(False)
    return editor
