"""`lighting-explorer render SCENE.json --out OUT.png [--size WxH] [--shading MODE]
[--mesh M] [--material P] [--terms] [--force] [--max-error LEVELS]`: one scene to one PNG, without a window."""
from __future__ import annotations

import argparse

from app.command_line import UsageError, output_path
from app.output_checks import check_output, force_argument, mesh_file, preset_file, scene_preset_file

RENDER_STEPS = ("reading the scene", "loading the mesh", "drawing", "writing the PNG")


def scene_arguments(parser: argparse.ArgumentParser) -> None:
    """--mesh and --material, which the window takes too."""
    parser.add_argument("--mesh", metavar="M", help="an .obj (or .ply/.stl/.off/.glb) file, or builtin:NAME")
    parser.add_argument("--material", metavar="P", help="a preset name (emerald, gold…) or a preset .json")


def render_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scene", metavar="SCENE.json", help="a scene file (or one of our PNGs)")
    parser.add_argument("--out", required=True, type=output_path, metavar="OUT.png")
    parser.add_argument("--size", metavar="WxH")
    parser.add_argument("--shading", metavar="MODE", help="flat, gouraud or phong")
    parser.add_argument("--terms", action="store_true",
                        help="write the terms view: ambient | diffuse | specular | sum, one 4W×H PNG")
    parser.add_argument("--max-error", type=max_error_levels, default=0.0, metavar="LEVELS",
                        help="draw the coarsest level of detail whose picture stays within LEVELS (8-bit "
                             "levels) of the full mesh's outside at most 0.1%% of its pixels (Phong; the "
                             "levels are built first); default 0: the full mesh")
    scene_arguments(parser)
    force_argument(parser)


def max_error_levels(text: str) -> float:
    """argparse `type` of --max-error: a number from 0 to 255, refused at once."""
    from app.render.headless import HeadlessRenderer
    from app.scene.errors import SceneError
    try:
        return HeadlessRenderer.check_max_error(float(text))
    except (ValueError, SceneError):
        raise argparse.ArgumentTypeError(f"expected a number of 8-bit levels from 0 to 255, got {text!r}") from None


def run_render(args: argparse.Namespace) -> int:
    from app.api import load_scene
    from app.overrides import apply_overrides, check_scene_mesh
    from app.progress import Progress
    from app.render.headless import HeadlessRenderer
    from app.render.terms import terms_strip
    from app.scene.png import write_png

    with Progress("render", steps=RENDER_STEPS) as progress:
        scene = load_scene(args.scene)
        if args.mesh is None:  # --mesh is checked as it is applied
            check_scene_mesh(scene, args.scene)
        scene = apply_overrides(scene, size=args.size, shading=args.shading,
                                mesh=args.mesh, material=args.material)
        check_output(args.out, [args.scene, mesh_file(scene.mesh.source), preset_file(args.material),
                                scene_preset_file(args.scene)], force=args.force)
        with HeadlessRenderer(scene.image.width, scene.image.height) as renderer:
            progress.next()
            renderer.prepare(scene)
            progress.next()
            image = (terms_strip(renderer.render_terms(scene)) if args.terms
                     else renderer.render(scene, max_error=args.max_error))
        progress.next()
        try:
            write_png(args.out, image, scene)
        except OSError as exc:
            raise UsageError(f"{args.out}: cannot write the PNG: {exc.strerror or exc}") from None
        progress.next()
    return 0
