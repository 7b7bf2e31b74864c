"""Which program a scene needs: only its discrete choices (shading mode,
two-sidedness, the number and types of its lights, the lighting options and
mistakes it uses) pick a variant. Everything a slider moves is a uniform."""
from __future__ import annotations

from dataclasses import dataclass

from app.scene.lighting import active_mistakes
from app.scene.model import NO_CONE_DEG, Scene

_LIGHT_FUNCTIONS = {"point": "point_light", "directional": "directional_light", "spot": "spot_light"}


def light_sum(functions: list[str]) -> str:
    """The body of the LIGHT_SUM macro: light i lit by functions[i]."""
    return "(" + " + ".join(f"{fn}({i}, P, N, V)" for i, fn in enumerate(functions)) + ")"


def lecture_vertex(light_types: tuple[str, ...]) -> str:
    """The body of LECTURE_VERTEX(P, N): per light, L and att·spot into the varyings."""
    return " ".join(f"v_att_spot[{i}] = {kind}_vertex({i}, P, N, v_to_light[{i}]);"
                    for i, kind in enumerate(light_types))


def option_defines(scene: Scene) -> tuple[str, ...]:
    """The option and mistake defines a scene's program needs, sorted. None for
    the lecture's model; a mistake in a mode where it does not act adds none."""
    lighting = scene.lighting
    names = {
        "SPECULAR_BLINN": lighting.specular == "blinn",
        "VIEWER_INFINITE": lighting.viewer == "infinite",
        "AMBIENT_ATTENUATED": lighting.ambient_attenuated,
        # A soft edge needs code only where a spot light has one and a cone to soften.
        "SOFT_EDGE": any(l.type == "spot" and l.edge_deg > 0.0 and l.cutoff_deg != NO_CONE_DEG
                         for l in scene.lights),
        "OUTPUT_SRGB": lighting.output == "srgb",
        "DITHER": lighting.dither,
    }
    defines = [name for name, used in names.items() if used]
    defines += [f"MISTAKE_{m.upper()}" for m in active_mistakes(lighting, scene.shading)]
    return tuple(sorted(defines))


@dataclass(frozen=True)
class Variant:
    shading: str
    two_sided: bool
    light_types: tuple[str, ...]
    options: tuple[str, ...] = ()  # option and mistake defines (option_defines)

    @classmethod
    def of(cls, scene: Scene) -> "Variant":
        return cls(scene.shading, scene.two_sided, tuple(l.type for l in scene.lights), option_defines(scene))

    def defines(self) -> dict[str, str]:
        """The #define set of this variant (the program cache key)."""
        defines = {f"SHADING_{self.shading.upper()}": "1", "NUM_LIGHTS": str(len(self.light_types))}
        if self.two_sided:
            defines["TWO_SIDED"] = "1"
        for kind in sorted(set(self.light_types)):
            defines[f"HAS_{kind.upper()}"] = "1"
        defines["LIGHT_SUM(P, N, V)"] = light_sum([_LIGHT_FUNCTIONS[k] for k in self.light_types])
        for name in self.options:
            defines[name] = "1"
        if "MISTAKE_LECTURE_INTERPOLATION" in self.options:
            defines["LECTURE_VERTEX(P, N)"] = lecture_vertex(self.light_types)
        return defines

    @property
    def has_geometry_stage(self) -> bool:
        return self.shading == "flat"
