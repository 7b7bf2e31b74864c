"""`render` and `bench` show a progress bar on a terminal (stderr a TTY, here
a pseudo-terminal) once the work has taken the delay, and print nothing extra
when stderr is not a terminal. The delay is set through the environment, so
no test depends on how long the work takes."""
from __future__ import annotations

import fcntl
import json
import os
import pty
import struct
import subprocess
import sys
import termios
import threading

import numpy as np
import pytest
from PIL import Image

import app.bench.cli as bench_cli
from app.bench.config import BenchConfig
from app.bench.run import measurement_count
from app.cli import RENDER_STEPS, main
from app.progress import DELAY_VARIABLE

SMALL = {"image": {"width": 64, "height": 48}, "mesh": {"source": "builtin:icosphere:2"}}
TINY_BENCH = BenchConfig(width=32, height=24, levels=(0, 1), frames=1, warmup=0, uber_levels=(1,))


def terminal() -> tuple[int, int]:
    """(master, slave) of a pseudo-terminal 100 columns wide (tqdm draws to the width)."""
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))
    return master, slave


def read_all(master: int) -> str:
    chunks = []
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: every slave end is closed
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(master)
    return b"".join(chunks).decode("utf-8", "replace")


def render_on_terminal(tmp_path, delay: str) -> tuple[int, str]:
    scene = tmp_path / "s.json"
    scene.write_text(json.dumps(SMALL))
    master, slave = terminal()
    env = {**os.environ, DELAY_VARIABLE: delay}
    proc = subprocess.Popen([sys.executable, "-m", "app.cli", "render", str(scene), "--out", str(tmp_path / "o.png")],
                            stdin=slave, stdout=slave, stderr=slave, env=env)
    os.close(slave)
    output = read_all(master)
    return proc.wait(timeout=120), output


def test_render_on_a_terminal_shows_each_step(tmp_path):
    code, output = render_on_terminal(tmp_path, delay="0")
    assert code == 0, output
    for step in RENDER_STEPS:
        assert f"render: {step}" in output, output
    assert f"{len(RENDER_STEPS)}/{len(RENDER_STEPS)}" in output
    assert output.endswith("\r")  # the bar is cleared: the terminal is left as it was
    assert np.asarray(Image.open(tmp_path / "o.png")).shape == (48, 64, 3)


def test_render_on_a_terminal_is_quiet_until_the_delay(tmp_path):
    code, output = render_on_terminal(tmp_path, delay="3600")
    assert (code, output) == (0, "")


def test_no_progress_without_a_terminal(tmp_path):
    """Render without a terminal prints nothing whatever the delay."""
    scene = tmp_path / "s.json"
    scene.write_text(json.dumps(SMALL))
    done = subprocess.run([sys.executable, "-m", "app.cli", "render", str(scene), "--out", str(tmp_path / "o.png")],
                          capture_output=True, text=True, timeout=120, env={**os.environ, DELAY_VARIABLE: "0"})
    assert (done.returncode, done.stdout, done.stderr) == (0, "", "")


def test_a_refused_render_on_a_terminal_leaves_one_line(tmp_path):
    master, slave = terminal()
    proc = subprocess.Popen([sys.executable, "-m", "app.cli", "render", str(tmp_path / "missing.json"),
                             "--out", str(tmp_path / "o.png")], stdin=slave, stdout=slave, stderr=slave,
                            env={**os.environ, DELAY_VARIABLE: "0"})
    os.close(slave)
    output = read_all(master)
    assert proc.wait(timeout=120) == 2
    last = output.replace("\r\n", "\n").split("\r")[-1]   # what is left on the screen after the bar
    assert last.strip().startswith("lighting-explorer: ") and "missing.json" in last and last.count("\n") == 1


@pytest.fixture
def tiny_bench(monkeypatch):
    monkeypatch.setattr(bench_cli, "QUICK", TINY_BENCH)
    return measurement_count(TINY_BENCH) + 1  # + writing the report


def test_bench_on_a_terminal_counts_its_measurements(tmp_path, monkeypatch, capsys, tiny_bench):
    monkeypatch.setenv(DELAY_VARIABLE, "0")
    master, slave = terminal()
    shown = []
    reader = threading.Thread(target=lambda: shown.append(read_all(master)))
    reader.start()
    with open(slave, "w", closefd=True) as screen:
        monkeypatch.setattr(sys, "stderr", screen)
        assert main(["bench", "--quick", "--out", str(tmp_path / "report")]) == 0
        monkeypatch.setattr(sys, "stderr", sys.__stderr__)
    reader.join(timeout=60)
    output = shown[0]
    assert "bench:" in output and f"/{tiny_bench}" in output and f"{tiny_bench}/{tiny_bench}" in output, output
    printed = capsys.readouterr().out.splitlines()
    assert sum(line.startswith("[") for line in printed) == tiny_bench - 1   # the lines are all still there


def test_bench_without_a_terminal_prints_only_its_lines(tmp_path, monkeypatch, capsys, tiny_bench):
    monkeypatch.setenv(DELAY_VARIABLE, "0")
    assert main(["bench", "--quick", "--out", str(tmp_path / "report")]) == 0
    captured = capsys.readouterr()
    assert captured.err == ""
    assert sum(line.startswith("[") for line in captured.out.splitlines()) == tiny_bench - 1
