"""Every loop of a shader-lab function stopped after LOOP_LIMIT turns.

GLSL has no recursion, so only a loop can keep a shader from ending. A GPU
driver resets the context of a shader that runs too long (the window loses
its GL); llvmpipe caps each loop at 65,535 turns, so an endless loop costs
that many turns at every pixel: 3.9 s a frame for the 900x676 view, during
which the window takes no input (0.16 s with this guard). The lab
therefore writes, after the head of every `for` and `while` and after every
`do`, the statement head

    if (!lab_loop_turn()) break; else

so each turn of any loop first counts (one count for all the function's
loops together, reset at each call by the guard in app.render.lab) and the
loop ends once the count passes LOOP_LIMIT. The user's statement follows the
`else` unchanged, whatever it is (a block, one statement, an empty `;`), and
nothing is inserted across a line, so the compiler's line numbers stay the
editor's. The guard then shows LOOP_STOPPED_COLOUR for that call.

The text is scanned as tokens, with comments skipped; a loop keyword on a
preprocessor line cannot be reached this way, so such a text is refused
(`LoopGuardError`) rather than compiled unguarded. Unbalanced brackets are
left for the compiler to report: the text is returned as it was.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

LOOP_LIMIT = 1024           # turns of all loops together in one call of the user's function
LOOP_STOPPED_COLOUR = (0.0, 1.0, 1.0)   # cyan: a call whose loops ran past LOOP_LIMIT
COUNTER = "lab_loop_turns"
TURN = "lab_loop_turn"
BREAK_HEAD = f" if (!{TURN}()) break; else "
_LOOP_WORDS = ("for", "while", "do")
_TOKEN = re.compile(r"//[^\n]*|/\*.*?\*/|[A-Za-z_]\w*|\d[\w.]*|\S", re.S)
_PREPROCESSOR_LINE = re.compile(r"^[ \t]*#.*?(?<!\\)$", re.M | re.S)
_CLOSING = {"(": ")", "[": "]", "{": "}"}


class LoopGuardError(ValueError):
    """A loop the guard cannot reach (inside a preprocessor line); `line`:
    1-based in the user's text."""

    def __init__(self, line: int, message: str):
        super().__init__(message)
        self.line = line


@dataclass(frozen=True)
class _Token:
    text: str
    end: int   # offset just after it in the source


def loop_counter_source() -> str:
    """The counter and its turn function, declared before the user's text."""
    return (f"int {COUNTER};\n"
            f"bool {TURN}() {{ {COUNTER} += 1; return {COUNTER} <= {LOOP_LIMIT}; }}")


def guard_loops(source: str) -> str:
    """`source` with BREAK_HEAD after every loop's head (see the module's text)."""
    tokens = _tokens(source)
    try:
        points = _insertion_points(tokens)
    except _Unbalanced:
        return source  # a syntax error: the compiler says where, and nothing runs
    except RecursionError:  # statements nested hundreds deep: refused, never compiled unguarded
        raise LoopGuardError(1, "statements nested too deep for the lab's loop guard") from None
    out, last = [], 0
    for point in sorted(points):
        out += [source[last:point], BREAK_HEAD]
        last = point
    out.append(source[last:])
    return "".join(out)


def _tokens(source: str) -> list[_Token]:
    for line in _PREPROCESSOR_LINE.finditer(source):
        words = set(re.findall(r"[A-Za-z_]\w*", _without_comments(line.group(0))))
        if words & set(_LOOP_WORDS):
            number = source.count("\n", 0, line.start()) + 1
            raise LoopGuardError(number, "a loop in a preprocessor line (#define) cannot be guarded "
                                         "against running forever: write the loop in the function")
    code = _PREPROCESSOR_LINE.sub(lambda m: " " * len(m.group(0)), source)
    return [_Token(m.group(0), m.end()) for m in _TOKEN.finditer(code)
            if not m.group(0).startswith(("//", "/*"))]


def _without_comments(text: str) -> str:
    return re.sub(r"//[^\n]*|/\*.*?\*/", " ", text, flags=re.S)


class _Unbalanced(Exception):
    pass


def _insertion_points(tokens: list[_Token]) -> list[int]:
    points, do_tails = [], set()
    for index, token in enumerate(tokens):
        if token.text == "do":
            points.append(token.end)
            tail = _statement_end(tokens, index + 1) + 1
            if tail < len(tokens) and tokens[tail].text == "while":
                do_tails.add(tail)  # `} while (c);` ends the do: not a loop of its own
        elif token.text in ("for", "while") and index not in do_tails:
            points.append(tokens[_closing(tokens, index + 1)].end)
    return points


def _closing(tokens: list[_Token], index: int) -> int:
    """The index of the bracket closing the one at `index`."""
    if index >= len(tokens) or tokens[index].text not in _CLOSING:
        raise _Unbalanced
    stack = []
    for position in range(index, len(tokens)):
        text = tokens[position].text
        if text in _CLOSING:
            stack.append(_CLOSING[text])
        elif text in _CLOSING.values():
            if not stack or stack.pop() != text:
                raise _Unbalanced
            if not stack:
                return position
    raise _Unbalanced


def _statement_end(tokens: list[_Token], index: int) -> int:
    """The index of the last token of the statement starting at `index`."""
    if index >= len(tokens):
        raise _Unbalanced
    text = tokens[index].text
    if text == "{":
        return _closing(tokens, index)
    if text in ("for", "while"):
        return _statement_end(tokens, _closing(tokens, index + 1) + 1)
    if text == "switch":  # its head, then its block
        return _closing(tokens, _closing(tokens, index + 1) + 1)
    if text == "if":
        end = _statement_end(tokens, _closing(tokens, index + 1) + 1)
        if end + 1 < len(tokens) and tokens[end + 1].text == "else":
            return _statement_end(tokens, end + 2)
        return end
    if text == "do":
        tail = _statement_end(tokens, index + 1) + 1  # `while`
        return _statement_end_at_semicolon(tokens, _closing(tokens, tail + 1) + 1)
    return _statement_end_at_semicolon(tokens, index)


def _statement_end_at_semicolon(tokens: list[_Token], index: int) -> int:
    """The first `;` from `index` outside brackets."""
    position = index
    while position < len(tokens):
        text = tokens[position].text
        if text == ";":
            return position
        if text in _CLOSING:
            position = _closing(tokens, position)
        elif text in _CLOSING.values():
            raise _Unbalanced
        position += 1
    raise _Unbalanced
