"""Formula (6) drawn as mathematics with imgui_microtex where it renders,
as plain text lines where it cannot (MicroTeX needs the en_US.UTF-8 locale;
`reason` then says why). Each formula is rendered to RGBA once, uploaded as
a moderngl texture and drawn with imgui.image."""
from __future__ import annotations

import os
from collections import OrderedDict

import moderngl
from imgui_bundle import imgui

FONT_SIZE = 16.0
KEPT = 32              # formulas kept on the GPU (a probe shows a few; dragging makes new ones)
WHITE = 0xFFFFFFFF
PROBE_LATEX = r"I_{1} = (0.125, 1.000) \cdot 0.5^{76.8} \big( k_d \odot L_{d} \big) \quad \mathrm{clamp}"


def why_text(exc: Exception) -> str:
    return f"Formulas as text: imgui_microtex cannot render here ({exc})."


def latex_fonts() -> tuple[str, str]:
    """imgui-bundle's MicroTeX font files (metrics, OpenType)."""
    import imgui_bundle
    folder = os.path.join(os.path.dirname(imgui_bundle.__file__), "assets", "fonts", "latex")
    return os.path.join(folder, "latinmodern-math.clm1"), os.path.join(folder, "latinmodern-math.otf")


class FormulaView:
    def __init__(self, ctx: moderngl.Context, imgui_renderer):
        self.ctx, self.imgui_renderer = ctx, imgui_renderer
        self._textures: OrderedDict[str, tuple[moderngl.Texture, tuple[int, int]]] = OrderedDict()
        self.reason = self._start()

    @property
    def available(self) -> bool:
        return self.reason is None

    def _start(self) -> str | None:
        """None when MicroTeX renders here, else why not (one line)."""
        try:
            from imgui_bundle import imgui_microtex
            imgui_microtex.init(*latex_fonts())
            imgui_microtex.render(PROBE_LATEX, FONT_SIZE, WHITE)
        except (ImportError, RuntimeError, OSError) as exc:
            return why_text(exc)
        return None

    def _texture(self, latex: str) -> tuple[moderngl.Texture, tuple[int, int]]:
        held = self._textures.get(latex)
        if held is None:
            from imgui_bundle import imgui_microtex
            pixels = imgui_microtex.render(latex, FONT_SIZE, WHITE).pixels_as_array()
            height, width = pixels.shape[:2]
            texture = self.ctx.texture((width, height), 4, pixels.tobytes())
            self.imgui_renderer.register_texture(texture)
            held = self._textures[latex] = (texture, (width, height))
            self._trim()
        self._textures.move_to_end(latex)
        return held

    def _trim(self) -> None:
        while len(self._textures) > KEPT:
            _, (texture, _) = self._textures.popitem(last=False)
            self.imgui_renderer.forget_texture(texture)
            texture.release()

    def draw(self, latex: str, text: str) -> None:
        """One formula: as mathematics, or as `text`."""
        if not self.available:
            if text:   # a formula's later lines have no text of their own: its first line said it all
                imgui.text_wrapped(text)
            return
        try:
            texture, size = self._texture(latex)
        except RuntimeError as exc:   # MicroTeX failed on this formula: text from now on
            self.reason = why_text(exc)
            if text:
                imgui.text_wrapped(text)
            return
        # The pixels' row 0 is the top, as imgui's uv (0, 0) is: drawn as stored.
        imgui.image(imgui.ImTextureRef(texture.glo), size)

    def release(self) -> None:
        for texture, _ in self._textures.values():
            self.imgui_renderer.forget_texture(texture)
            texture.release()
        self._textures.clear()
