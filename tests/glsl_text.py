"""What the GL compiles from an assembled stage source: includes inlined,
inactive #if branches dropped, macros expanded (and their #define lines
dropped), comments, #line directives and blank lines removed, whitespace
collapsed.

Just enough of the C preprocessor for our shaders (`#if defined A || defined
B`, `#ifdef`, `#ifndef`, `#elif defined`, `#else`, `#endif`, `#define`,
`#include "name"`), so that two sources can be compared as programs: an
option's code inside an inactive branch is not part of the program."""
from __future__ import annotations

import re

_COMMENT = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)
_DEFINED = re.compile(r"defined\s*\(?\s*(\w+)\s*\)?")
_INCLUDE = re.compile(r'^\s*#include\s+"(\w+)"\s*$')


def _inline(source: str, includes: dict[str, str]) -> list[str]:
    lines = []
    for line in source.split("\n"):
        m = _INCLUDE.match(line)
        lines += _inline(includes[m.group(1)], includes) if m else [line]
    return lines


def _condition(expr: str, macros: dict[str, str]) -> bool:
    """`defined X || defined Y && !defined Z` (no parentheses around terms)."""
    python = _DEFINED.sub(lambda m: str(m.group(1) in macros), expr)
    python = python.replace("||", " or ").replace("&&", " and ").replace("!", " not ")
    return bool(eval(python, {}, {}))  # noqa: S307 - only True/False/and/or/not remain


def _call_args(line: str, start: int) -> tuple[list[str], int]:
    """The comma-separated arguments of the call whose '(' is at `start`, and the end."""
    depth, args, current = 0, [], ""
    for k in range(start, len(line)):
        c = line[k]
        if c == "(":
            depth += 1
            if depth == 1:
                continue
        elif c == ")":
            depth -= 1
            if depth == 0:
                return args + [current.strip()], k + 1
        elif c == "," and depth == 1:
            args.append(current.strip())
            current = ""
            continue
        current += c
    raise ValueError(f"unbalanced call in: {line}")


def _expand_call(line: str, name: str, params: list[str], body: str) -> str:
    while (m := re.search(rf"\b{name}\s*\(", line)) is not None:
        args, end = _call_args(line, m.end() - 1)
        text = body
        for param, arg in zip(params, args):
            text = re.sub(rf"\b{param}\b", lambda _: arg, text)
        line = line[:m.start()] + text + line[end:]
    return line


def _expand(line: str, macros: dict[str, str]) -> str:
    """Object-like and function-like macros, until none is left."""
    for _ in range(8):
        before = line
        for name, value in macros.items():
            if "(" in name:
                head, _, params = name.partition("(")
                line = _expand_call(line, head, [p.strip() for p in params.rstrip(")").split(",")], value)
            else:
                line = re.sub(rf"\b{name}\b", lambda _: value, line)
        if line == before:
            break
    return line


def program_text(source: str, includes: dict[str, str]) -> str:
    """The stage as the compiler sees it, normalised for comparison."""
    macros: dict[str, str] = {}
    stack: list[tuple[bool, bool]] = []  # (this branch active, some branch taken)
    out = []
    for raw in _COMMENT.sub("", "\n".join(_inline(source, includes))).split("\n"):
        line = " ".join(raw.split())
        active = all(a for a, _ in stack)
        if line.startswith("#"):
            word, _, rest = line[1:].strip().partition(" ")
            if word in ("if", "ifdef", "ifndef"):
                cond = {"if": lambda: _condition(rest, macros), "ifdef": lambda: rest in macros,
                        "ifndef": lambda: rest not in macros}[word]() if active else False
                stack.append((cond, cond))
            elif word == "elif":
                taken = stack[-1][1]
                cond = not taken and _condition(rest, macros)
                stack[-1] = (cond, taken or cond)
            elif word == "else":
                stack[-1] = (not stack[-1][1], True)
            elif word == "endif":
                stack.pop()
            elif active and word == "define":
                name, _, value = rest.partition(" ")
                if "(" in name and ")" not in name:  # LIGHT_SUM(P, N, V): the name has spaces
                    head, _, value = rest.partition(")")
                    name, value = head + ")", value.strip()
                macros[name] = value  # its effect is in the expanded text
            elif active and word not in ("line",):
                out.append(line)
            continue
        if active and line:
            out.append(" ".join(_expand(line, macros).split()))
    return "\n".join(out)
