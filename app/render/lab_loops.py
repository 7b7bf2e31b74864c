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

The text is scanned as tokens, with comments skipped. The guard must see
the loops the compiler sees, so whatever the preprocessor could turn into
text the scan does not see is refused (`LoopGuardError`, at its line)
rather than compiled unguarded:

- a backslash-newline (it splices lines: `wh\\` newline `ile` is `while`),
  and any backslash at all, which GLSL has no other use for;
- `##` (token pasting: `CAT(wh, ile)` is `while`);
- a loop keyword in a preprocessor line (`#define SPIN while (true) {}`);
- a `#define` whose text holds `;`, `{`, `}`, unbalanced brackets or a
  statement keyword (`if`, `else`...), or that defines such a keyword (it
  could supply or hide the brackets of a loop's head: `#define H (true)`
  makes `while H {}` a loop whose head the scan cannot find);
- a preprocessor line inside a loop's head, or between a `do` and the end
  of its `while (...);`: a conditional there (`#if 0`) could hide the
  guard's inserted text from the compiler while leaving the loop, or make a
  `do`'s tail a loop of its own;
- the guard's own names (`#define lab_loop_turn() true` would switch it off);
- a preprocessor line reached only through a comment (`/**/ #define`, a
  block comment running on from a directive to the next line).

With those gone, every loop keyword the compiler sees is one written in the
text, with its head's brackets as written. Unbalanced brackets in a text
with no `#define` are left for the compiler to report (the text is returned
as it was); with a `#define` they are refused, since a macro could be what
balances them.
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
_PREPROCESSOR_LINE = re.compile(r"^[ \t]*#[^\n]*", re.M)
_COMMENT = re.compile(r"//[^\n]*|/\*.*?(?:\*/|\Z)", re.S)
_DIRECTIVE = re.compile(r"#[ \t]*([A-Za-z_]\w*)?[ \t]*(.*)", re.S)
# Directives that change only what the compiler is told, not its text's tokens.
# Words that shape statements: a macro that is or holds one could change
# which `while` ends a `do`, or where a statement ends, unseen by the scan.
_STATEMENT_WORDS = {"if", "else", "switch", "case", "default", "break", "continue", "return",
                    "discard", *_LOOP_WORDS}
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
    except _Unbalanced as exc:
        if _PREPROCESSOR_LINE.search(_blank_comments(source)):  # a macro may balance what the scan cannot
            raise LoopGuardError(_line_of(source, getattr(exc, "at", 0)), "brackets that do not balance as written, in a text with a "
                                    "preprocessor line: the lab's loop guard cannot find its loops") from None
        return source  # a syntax error: the compiler says where, and nothing runs
    except RecursionError:  # statements nested hundreds deep: refused, never compiled unguarded
        raise LoopGuardError(1, "statements nested too deep for the lab's loop guard") from None
    _refuse_directive_in_loop(source, points)
    out, last = [], 0
    for point in sorted(p for p, _, _ in points):
        out += [source[last:point], BREAK_HEAD]
        last = point
    out.append(source[last:])
    return "".join(out)


def _tokens(source: str) -> list[_Token]:
    code = _blank_comments(source)
    _refuse_hidden_text(source, code)
    for line in _PREPROCESSOR_LINE.finditer(code):
        _check_directive(source, code, line)
    code = _PREPROCESSOR_LINE.sub(lambda m: " " * len(m.group(0)), code)
    return [_Token(m.group(0), m.end()) for m in _TOKEN.finditer(code)]


def _blank_comments(source: str) -> str:
    """`source` with every comment turned to spaces (its newlines kept), so
    offsets and line numbers stay the source's."""
    return _COMMENT.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), source)


def _line_of(source: str, offset: int) -> int:
    return source.count("\n", 0, offset) + 1


def _refuse(source: str, offset: int, why: str):
    raise LoopGuardError(_line_of(source, offset), why)


def _refuse_hidden_text(source: str, code: str) -> None:
    """What would make the compiler's tokens differ from the scan's."""
    at = source.find("\\")
    if at >= 0:
        _refuse(source, at, "a backslash (a backslash-newline joins lines, which could hide a loop "
                            "from the lab's loop guard): write each line whole")
    reserved = re.search(rf"\b(?:{COUNTER}|{TURN})\b", code)
    if reserved:
        _refuse(source, reserved.start(), f"'{reserved.group(0)}' is the lab's loop guard's own name "
                                          "(a #define of it would switch the guard off): use another name")
    at = code.find("##")
    if at >= 0:
        _refuse(source, at, "'##' (token pasting could make a loop the lab's loop guard "
                            "cannot see): write the words out")
    for comment in _COMMENT.finditer(source):
        start = source.rfind("\n", 0, comment.start()) + 1
        if "\n" in comment.group(0) and code[start:comment.start()].lstrip().startswith("#") \
                or source[start:comment.start()].strip() == "" and _rest_is_directive(code, comment.end()):
            _refuse(source, comment.start(), "a comment leading into or running on from a preprocessor "
                                             "line: the lab's loop guard would read that line differently")


def _rest_is_directive(code: str, offset: int) -> bool:
    """Whether the text after a comment, on the comment's last line, is a directive."""
    end = code.find("\n", offset)
    return code[offset:end if end >= 0 else len(code)].lstrip().startswith("#")


def _check_directive(source: str, code: str, line: re.Match) -> None:
    text = line.group(0)
    match = _DIRECTIVE.match(text.strip())
    name, body = match.group(1), match.group(2)
    if set(re.findall(r"[A-Za-z_]\w*", text)) & set(_LOOP_WORDS):
        _refuse(source, line.start(), "a loop in a preprocessor line (#define) cannot be guarded "
                                      "against running forever: write the loop in the function")
    if name == "define" and not _is_plain_macro(body):
        _refuse(source, line.start(), "a #define of or with ';', '{', '}', unbalanced brackets or a "
                                      "statement word (if, else...) could supply a loop's head or body "
                                      "unseen by the lab's loop guard")


def _is_plain_macro(body: str) -> bool:
    """A macro's text (name and parameters included) with balanced ( ) [ ]
    and no statement punctuation."""
    if any(c in body for c in ";{}") or set(re.findall(r"[A-Za-z_]\w*", body)) & _STATEMENT_WORDS:
        return False
    depth = []
    for c in body:
        if c in "([":
            depth.append(_CLOSING[c])
        elif c in ")]":
            if not depth or depth.pop() != c:
                return False
    return not depth


class _Unbalanced(Exception):
    pass


def _insertion_points(tokens: list[_Token]) -> list[tuple[int, int, int]]:
    """(insertion offset, loop start, end of what must be read as written) per loop."""
    points, do_tails = [], set()
    for index, token in enumerate(tokens):
        try:
            _add_point(tokens, index, points, do_tails)
        except _Unbalanced as exc:
            exc.at = token.end  # the loop whose brackets did not close
            raise
    return points


def _add_point(tokens, index, points, do_tails) -> None:
    token = tokens[index]
    start = token.end - len(token.text)
    if token.text == "do":
        tail = _statement_end(tokens, index + 1) + 1
        end = token.end
        if tail < len(tokens) and tokens[tail].text == "while":
            do_tails.add(tail)  # `} while (c);` ends the do: not a loop of its own
            end = tokens[_statement_end(tokens, index)].end
        points.append((token.end, start, end))
    elif token.text in ("for", "while") and index not in do_tails:
        head_end = tokens[_closing(tokens, index + 1)].end
        points.append((head_end, start, head_end))


def _refuse_directive_in_loop(source: str, points) -> None:
    code = _blank_comments(source)
    lines = [m.start() for m in _PREPROCESSOR_LINE.finditer(code)]
    for _, start, end in points:
        inside = [at for at in lines if start < at < end]
        if inside:
            _refuse(source, inside[0], "a preprocessor line inside a loop's head (or between a 'do' "
                                       "and its 'while'): the lab's loop guard could be hidden from "
                                       "the compiler")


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
