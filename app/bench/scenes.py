"""The bench scenes: the unit sphere under each light type, with a broad and a
tight highlight. Only the mesh level and the shading mode vary per measurement."""
from __future__ import annotations

from dataclasses import dataclass

from app.scene.model import ImageSize, Light, Lighting, Material, MeshSpec, Scene

ICOSPHERE = "builtin:icosphere:{level}"

MATERIALS = {
    "broad": Material(ambient=(0.10, 0.06, 0.04), diffuse=(0.60, 0.36, 0.24),
                      specular=(0.50, 0.50, 0.50), shininess=10.0, name="broad"),
    "tight": Material(ambient=(0.04, 0.06, 0.10), diffuse=(0.24, 0.36, 0.60),
                      specular=(0.80, 0.80, 0.80), shininess=120.0, name="tight"),
}

LIGHTS = {
    "point": Light(type="point", position=(2.0, 1.5, 3.0), attenuation=(1.0, 0.1, 0.02)),
    "directional": Light(type="directional", direction=(-1.0, -0.8, -1.0)),
    "spot": Light(type="spot", position=(1.2, 1.0, 3.5), direction=(-1.2, -1.0, -3.5),
                  attenuation=(1.0, 0.05, 0.0), cutoff_deg=16.0, exponent=12.0),
}


@dataclass(frozen=True)
class BenchScene:
    """A named scene of the sweep; `scene` is rendered at every level and mode."""
    light: str
    material: str
    scene: Scene

    @property
    def name(self) -> str:
        blinn = "+blinn" if self.scene.lighting.specular == "blinn" else ""
        return f"{self.light}/{self.material}{blinn}"


def icosphere(level: int) -> MeshSpec:
    """The built-in icosphere at `level`, as it is: unit radius, smooth normals
    (normalising would rescale it, and the truth is the unit sphere)."""
    return MeshSpec(source=ICOSPHERE.format(level=level), normalize=False, crease_angle_deg=180.0)


def bench_scenes(width: int, height: int) -> list[BenchScene]:
    """Every light type with every material, camera at (0, 0, 3) looking at the sphere."""
    return [BenchScene(light, material, Scene(lights=(LIGHTS[light],), material=MATERIALS[material],
                                              image=ImageSize(width, height)))
            for light in LIGHTS for material in MATERIALS]


def blinn_scenes(scenes: list[BenchScene], lights: tuple[str, ...]) -> list[BenchScene]:
    """Those of `scenes` lit by `lights`, with the Blinn specular (truth: Blinn's too)."""
    return [BenchScene(b.light, b.material, b.scene.with_(lighting=Lighting(specular="blinn")))
            for b in scenes if b.light in lights]


def option_base(width: int, height: int) -> Scene:
    """The scene options are priced on: the spot light (so a soft edge has a
    cone to soften) and the broad material."""
    return Scene(lights=(LIGHTS["spot"],), material=MATERIALS["broad"], image=ImageSize(width, height))


def at(bench_scene: BenchScene, shading: str, level: int) -> Scene:
    """The scene with the icosphere at `level`, shaded in `shading`."""
    return bench_scene.scene.with_(shading=shading, mesh=icosphere(level))
