"""Imports go one way (docs/gui.md): scene → mesh → model → render → ui; no
module of app/ imports itself back through others; app/ui's folders form no
cycle; the base of app/ui (state, files, widgets, layout, docking, plots) imports no feature
and no feature imports the composition root (app/ui/window). The graph is read
with ast from the files, imports inside functions included, those under
`if TYPE_CHECKING:` left out (they never run). Each check is also fed a small
made-up graph it must reject, so a check that cannot fail is caught too."""
from __future__ import annotations

import ast
from pathlib import Path

from repo_paths import ROOT

LAYERS = ("scene", "mesh", "model", "render", "ui")        # lower to upper
UI_BASE = ("state", "files", "widgets", "layout", "docking", "plots")  # under app.ui
UI_FEATURES = ("analysis", "code", "lab", "sweep", "world", "view", "panels", "tour", "lobe", "figures")
UI_ROOT = "window"                                          # the composition root's folder


def module_names(package_dir: Path) -> dict[str, tuple[Path, bool]]:
    """{dotted name: (file, is a package)} of every .py under package_dir."""
    found = {}
    for path in sorted(package_dir.rglob("*.py")):
        parts = list(path.relative_to(package_dir.parent).with_suffix("").parts)
        is_package = parts[-1] == "__init__"
        found[".".join(parts[:-1] if is_package else parts)] = (path, is_package)
    return found


def _type_checking(node: ast.If) -> bool:
    test = node.test
    return getattr(test, "id", None) == "TYPE_CHECKING" or getattr(test, "attr", None) == "TYPE_CHECKING"


def _imported(tree: ast.Module):
    """Every Import and ImportFrom node that can run, at any depth."""
    stack = [tree]
    while stack:
        node = stack.pop()
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _type_checking(child):
                stack.append(ast.Module(body=child.orelse, type_ignores=[]))  # the else branch runs
                continue
            if isinstance(child, (ast.Import, ast.ImportFrom)):
                yield child
            stack.append(child)


def import_graph(package_dir: Path) -> dict[str, set[str]]:
    """{module: the modules of the package it imports}. `from a.b import c`
    is an arrow to a.b.c where c is a module, else to a.b."""
    modules = module_names(package_dir)

    def known(name: str) -> str | None:
        while name and name not in modules:
            name = name.rpartition(".")[0]
        return name or None

    graph: dict[str, set[str]] = {}
    for name, (path, is_package) in modules.items():
        here = name if is_package else name.rpartition(".")[0]
        arrows = graph.setdefault(name, set())
        for node in _imported(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                targets = [known(alias.name) for alias in node.names]
            else:
                base = node.module or ""
                if node.level:
                    parts = here.split(".")[:len(here.split(".")) - (node.level - 1)]
                    base = ".".join(parts + ([node.module] if node.module else []))
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in modules else known(base)
                           for a in node.names]
            arrows.update(t for t in targets if t and t != name)
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected groups of more than one node (Tarjan, iterative)."""
    index, low, on_stack, stack, found, counter = {}, {}, set(), [], [], 0
    for start in graph:
        if start in index:
            continue
        work = [(start, iter(sorted(graph.get(start, ()))))]
        index[start] = low[start] = counter = counter + 1
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is None:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    group = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        group.append(member)
                        if member == node:
                            break
                    if len(group) > 1:
                        found.append(sorted(group))
            elif child not in index:
                index[child] = low[child] = counter = counter + 1
                stack.append(child)
                on_stack.add(child)
                work.append((child, iter(sorted(graph.get(child, ())))))
            elif child in on_stack:
                low[node] = min(low[node], index[child])
    return found


def ui_part(module: str) -> str | None:
    """The folder (or top module) of app.ui a module is in: 'state', 'widgets'…"""
    parts = module.split(".")
    return parts[2] if parts[:2] == ["app", "ui"] and len(parts) > 2 else None


def ui_folder_graph(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    folders: dict[str, set[str]] = {}
    for source, targets in graph.items():
        if ui_part(source):
            folders.setdefault(ui_part(source), set()).update(
                ui_part(t) for t in targets if ui_part(t) and ui_part(t) != ui_part(source))
    return folders


def wrong_way_in_ui(graph: dict[str, set[str]]) -> list[str]:
    """Arrows from the base to anything else of app.ui, and from a feature to the composition root."""
    wrong = []
    for source, targets in graph.items():
        for target in targets:
            if ui_part(source) in UI_BASE and ui_part(target) and ui_part(target) not in UI_BASE:
                wrong.append(f"{source} -> {target}")
            if ui_part(source) in UI_FEATURES and ui_part(target) == UI_ROOT:
                wrong.append(f"{source} -> {target}")
    return sorted(wrong)


def layer(module: str) -> int | None:
    parts = module.split(".")
    return LAYERS.index(parts[1]) if len(parts) > 1 and parts[0] == "app" and parts[1] in LAYERS else None


def upward(graph: dict[str, set[str]]) -> list[str]:
    """Arrows from a lower layer to an upper one (scene importing render, say)."""
    return sorted(f"{s} -> {t}" for s, targets in graph.items() for t in targets
                  if layer(s) is not None and layer(t) is not None and layer(s) < layer(t))


APP = import_graph(ROOT / "app")


def test_the_graph_is_app_itself():
    """Guards the checks below against an empty or misread graph."""
    assert "app.ui.state.ui_state" in APP["app.ui.state.actions"]
    assert "app.scene.model" in APP["app.render.renderer"]
    assert len(APP) > 150


def test_no_module_of_app_imports_itself_back():
    assert cycles(APP) == []


def test_app_ui_folders_form_no_cycle():
    assert cycles(ui_folder_graph(APP)) == []


def test_ui_base_imports_no_feature():
    """The ui base imports no feature and no feature the composition root."""
    assert wrong_way_in_ui(APP) == []


def test_lower_layers_import_no_upper_one():
    assert upward(APP) == []


# The checks, fed graphs they must reject.

def test_a_cycle_is_found_and_a_chain_is_not():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": {"c"}, "c": set()}) == []


def test_a_cycle_between_ui_folders_is_found():
    graph = {"app.ui.view.draw": {"app.ui.analysis.state"}, "app.ui.analysis.input": {"app.ui.view.input"}}
    assert cycles(ui_folder_graph(graph)) == [["analysis", "view"]]


def test_a_base_to_feature_and_a_feature_to_root_arrow_are_found():
    graph = {"app.ui.state.ui_state": {"app.ui.lab.state", "app.ui.files.settings"},
             "app.ui.layout": {"app.ui.widgets"},
             "app.ui.world.panel": {"app.ui.window.app", "app.ui.view.draw"}}
    assert wrong_way_in_ui(graph) == ["app.ui.state.ui_state -> app.ui.lab.state",
                                      "app.ui.world.panel -> app.ui.window.app"]


def test_an_upward_layer_arrow_is_found():
    graph = {"app.scene.model": {"app.render.renderer"}, "app.render.frame": {"app.scene.model"},
             "app.mesh.load": {"app.scene.errors", "app.messages"}}
    assert upward(graph) == ["app.scene.model -> app.render.renderer"]


def test_import_reader_scope(tmp_path):
    """The reader sees function level and relative imports but not type checking."""
    package = tmp_path / "pkg"
    (package / "sub").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "sub" / "__init__.py").write_text("from .b import thing\n")
    (package / "sub" / "b.py").write_text("thing = 1\n")
    (package / "a.py").write_text(
        "from typing import TYPE_CHECKING\n"
        "if TYPE_CHECKING:\n    from pkg import c\nelse:\n    import pkg.sub\n"
        "def later():\n    from .sub import b\n    from . import c\n")
    (package / "c.py").write_text("import pkg.a\n")
    graph = import_graph(package)
    assert graph["pkg.a"] == {"pkg.sub", "pkg.sub.b", "pkg.c"}   # the else branch runs; c from later()
    assert graph["pkg.sub"] == {"pkg.sub.b"}
    assert graph["pkg.c"] == {"pkg.a"}
    assert cycles(graph) == [["pkg.a", "pkg.c"]]
    (package / "a.py").write_text("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from pkg import c\n")
    assert cycles(import_graph(package)) == []
