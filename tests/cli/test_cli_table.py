"""The command line's shape: every subcommand listed by --help with its line,
one version everywhere, `python -m app` the same program."""
from __future__ import annotations

import subprocess
import sys
import tomllib

import pytest

import app
from app.cli import SUBCOMMANDS, main
from repo_paths import ROOT

# The subcommands the README documents: each must stay in the table.
DOCUMENTED = ["render", "bench", "sweep", "export-glsl"]


def test_help_lists_every_subcommand_with_its_line(capsys):
    with pytest.raises(SystemExit) as done:
        main(["--help"])
    assert done.value.code == 0
    out = capsys.readouterr().out
    assert set(DOCUMENTED) <= set(SUBCOMMANDS)
    for name, command in SUBCOMMANDS.items():
        lines = [line.split() for line in out.splitlines()]
        assert [name, *command.help.split()] in lines, (name, out)


@pytest.mark.parametrize("name", DOCUMENTED)
def test_each_subcommand_has_its_own_help(capsys, name):
    with pytest.raises(SystemExit) as done:
        main([name, "--help"])
    assert done.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith(f"usage: lighting-explorer {name} ") and "--out" in out


def test_version_is_written_once_and_printed(capsys):
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert "version" not in project["project"] and "version" in project["project"]["dynamic"]
    assert project["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "app.__version__"}
    with pytest.raises(SystemExit) as done:
        main(["--version"])
    assert done.value.code == 0
    assert capsys.readouterr().out == f"lighting-explorer {app.__version__}\n"
    assert app.__version__.count(".") == 2 and all(part.isdigit() for part in app.__version__.split("."))


def test_python_dash_m_app_runs_the_same_cli():
    done = subprocess.run([sys.executable, "-m", "app", "rendr"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert done.stderr.startswith("lighting-explorer: no subcommand or scene file named 'rendr' (subcommands: render,")
    done = subprocess.run([sys.executable, "-m", "app", "--version"], capture_output=True, text=True, timeout=60)
    assert (done.returncode, done.stdout) == (0, f"lighting-explorer {app.__version__}\n")
