"""Dump the mesh programs of main at 6ac2b00 (before the lighting options) as
compiled text: run from the repository root, `python tests/data/lecture_programs/dump.py`."""
import subprocess, sys
sys.path.insert(0, "tests")
from glsl_text import program_text
from app.render.programs import stage_source, STAGES
BASE = "6ac2b00"
def old(name):
    return subprocess.run(["git", "show", f"{BASE}:app/shaders/{name}.glsl"], capture_output=True, text=True, check=True).stdout
ns = {}
exec(subprocess.run(["git", "show", f"{BASE}:app/render/variant.py"], capture_output=True, text=True, check=True).stdout, ns)
Variant = ns["Variant"]
VARIANTS = [("flat", True, ("point",)), ("flat", False, ("directional", "spot")),
            ("gouraud", True, ("point", "spot")), ("gouraud", False, ("directional",)),
            ("phong", True, ("point", "directional", "spot", "point")), ("phong", False, ("spot",))]
includes = {n: old(n) for n in ("phong", "face", "fullscreen")}
for shading, two, lights in VARIANTS:
    v = Variant(shading, two, lights)
    for arg, macro in STAGES.items():
        if arg == "geometry_shader" and shading != "flat":
            continue
        text = program_text(stage_source(old("mesh"), macro, v.defines()), includes)
        name = f"{shading}-{'two' if two else 'one'}-{'-'.join(lights)}.{macro.split('_')[0].lower()}.glsl"
        open(f"tests/data/lecture_programs/{name}", "w").write(text + "\n")
