"""`lighting-explorer export-glsl SCENE.json --out DIR`."""
from __future__ import annotations

import argparse

from app.command_line import output_path
from app.scene.errors import SceneError


def export_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The export command's arguments, on whatever parser the CLI gives it."""
    parser.add_argument("scene", metavar="SCENE.json", help="a scene file (or one of our PNGs)")
    parser.add_argument("--out", required=True, type=output_path, metavar="DIR",
                        help="folder for mesh.vert, mesh.frag, mesh.geom (flat) and README.txt")
    return parser


def run_export(args: argparse.Namespace) -> int:
    """Write the scene's program; SceneError (or MeshError) on bad input."""
    from app.api import load_scene
    from app.overrides import check_scene_mesh
    from app.export.folder import InTheWay
    from app.export.glsl import export_glsl, load_scene_mesh

    scene = load_scene(args.scene)
    check_scene_mesh(scene, args.scene)  # a missing mesh is told as the scene's
    mesh = load_scene_mesh(scene)
    try:
        export_glsl(scene, args.out, mesh)
    except OSError as exc:
        # What is in the way is named itself (DIR/mesh.frag); a failure while
        # writing names DIR, not the staging folder beside it.
        where = exc.filename if isinstance(exc, InTheWay) else args.out
        raise SceneError(where, "", f"cannot write the GLSL files: {exc.strerror or exc}") from None
    return 0
