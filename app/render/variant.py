"""Which program a scene needs: only its discrete choices (shading mode,
two-sidedness, the number and types of its lights) pick a variant. Everything a
slider moves is a uniform."""
from __future__ import annotations

from dataclasses import dataclass

from app.scene.model import Scene

_LIGHT_FUNCTIONS = {"point": "point_light", "directional": "directional_light", "spot": "spot_light"}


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
