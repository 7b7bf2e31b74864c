"""The text rules of app/ui/widgets.py as functions (no window): tooltips
wrap at spaces only, a colour's fields show as many decimals as fit."""
from __future__ import annotations

from app.ui.widgets import COLOUR_FORMAT, fitting_format, wrap_at_spaces

BLINN_TIP = "Phong: pow(R·V, α) (the lecture). Blinn: pow(N·H, α), H = normalize(L + V) (OpenGL 1.x)"


def monospaced(text: str) -> float:
    return 7.0 * len(text)


def test_a_tooltip_breaks_only_at_spaces_and_keeps_1_x_whole():
    # ImGui broke this tooltip after the "1." of "(OpenGL 1.x)": the width where it did
    width = monospaced(BLINN_TIP[:BLINN_TIP.index("1.x") + 2])
    wrapped = wrap_at_spaces(BLINN_TIP, width, monospaced)
    lines = wrapped.split("\n")
    assert len(lines) == 2 and lines[-1] == "1.x)"
    assert " ".join(lines) == BLINN_TIP                        # every break was a space
    assert all(monospaced(line) <= width for line in lines)


def test_wrapping_keeps_breaks_and_long_words():
    """Wrapping keeps line breaks short text and a word too wide."""
    assert wrap_at_spaces("short", 700.0, monospaced) == "short"
    assert wrap_at_spaces("one\ntwo three", 35.0, monospaced) == "one\ntwo\nthree"
    path = "/home/user/meshes/a-very-long-name.obj"
    assert wrap_at_spaces(f"{path} opened", 70.0, monospaced) == f"{path}\nopened"
    assert wrap_at_spaces("", 70.0, monospaced) == ""


def test_a_colour_field_shows_the_most_decimals_that_fit_it():
    emerald_ka = (0.0215, 0.1745, 0.0215)
    assert fitting_format(emerald_ka, monospaced("0.000"), monospaced) == COLOUR_FORMAT == "%.3f"
    assert fitting_format(emerald_ka, monospaced("0.000") - 1, monospaced) == "%.2f"
    assert fitting_format(emerald_ka, monospaced("0.0"), monospaced) == "%.1f"
    assert fitting_format(emerald_ka, monospaced("0"), monospaced) == "%.0f"   # never cut, even then
    # The widest of the three decides: an HDR light's 10 needs a place more.
    assert fitting_format((10.0, 0.2, 0.2), monospaced("0.000"), monospaced) == "%.2f"


def test_number_text_is_the_panels_one_spelling_of_a_number():
    from app.ui.widgets import number_text
    assert number_text(0.12344) == "0.1234" and number_text(-1.5) == "-1.5000"
    assert number_text(-0.00001) == "0.0000" and number_text(-0.0) == "0.0000"  # no sign on a shown zero
    assert number_text(float("inf")) == "inf" and number_text(-float("inf")) == "-inf"
    assert number_text(float("nan")) == "nan"  # once spelt "-inf"
    assert number_text(2.0 / 3.0, 2) == "0.67"
