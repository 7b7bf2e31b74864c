"""Just enough of the GLSL preprocessor to make one stage's source standalone:
`#include "name"` replaced by app/shaders/name.glsl (as moderngl's
`ctx.includes` does), and the conditional blocks this variant does not take
removed, so a user reads only the code that runs.

`#define`s stay as they are (the code still uses NUM_LIGHTS and LIGHT_SUM);
only `#if`/`#ifdef`/`#ifndef`/`#elif`/`#else`/`#endif` are resolved, with the
defines of the prelude and of the source itself.
"""
from __future__ import annotations

import re
from collections.abc import Callable

_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
_DIRECTIVE = re.compile(r"^\s*#\s*(\w+)\s*(.*?)\s*(//.*)?$")
_DEFINE = re.compile(r"^(\w+)(\([^)]*\))?\s*(.*)$")
_TOKEN = re.compile(r"\s*(defined|\w+|\|\||&&|==|!=|<=|>=|[()!<>])")
_CONDITIONALS = {"if", "ifdef", "ifndef", "elif", "else", "endif"}


def inline_includes(source: str, read: Callable[[str], str], seen: tuple[str, ...] = ()) -> str:
    """Every `#include "name"` line replaced by read(name), recursively."""
    lines = []
    for line in source.split("\n"):
        match = _INCLUDE.match(line)
        if match is None:
            lines.append(line)
            continue
        name = match.group(1)
        if name in seen:
            raise ValueError(f"#include cycle through {name!r}")
        lines.append(inline_includes(read(name), read, seen + (name,)).rstrip("\n"))
    return "\n".join(lines)


def _condition_tokens(expression: str) -> list[str]:
    tokens, pos = [], 0
    expression = expression.strip()
    while pos < len(expression):
        match = _TOKEN.match(expression, pos)
        if match is None:
            raise ValueError(f"cannot evaluate #if {expression!r}")
        tokens.append(match.group(1))
        pos = match.end()
    return tokens


def evaluate(expression: str, defines: dict[str, str]) -> bool:
    """A preprocessor condition: defined X, integers, macros, ! && || == != < >."""
    out, tokens, i = [], _condition_tokens(expression), 0
    python = {"||": " or ", "&&": " and ", "!": " not ", "(": "(", ")": ")"}
    while i < len(tokens):
        token = tokens[i]
        if token == "defined":
            name = tokens[i + 2] if tokens[i + 1] == "(" else tokens[i + 1]
            i += 4 if tokens[i + 1] == "(" else 2
            out.append(" 1 " if name in defines else " 0 ")
            continue
        if token in python:
            out.append(python[token])
        elif token in ("==", "!=", "<=", ">=", "<", ">"):
            out.append(f" {token} ")
        elif token.isdigit():
            out.append(f" {int(token)} ")
        else:  # a macro's integer value; undefined names are 0, as in C
            value = defines.get(token, "0").strip()
            out.append(f" {int(value)} " if value.isdigit() else " 0 ")
        i += 1
    # Only digits, operators and brackets are left: safe to evaluate.
    return bool(eval("".join(out), {"__builtins__": {}}, {}))  # noqa: S307


def resolve_conditionals(source: str, defines: dict[str, str]) -> str:
    """The source with untaken conditional blocks and the directives removed."""
    defines = dict(defines)
    stack: list[list[bool]] = []  # per open #if: [enclosing active, a branch taken, this branch active]
    lines = []
    for line in source.split("\n"):
        match = _DIRECTIVE.match(line)
        name, rest = (match.group(1), match.group(2)) if match else ("", "")
        active = all(frame[2] for frame in stack)
        if name in _CONDITIONALS:
            _step(stack, name, rest, defines, active)
            continue
        if not active:
            continue
        if name == "define":
            macro = _DEFINE.match(rest)
            if macro:
                defines[macro.group(1)] = macro.group(3)
        elif name == "undef":
            defines.pop(rest.split()[0], None)
        lines.append(line)
    if stack:
        raise ValueError("unterminated #if")
    return "\n".join(lines)


def _step(stack: list[list[bool]], name: str, rest: str, defines: dict[str, str], active: bool) -> None:
    if name in ("if", "ifdef", "ifndef"):
        word = rest.split()[0] if rest.split() else ""
        taken = {"if": lambda: evaluate(rest, defines), "ifdef": lambda: word in defines,
                 "ifndef": lambda: word not in defines}[name]() if active else False
        stack.append([active, taken, taken])
        return
    if not stack:
        raise ValueError(f"#{name} without #if")
    frame = stack[-1]
    if name == "endif":
        stack.pop()
    elif name == "else":
        frame[2] = frame[0] and not frame[1]
        frame[1] = True
    else:  # elif
        frame[2] = frame[0] and not frame[1] and evaluate(rest, defines)
        frame[1] = frame[1] or frame[2]
