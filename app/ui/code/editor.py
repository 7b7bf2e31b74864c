"""The GLSL editor both code windows show (imgui_color_text_edit): GLSL
colouring on the dark palette, whitespace not drawn; and its monospaced font.

The font is Inconsolata, shipped in imgui-bundle, with
Roboto's Greek merged in (the shader comments write α, δ, θ). Added to the
font atlas the first time an editor asks (ImGui 1.92's atlas grows at run
time); None where the files are missing, and the editors use the UI font."""
from __future__ import annotations

from importlib import resources

from imgui_bundle import imgui
from imgui_bundle.imgui_color_text_edit import TextEditor


def glsl_editor() -> TextEditor:
    editor = TextEditor()
    editor.set_language(TextEditor.Language.glsl())
    editor.set_palette(TextEditor.get_dark_palette())
    editor.set_show_whitespaces_enabled(False)
    return editor


CODE_FONT_SIZE = 15.0
_fonts: dict[int, imgui.ImFont | None] = {}   # per ImGui context


def _asset(path: str) -> str | None:
    file = resources.files("imgui_bundle").joinpath("assets/fonts", path)
    return str(file) if file.is_file() else None


def code_font() -> imgui.ImFont | None:
    key = id(imgui.get_current_context())
    if key not in _fonts:
        _fonts[key] = _load()
    return _fonts[key]


def _load() -> imgui.ImFont | None:
    mono, greek = _asset("Inconsolata-Medium.ttf"), _asset("Roboto/Roboto-Regular.ttf")
    if mono is None:
        return None
    atlas = imgui.get_io().fonts
    font = atlas.add_font_from_file_ttf(mono, CODE_FONT_SIZE)
    if greek is not None:
        config = imgui.ImFontConfig()
        config.merge_mode = True
        atlas.add_font_from_file_ttf(greek, CODE_FONT_SIZE, config)
    return font
