"""Peak memory of loading a mesh, measured on a child process (os.wait4's
ru_maxrss) above the child's peak for a tiny mesh of the same format, within
the bound docs/limits.md states per format (app.mesh.limits.PEAK_MEMORY_FACTOR);
and running out of memory anywhere in loading is one line (issue 20: a
16 MB OBJ peaked at 1.0 GB; under a memory limit a 33-line traceback)."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from app.mesh.limits import PEAK_MEMORY_FACTOR

from repo_paths import ROOT
N = 260  # a grid of N x N vertices: a few MB in every format


def _grid():
    xs, ys = np.meshgrid(np.arange(N), np.arange(N))
    vertices = np.stack([xs.ravel() / N, ys.ravel() / N, np.sin(xs.ravel() * 0.1) * 0.1], 1)
    i = np.arange(N - 1)
    i, j = np.meshgrid(i, i)
    a = (j * N + i).ravel()
    return vertices, np.stack([a, a + 1, a + N + 1, a + N], 1)


def _ply_header(kind, vertices, faces):
    return (f"ply\nformat {kind} 1.0\nelement vertex {len(vertices)}\nproperty float x\nproperty float y\n"
            f"property float z\nelement face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n")


def write(kind: str, path: Path, tiny: bool = False) -> Path:
    vertices, quads = _grid()
    if tiny:
        vertices, quads = vertices[[0, 1, N + 1, N]], np.array([[0, 1, 2, 3]])
    rows = "".join(f"{x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in vertices)
    corners = "".join(f"4 {a} {b} {c} {d}\n" for a, b, c, d in quads)
    if kind == "obj":
        path.write_text("".join("v " + r for r in rows.splitlines(True)) +
                        "".join(f"f {a + 1} {b + 1} {c + 1}\nf {a + 1} {c + 1} {d + 1}\n" for a, b, c, d in quads))
    elif kind == "obj-quads":
        path.write_text("".join("v " + r for r in rows.splitlines(True)) +
                        "".join(f"f {a + 1} {b + 1} {c + 1} {d + 1}\n" for a, b, c, d in quads))
    elif kind == "ply-ascii":
        path.write_text(_ply_header("ascii", vertices, quads) + rows + corners)
    elif kind == "ply-binary":
        records = np.zeros(len(quads), dtype=[("n", "u1"), ("i", "<i4", (4,))])
        records["n"], records["i"] = 4, quads
        path.write_bytes(_ply_header("binary_little_endian", vertices, quads).encode()
                         + vertices.astype("<f4").tobytes() + records.tobytes())
    elif kind == "off":
        path.write_text(f"OFF\n{len(vertices)} {len(quads)} 0\n" + rows + corners)
    else:  # stl, glb: written by trimesh, as other programs write them
        import trimesh
        from trimesh.exchange.stl import export_stl_ascii
        triangles = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
        mesh = trimesh.Trimesh(vertices, triangles, process=False)
        if kind == "stl-ascii":
            path.write_text(export_stl_ascii(mesh))
        else:
            path.write_bytes(mesh.export(file_type=kind))
    return path


# A child's ru_maxrss counts the memory of the process it was forked from
# (before exec): a child of pytest never reads below pytest's own size. So
# each measured child is started by a small Python process of its own,
# which hands back its rusage.
_LAUNCHER = """
import os, subprocess, sys
child = subprocess.Popen([sys.executable, "-c", sys.argv[1]], stderr=subprocess.PIPE, text=True)
err = child.stderr.read()
_, status, usage = os.wait4(child.pid, 0)
print(usage.ru_maxrss * 1024, os.waitstatus_to_exitcode(status))
sys.stdout.write(err)
"""


def measured(code: str) -> tuple[int, int, str]:
    """(peak resident bytes, exit status, stderr) of `python -c code`."""
    done = subprocess.run([sys.executable, "-c", _LAUNCHER, code], env=dict(os.environ, PYTHONPATH=str(ROOT)),
                          capture_output=True, text=True, check=True)
    first, _, err = done.stdout.partition("\n")
    peak, status = (int(n) for n in first.split())
    return peak, status, err


def peak_bytes(path: Path, limit_bytes: int | None = None) -> tuple[int, int, str]:
    """(the child's peak resident bytes, its exit status, its stderr) for loading `path`."""
    code = ("import resource, sys\n"
            "from app.mesh.load import load_mesh\n"
            f"limit = {limit_bytes!r}\n"
            "if limit:\n"
            "    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))\n"
            "try:\n"
            f"    load_mesh({str(path)!r})\n"
            "except Exception as exc:\n"
            "    print(type(exc).__name__ + ': ' + str(exc), file=sys.stderr)\n"
            "    sys.exit(2)\n")
    return measured(code)


SUFFIX = {"obj": ".obj", "obj-quads": ".obj", "ply-ascii": ".ply", "ply-binary": ".ply", "off": ".off",
          "stl": ".stl", "stl-ascii": ".stl", "glb": ".glb"}


@pytest.mark.parametrize("kind", list(SUFFIX))
def test_peak_memory_stays_within_the_stated_bound(tmp_path, kind):
    big = write(kind, tmp_path / f"big{SUFFIX[kind]}")
    tiny = write(kind, tmp_path / f"tiny{SUFFIX[kind]}", tiny=True)
    base, status, err = peak_bytes(tiny)
    assert status == 0, err
    peak, status, err = peak_bytes(big)
    assert status == 0, err
    factor = (peak - base) / big.stat().st_size
    assert factor <= PEAK_MEMORY_FACTOR[kind], f"{kind}: {factor:.1f} x {big.stat().st_size} bytes"


def _address_space() -> int:
    """What a child's address space is once it has imported the loader (Linux)."""
    code = ("import app.mesh.load\n"
            "print(next(int(l.split()[1]) * 1024 for l in open('/proc/self/status') if l.startswith('VmSize')))")
    done = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, PYTHONPATH=str(ROOT)),
                          capture_output=True, text=True, check=True)
    return int(done.stdout)


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="reads VmSize from /proc (Linux)")
@pytest.mark.parametrize("kind", ["obj", "ply-ascii", "off", "ply-binary", "stl", "glb"])
def test_running_out_of_memory_while_loading_is_one_line(tmp_path, kind):
    big = write(kind, tmp_path / f"big{SUFFIX[kind]}")
    _, status, err = peak_bytes(big, limit_bytes=_address_space() + 3 * big.stat().st_size)
    assert status == 2, err
    assert err.count("\n") == 1 and err.startswith("MeshError: ") and "not enough memory" in err, err


def test_over_count_limit_refused_at_cost_of_its_bytes(tmp_path):
    """Issue 20: refusing a 168 MB file over the vertex limit took 1.6 GB.
    Here the limit is lowered in the child so that a few MB are over it."""
    def run(path):
        return measured("import sys, app.mesh.obj_reader as reader\n"
                        "reader.MAX_VERTICES = 1000\n"
                        "from app.mesh.load import load_mesh\n"
                        "from app.mesh.errors import MeshError\n"
                        "try:\n"
                        f"    load_mesh({str(path)!r})\n"
                        "except MeshError as exc:\n"
                        "    print(exc, file=sys.stderr); sys.exit(2)\n")
    big = write("obj", tmp_path / "big.obj")
    base, status, err = run(write("obj", tmp_path / "tiny.obj", tiny=True))
    assert status == 0, err
    peak, status, err = run(big)
    assert status == 2 and f"{N * N} vertices, more than the 1000" in err, err
    assert peak - base <= 1.5 * big.stat().st_size, (peak - base) / big.stat().st_size
