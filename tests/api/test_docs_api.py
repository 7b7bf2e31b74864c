"""docs/api.md's examples run as written: every ```python block in order, in
one namespace, in an empty folder; each ```text block right after one is
what that block prints."""
from __future__ import annotations

import contextlib
import io
import re

from repo_paths import ROOT

DOC = ROOT / "docs" / "api.md"
BLOCK = re.compile(r"^```(\w+)\n(.*?)^```$", re.S | re.M)


def blocks() -> list[tuple[str, str]]:
    return [(kind, text) for kind, text in BLOCK.findall(DOC.read_text(encoding="utf-8"))]


def test_the_api_page_runs_as_written(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    found = blocks()
    assert sum(kind == "python" for kind, _ in found) >= 8
    namespace: dict = {}
    printed = ""
    for kind, text in found:
        if kind == "python":
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                exec(compile(text, str(DOC), "exec"), namespace)  # noqa: S102 (the page's own code)
            printed = out.getvalue()
        else:
            assert kind == "text" and printed == text, (text, printed)
            printed = ""
    assert sorted(p.name for p in tmp_path.iterdir()) == ["gold.png"]
