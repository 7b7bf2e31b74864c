"""Which program a scene needs: only its discrete choices (shading mode,
two-sidedness, the number and types of its lights, the lighting options and
mistakes it uses) pick a variant. Everything a slider moves is a uniform.
The terms view's panes (ambient, diffuse, specular; the sum is the ordinary
picture) are variants too: one TERMS_* define each, and only the options that
can act on that term."""
from __future__ import annotations

from dataclasses import dataclass

from app.model.lighting import TERMS  # the terms view's panes, in order; "sum" is the ordinary picture
from app.scene.light_types import LIGHT_KINDS, has_soft_edge
from app.scene.lighting import active_mistakes
from app.scene.model import Scene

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
    "SPECULAR_BLINN": "lighting.specular is blinn: the highlight is max(N·H, 0)^α with H = normalize(L + V)",
    "VIEWER_INFINITE": "lighting.viewer is infinite: V = (0, 0, 1) at every point (OpenGL 1.x's default)",
    "AMBIENT_ATTENUATED": "lighting.ambient_attenuated is on: att · spot scale the ambient too (OpenGL 1.x)",
    "SOFT_EDGE": "a spot light has a soft edge (edge_deg > 0) and a cone: the cone's rim fades",
    "OUTPUT_SRGB": "lighting.output is srgb: the colour is encoded with the sRGB curve on the way out",
    "DITHER": "lighting.dither is on: the 8-bit output is dithered where the pixel sits",
    "MISTAKE_LECTURE_INTERPOLATION": "mistake lecture_interpolation: L and V are made per vertex and interpolated",
    "MISTAKE_NO_RENORMALIZE": "mistake no_renormalize: the interpolated normal is used without normalising it",
    "MISTAKE_MODEL_VIEW_NORMALS": "mistake model_view_normals: normals moved by model-view, not its inverse transpose",
    "MISTAKE_SPECULAR_EVERYWHERE": "mistake specular_everywhere: the highlight is not cut where N·L <= 0",
    "MISTAKE_AFFINE_INTERPOLATION": "mistake affine_interpolation: values are interpolated in screen space (noperspective)",
    "TERMS_AMBIENT": "the terms view's ambient pane: emission + ka·global ambient + Σ ka·La alone",
    "TERMS_DIFFUSE": "the terms view's diffuse pane: Σ att·spot·kd·Ld·(N·L) alone",
    "TERMS_SPECULAR": "the terms view's specular pane: Σ att·spot·ks·Ls·(R·V)^α (N·H under Blinn) alone",
    "LECTURE_VERTEX": "the per-vertex L and att · spot of each light, for lecture_interpolation: {value}",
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


def lecture_vertex(light_types: tuple[str, ...]) -> str:
    """The body of LECTURE_VERTEX(P, N): per light, L and att·spot into the varyings."""
    return " ".join(f"v_att_spot[{i}] = {LIGHT_KINDS[kind].glsl_vertex_function}({i}, P, N, v_to_light[{i}]);"
                    for i, kind in enumerate(light_types))


# Options that cannot change a pane's term, so its variant leaves their code out:
# the diffuse term does not depend on the view or the specular model, the
# ambient term on neither, and the attenuated ambient is not in the other panes.
_INERT_IN_TERM = {
    "ambient": {"SPECULAR_BLINN", "VIEWER_INFINITE", "MISTAKE_SPECULAR_EVERYWHERE"},
    "diffuse": {"SPECULAR_BLINN", "VIEWER_INFINITE", "AMBIENT_ATTENUATED", "MISTAKE_SPECULAR_EVERYWHERE"},
    "specular": {"AMBIENT_ATTENUATED"},
    "sum": set(),
}
# Without the attenuated ambient the ambient pane is one constant colour: only
# how it is written out can change it.
_CONSTANT_AMBIENT_OPTIONS = {"OUTPUT_SRGB", "DITHER"}


def check_terms(terms: str) -> str:
    if terms not in TERMS:
        raise ValueError(f"terms: expected one of {', '.join(TERMS)}, got {terms!r}")
    return terms


def term_options(options: tuple[str, ...], terms: str) -> tuple[str, ...]:
    """The option and mistake defines that act on the pane `terms`."""
    kept = [name for name in options if name not in _INERT_IN_TERM[terms]]
    if terms == "ambient" and "AMBIENT_ATTENUATED" not in kept:
        kept = [name for name in kept if name in _CONSTANT_AMBIENT_OPTIONS]
    return tuple(kept)


def option_defines(scene: Scene) -> tuple[str, ...]:
    """The option and mistake defines a scene's program needs, sorted. None for
    the lecture's model; a mistake in a mode where it does not act adds none."""
    lighting = scene.lighting
    names = {
        "SPECULAR_BLINN": lighting.specular == "blinn",
        "VIEWER_INFINITE": lighting.viewer == "infinite",
        "AMBIENT_ATTENUATED": lighting.ambient_attenuated,
        # A soft edge needs code only where a spot light has one and a cone to soften.
        "SOFT_EDGE": any(has_soft_edge(l) for l in scene.lights),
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
    terms: str = "sum"              # the terms view's pane (TERMS); "sum": the ordinary picture

    @classmethod
    def of(cls, scene: Scene, terms: str = "sum") -> "Variant":
        options = term_options(option_defines(scene), check_terms(terms))
        return cls(scene.shading, scene.two_sided, tuple(l.type for l in scene.lights), options, terms)

    @property
    def lights_lit(self) -> bool:
        """Whether any light's code is in the program: not in the ambient pane
        unless the ambient is attenuated (then each light's ka·La is)."""
        return self.terms != "ambient" or "AMBIENT_ATTENUATED" in self.options

    def defines(self) -> dict[str, str]:
        """The #define set of this variant (the program cache key)."""
        defines = {f"SHADING_{self.shading.upper()}": "1", "NUM_LIGHTS": str(len(self.light_types))}
        if self.two_sided:
            defines["TWO_SIDED"] = "1"
        if self.terms != "sum":
            defines[f"TERMS_{self.terms.upper()}"] = "1"
        if self.lights_lit:
            for kind in sorted(set(self.light_types)):
                defines[f"HAS_{kind.upper()}"] = "1"
            defines["LIGHT_SUM(P, N, V)"] = light_sum([LIGHT_KINDS[k].glsl_function for k in self.light_types])
        for name in self.options:
            defines[name] = "1"
        if "MISTAKE_LECTURE_INTERPOLATION" in self.options:
            defines["LECTURE_VERTEX(P, N)"] = lecture_vertex(self.light_types)
        return defines

    @property
    def has_geometry_stage(self) -> bool:
        return self.shading == "flat"
