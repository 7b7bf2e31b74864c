"""Checks, with the installed wheel's Python, the PNGs .ci/run rendered in
the working folder, then renders every shipped preset through the CLI.
Exits non-zero (an AssertionError) at the first thing that is wrong."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from PIL import Image

import app
from app.cli import main
from app.scene import ImageSize, Scene, list_presets, load_preset, presets_dir

PRESET_COUNT = 29  # one per row of the classic materials table


def inside_the_venv(path) -> bool:
    return Path(str(path)).resolve().is_relative_to(Path(sys.prefix).resolve())


def checked_png(path: str, width: int, height: int) -> Scene:
    """The PNG is whole, of the size asked, shows more than the background,
    and carries its scene; that scene is returned."""
    with Image.open(path) as png:
        png.verify()
    image = np.asarray(Image.open(path).convert("RGB"))
    assert image.shape == (height, width, 3), f"{path}: {image.shape}"
    scene = app.load_scene(path)
    background = np.round(255 * np.asarray(scene.background))
    assert (np.abs(image - background).max(axis=2) > 8).mean() > 0.05, f"{path}: no mesh drawn"
    return scene


def main_checks() -> None:
    assert inside_the_venv(app.__file__), f"app imported from {app.__file__}, not the wheel"
    assert inside_the_venv(presets_dir()), f"presets read from {presets_dir()}"
    assert checked_png("default.png", 800, 600) == Scene(), "default.png is not the default scene"
    gold = checked_png("gold.png", 160, 120).material
    assert gold == load_preset("gold") and gold.name == "gold", gold
    names = [name for name, _ in list_presets()]
    assert len(names) == PRESET_COUNT, names
    Path("small.json").write_text('{"image": {"width": 64, "height": 48}}')
    for name in names:
        assert main(["render", "small.json", "--out", f"preset-{name}.png", "--material", name]) == 0, name
        assert checked_png(f"preset-{name}.png", 64, 48).material == load_preset(name), name
    twice_in_one_renderer()
    print(f"ci: default.png, gold.png, all {len(names)} presets and one scene twice in one renderer "
          f"rendered from the wheel in {Path.cwd()}")


def twice_in_one_renderer() -> None:
    """The second frame reorders the mesh for the vertex cache: without the
    `fast` extra (no compiler here), by the numpy-only order; same pixels."""
    import importlib.util
    assert importlib.util.find_spec("meshoptimizer") is None, "meshoptimizer installed without the fast extra"
    scene = Scene(image=ImageSize(96, 72))
    with app.HeadlessRenderer(96, 72) as renderer:
        first, second = renderer.render(scene), renderer.render(scene)
        assert renderer.renderer.gpu_mesh(scene.mesh).order.vertices is not None, "not reordered"
    assert np.array_equal(first, second), "the reordered mesh drew other pixels"


if __name__ == "__main__":
    main_checks()
