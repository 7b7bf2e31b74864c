"""The user's conditional directives (#if, #ifdef, #ifndef, #elif, #else,
#endif) checked on their own, before the program is compiled.

The user's text sits inside mesh.glsl: an #else or #endif too many, or an
#if left open, would end or swallow the program's own conditionals, and the
compiler would report it hundreds of lines outside the user's function
("#elif after #else (line 617)"). Checked here, each problem is told at the
editor's line."""
from __future__ import annotations

import re

_DIRECTIVE = re.compile(r"^\s*#\s*(if|ifdef|ifndef|elif|else|endif)\b")


def _code_lines(text: str) -> list[str]:
    """The text's lines with /* */ comments blanked (a directive inside one is no directive)."""
    blanked = re.sub(r"/\*.*?\*/", lambda m: re.sub(r"[^\n]", " ", m.group(0)), text, flags=re.S)
    return blanked.split("\n")


def directive_problems(text: str) -> list[tuple[int, str]]:
    """(1-based line, problem) for each conditional directive out of place;
    an #if never closed is told at its own line."""
    problems, open_ifs = [], []  # open_ifs: [line of the #if, seen its #else]
    for number, line in enumerate(_code_lines(text), start=1):
        match = _DIRECTIVE.match(line)
        if not match:
            continue
        word = match.group(1)
        if word in ("if", "ifdef", "ifndef"):
            open_ifs.append([number, False])
        elif not open_ifs:
            problems.append((number, f"#{word} without an #if before it in your function"))
        elif word == "endif":
            open_ifs.pop()
        elif open_ifs[-1][1]:
            problems.append((number, f"#{word} after #else (the #if is at line {open_ifs[-1][0]})"))
        elif word == "else":
            open_ifs[-1][1] = True
    problems += [(start, "#if not closed by an #endif in your function") for start, _ in open_ifs]
    return sorted(problems)
