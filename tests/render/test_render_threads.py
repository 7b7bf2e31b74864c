"""llvmpipe's rasteriser thread count (LP_NUM_THREADS) changes no pixel.

benchmarks/bench_vtk.py --profile times the core's frame under each count
(a lever when another process competes for the cores); this is what makes
it a lever that needs no other check: each count renders the same bytes.
"""
from __future__ import annotations

import os
import subprocess
import sys
import numpy as np
import pytest

from repo_paths import ROOT

RENDER = """
import sys
import numpy as np
from app.render.headless import HeadlessRenderer
from app.scene.model import Camera, ImageSize, Light, MeshSpec, Scene
spot = Light(type="spot", position=(1.5, 2.0, 2.5), direction=(-0.5, -0.7, -1.0), cutoff_deg=35.0,
             exponent=8.0, attenuation=(1.0, 0.05, 0.0))
scene = Scene(mesh=MeshSpec("builtin:icosphere:6"), lights=(spot,), camera=Camera(eye=(0.0, 0.4, 2.6)),
              image=ImageSize(320, 180))
with HeadlessRenderer(320, 180) as renderer:
    renderer.render(scene)
    np.save(sys.argv[1], renderer.render(scene))  # the second frame: the GPU copy in cache order
"""


def rendered(tmp_path, threads: str | None) -> np.ndarray:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    env.pop("LP_NUM_THREADS", None)
    if threads is not None:
        env["LP_NUM_THREADS"] = threads
    out = tmp_path / f"frame-{threads}.npy"
    subprocess.run([sys.executable, "-c", RENDER, str(out)], check=True, env=env, cwd=ROOT, timeout=300)
    return np.load(out)


@pytest.mark.parametrize("threads", ["0", "1", "3"])
def test_every_thread_count_renders_the_same_bytes(tmp_path, threads):
    default = rendered(tmp_path, None)
    assert default.std() > 0  # a picture, not a cleared target
    assert np.array_equal(rendered(tmp_path, threads), default)
