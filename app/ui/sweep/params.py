"""What the Sweep window can vary: one table of parameters, each a scene key
path (as `lighting-explorer sweep --vary` takes it) with the values first
offered. The lighting options come from the scene model's own lists
(SPECULAR_MODELS, MISTAKES), so a new specular model or mistake appears here
by itself. Values are parsed and validated by app.sweep.plan, the same code
the command line uses; nothing here checks a value."""
from __future__ import annotations

from dataclasses import dataclass, replace

from app.scene.errors import SceneError
from app.scene.light_types import kind_of
from app.scene.model import LIGHT_TYPES, MISTAKES, SHADING_MODES, SPECULAR_MODELS, Scene
from app.sweep.plan import Vary, parse_vary

LIGHT = "{light}"  # stands for the selected light's index in a key


@dataclass(frozen=True)
class Parameter:
    """One sweepable parameter. `mistake`: the key is lighting.mistakes and the
    two values are the scene's mistakes without and with this one."""
    label: str
    key: str
    values: str = ""
    mistake: str | None = None

    def key_for(self, light: int) -> str:
        return self.key.replace(LIGHT, str(light))


LECTURE_PARAMETERS = (
    Parameter("α (shininess)", "material.shininess", "3,10,100"),
    Parameter("material preset", "material", "emerald,gold,chrome"),   # as `sweep --vary material=…`
    Parameter("ka strength", "material.ambient", "0,1,2"),
    Parameter("kd strength", "material.diffuse", "0.25,0.5,1"),
    Parameter("ks strength", "material.specular", "0,0.5,1"),
    Parameter("δ (cone)", f"lights[{LIGHT}].cutoff_deg", "10,20,40"),
    Parameter("soft edge", f"lights[{LIGHT}].edge_deg", "0,5,10"),
    Parameter("spot exponent", f"lights[{LIGHT}].exponent", "0,8,64"),
    Parameter("attenuation a", f"lights[{LIGHT}].attenuation[0]", "1,2,4"),
    Parameter("attenuation b", f"lights[{LIGHT}].attenuation[1]", "0,0.5,1"),
    Parameter("attenuation c", f"lights[{LIGHT}].attenuation[2]", "0,0.5,1"),
    Parameter("shading mode", "shading", ",".join(SHADING_MODES)),
    Parameter("mesh", "mesh.source", "builtin:icosphere:1,builtin:icosphere:2,builtin:icosphere:3,builtin:teapot"),
    Parameter("light type", f"lights[{LIGHT}].type", ",".join(LIGHT_TYPES)),
)


def sweep_parameters() -> tuple[Parameter, ...]:
    """The lecture's parameters, then the lighting options and each mistake."""
    options = (Parameter("specular model", "lighting.specular", ",".join(SPECULAR_MODELS)),)
    mistakes = tuple(Parameter(f"mistake: {m}", "lighting.mistakes", mistake=m) for m in MISTAKES)
    return LECTURE_PARAMETERS + options + mistakes


def parameter(label: str) -> Parameter:
    """The parameter a picker shows as `label` (KeyError if none)."""
    return {p.label: p for p in sweep_parameters()}[label]


def _mistake_vary(p: Parameter, base: Scene) -> Vary:
    others = [m for m in base.lighting.mistakes if m != p.mistake]
    values = f"{_json_list(others)},{_json_list([*others, p.mistake])}"
    vary = parse_vary(f"{p.key}={values}", base)
    return replace(vary, labels=(f"without {p.mistake}", f"with {p.mistake}"))


def _json_list(names: list[str]) -> str:
    return "[" + ",".join(f'"{n}"' for n in names) + "]"


def make_vary(p: Parameter, values: str, base: Scene, light: int) -> Vary:
    """The parameter across `values` (text as --vary takes it, e.g. `3,10,100`);
    SceneError with one line when a value does not fit the scene."""
    if p.mistake is not None:
        return _mistake_vary(p, base)
    if p.key.endswith(".edge_deg") and 0 <= light < len(base.lights) and not kind_of(base.lights[light]).has_cone:
        raise SceneError("Sweep", p.key_for(light),
                         f"only a spot light has a soft edge (light {light + 1} is {base.lights[light].type})")
    return parse_vary(f"{p.key_for(light)}={values}", base)
