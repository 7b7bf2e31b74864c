"""What one bench run measures: image size, subdivision levels, frame counts."""
from __future__ import annotations

from dataclasses import dataclass, replace

FULL_SIZE = (640, 480)
QUICK_SIZE = (256, 192)


@dataclass(frozen=True)
class BenchConfig:
    """Settings of a run. `levels` are the icosphere subdivisions swept for every
    scene and shading mode; `uber_levels` (a subset) are where the uber program
    is timed against the specialised one; `option_levels` where each lighting
    option and mistake is timed against the lecture's program. `blinn_lights`
    are the bench lights whose scenes the speed-against-error sweep runs again
    with the Blinn specular. `lod_levels`: the icospheres (and bumpy spheres)
    whose levels of detail are timed against their full mesh. Times are medians of `frames` frames after
    `warmup` untimed ones."""
    width: int = FULL_SIZE[0]
    height: int = FULL_SIZE[1]
    levels: tuple[int, ...] = tuple(range(8))
    frames: int = 30
    warmup: int = 3
    uber_levels: tuple[int, ...] = (3, 5)
    option_levels: tuple[int, ...] = (3, 6)
    blinn_lights: tuple[str, ...] = ("point", "directional", "spot")
    lod_levels: tuple[int, ...] = (7,)  # icosphere levels whose levels of detail are timed (app.bench.lod)

    def with_size(self, width: int, height: int) -> "BenchConfig":
        return replace(self, width=width, height=height)


FULL = BenchConfig()
QUICK = BenchConfig(width=QUICK_SIZE[0], height=QUICK_SIZE[1], levels=tuple(range(6)),
                    frames=10, warmup=2, uber_levels=(5,), option_levels=(5,), blinn_lights=("point",), lod_levels=(6,))
