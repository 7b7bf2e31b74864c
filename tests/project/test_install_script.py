"""install.sh refuses, in one line and before installing anything, what it
cannot set up: no apt-get, a Python older than 3.11, an unknown argument."""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

from repo_paths import ROOT

INSTALL = ROOT / "install.sh"


def tools(folder: Path, *names: str) -> Path:
    """A PATH folder holding only the named system tools."""
    folder.mkdir(exist_ok=True)
    for name in names:
        (folder / name).symlink_to(shutil.which(name))
    return folder


def fake(folder: Path, name: str, body: str) -> None:
    (folder / name).write_text("#!/bin/sh\n" + body + "\n")
    (folder / name).chmod(0o755)


def run(folder: Path, *args: str):
    env = {"PATH": str(folder), "HOME": os.environ.get("HOME", "/root")}
    return subprocess.run([shutil.which("bash"), str(INSTALL), *args], env=env, capture_output=True,
                          text=True, timeout=60)


@pytest.fixture
def path(tmp_path):
    return tools(tmp_path / "bin", "dirname")


def test_no_apt_get_fails_in_one_line(path):
    done = run(path)
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and done.stderr.startswith("install.sh: no apt-get here:"), done.stderr


def test_an_old_python_is_refused_before_anything_is_installed(path, tmp_path):
    installed = tmp_path / "apt-get ran"
    fake(path, "apt-get", f"touch '{installed}'")
    fake(path, "sudo", f"touch '{installed}'")
    fake(path, "python3", 'case "$2" in *platform*) echo 3.10.4;; esac; exit 1')
    done = run(path)
    assert done.returncode == 1 and not installed.exists()
    assert done.stderr == ("install.sh: python3 is Python 3.10.4; Lighting Explorer needs 3.11 or newer "
                           "(PYTHON=python3.12 ./install.sh picks another)\n")


def test_an_unknown_argument_is_refused(path):
    done = run(path, "--devv")
    assert (done.returncode, done.stderr) == (1, "install.sh: unknown argument '--devv' (usage: ./install.sh [--dev])\n")
