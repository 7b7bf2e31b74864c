"""Which program a scene needs: only its discrete choices (shading mode,
two-sidedness, the number and types of its lights) pick a variant. Everything a
slider moves is a uniform."""
from __future__ import annotations

from dataclasses import dataclass

from app.scene.model import Scene

_LIGHT_FUNCTIONS = {"point": "point_light", "directional": "directional_light", "spot": "spot_light"}

# Why each #define of a program's prelude is on, by macro name ({value} is the
# define's value). The code view shows these beside the source; a new define
# gets its reason here (a test checks every variant's defines have one). The
# stage macros are made in app/render/programs.py, one per compiled stage.
DEFINE_REASONS = {
    "VERTEX_SHADER": "this text is compiled as the vertex stage (Gouraud shading lights each vertex here)",
    "GEOMETRY_SHADER": "this text is compiled as the geometry stage (flat shading lights each triangle here)",
    "FRAGMENT_SHADER": "this text is compiled as the fragment stage (Phong shading lights each fragment here)",
    "SHADING_FLAT": "shading is flat: once per triangle, at its centroid, with the face normal",
    "SHADING_GOURAUD": "shading is Gouraud: once per vertex, the clamped colours interpolated",
    "SHADING_PHONG": "shading is Phong: once per fragment, with the interpolated normal",
    "NUM_LIGHTS": "the scene has {value} light(s): the length of every per-light uniform array",
    "TWO_SIDED": "two_sided is on: back faces are lit with the flipped normal",
    "HAS_POINT": "a point light is in the scene: point_light() and attenuation are compiled in",
    "HAS_DIRECTIONAL": "a directional light is in the scene: directional_light() is compiled in",
    "HAS_SPOT": "a spot light is in the scene: spot_light() and the cone are compiled in",
    "LIGHT_SUM": "the sum over the lights, each by its type's function, in the scene's order: {value}",
}
UNKNOWN_REASON = "(no reason recorded in app/render/variant.py DEFINE_REASONS)"


def define_name(key: str) -> str:
    """The macro's name: `LIGHT_SUM(P, N, V)` -> `LIGHT_SUM`."""
    return key.split("(", 1)[0]


def define_reason(key: str, value: str) -> str:
    """Why the define `key` (with `value`) is in a program's prelude."""
    reason = DEFINE_REASONS.get(define_name(key))
    return UNKNOWN_REASON if reason is None else reason.format(value=value)


def light_sum(functions: list[str]) -> str:
    """The body of the LIGHT_SUM macro: light i lit by functions[i]."""
    return "(" + " + ".join(f"{fn}({i}, P, N, V)" for i, fn in enumerate(functions)) + ")"


@dataclass(frozen=True)
class Variant:
    shading: str
    two_sided: bool
    light_types: tuple[str, ...]

    @classmethod
    def of(cls, scene: Scene) -> "Variant":
        return cls(scene.shading, scene.two_sided, tuple(l.type for l in scene.lights))

    def defines(self) -> dict[str, str]:
        """The #define set of this variant (the program cache key)."""
        defines = {f"SHADING_{self.shading.upper()}": "1", "NUM_LIGHTS": str(len(self.light_types))}
        if self.two_sided:
            defines["TWO_SIDED"] = "1"
        for kind in sorted(set(self.light_types)):
            defines[f"HAS_{kind.upper()}"] = "1"
        defines["LIGHT_SUM(P, N, V)"] = light_sum([_LIGHT_FUNCTIONS[k] for k in self.light_types])
        return defines

    @property
    def has_geometry_stage(self) -> bool:
        return self.shading == "flat"
