"""The scene as plain, immutable data: what the JSON files hold, validated.

Nothing here touches the GPU or the file system. `app.scene.io` builds these
from JSON (validating once, at the edge) and writes them back.
"""
from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field, fields, replace

from app.scene.errors import SceneError

# One table each (app/scene/shading_modes.py, app/scene/mistakes.py); named here too.
from .mistakes import MISTAKE_MODES, MISTAKES  # noqa: F401
from .shading_modes import SHADING_MODES  # noqa: F401

Vec3 = tuple[float, float, float]

LIGHT_TYPES = ("point", "directional", "spot")
LIGHT_SPACES = ("world", "camera")
NO_CONE_DEG = 180.0  # cutoff_deg meaning "no cone" (spot factor 1, as in OpenGL)
MAX_LIGHTS = 8
SPECULAR_MODELS = ("phong", "blinn")
VIEWERS = ("local", "infinite")
OUTPUTS = ("linear", "srgb")

# A typed Scene, Light or Material is checked when it is made (and so by
# with_) by the JSON reader's own checks, which live above this module:
# app/scene/typed.py attaches them here. A reader that builds values it has
# checked itself builds them inside `checked_elsewhere()`.
CHECKS: dict[type, Callable[[object], None]] = {}
_CHECKED_ELSEWHERE: ContextVar[bool] = ContextVar("checked_elsewhere", default=False)


@contextmanager
def checked_elsewhere() -> Iterator[None]:
    token = _CHECKED_ELSEWHERE.set(True)
    try:
        yield
    finally:
        _CHECKED_ELSEWHERE.reset(token)


def _check(value: object) -> None:
    check = CHECKS.get(type(value))
    if check is not None and not _CHECKED_ELSEWHERE.get():
        with checked_elsewhere():  # what the check builds is not checked again
            check(value)


class _Checked:
    """__post_init__ runs the attached check; with_ is replace, checked too."""

    def __post_init__(self) -> None:
        _check(self)

    def with_(self, **changes):
        """A copy with some fields replaced (dataclasses.replace, shorter), checked.
        A field it does not have is told as a scene file's unknown key is (a
        typo in a notebook, `scene.with_(shininess=…)`), not as a TypeError."""
        names = [f.name for f in fields(self)]
        for key in changes:
            if key not in names:
                raise SceneError(type(self).__name__, key, "unknown key (expected one of: " + ", ".join(names) + ")")
        return replace(self, **changes)


@dataclass(frozen=True)
class Material(_Checked):
    """Phong material: ka, kd, ks (RGB) and the specular exponent alpha."""
    ambient: Vec3 = (0.0215, 0.1745, 0.0215)
    diffuse: Vec3 = (0.07568, 0.61424, 0.07568)
    specular: Vec3 = (0.633, 0.727811, 0.633)
    shininess: float = 76.8
    name: str | None = "emerald"
    emission: Vec3 = (0.0, 0.0, 0.0)  # added once to the sum (GL_EMISSION)


@dataclass(frozen=True)
class Light(_Checked):
    """One light. `position` is unused by directional lights, `direction` by point lights."""
    type: str = "point"
    space: str = "world"
    position: Vec3 = (2.0, 2.0, 2.0)
    direction: Vec3 = (0.0, 0.0, -1.0)
    ambient: Vec3 = (0.2, 0.2, 0.2)
    diffuse: Vec3 = (1.0, 1.0, 1.0)
    specular: Vec3 = (1.0, 1.0, 1.0)
    attenuation: Vec3 = (1.0, 0.0, 0.0)
    cutoff_deg: float = 30.0
    exponent: float = 0.0
    edge_deg: float = 0.0  # spot lights: width of the soft cone edge (0 = hard cutoff)


@dataclass(frozen=True)
class Lighting:
    """The options beyond the lecture and the classic mistakes (spec:
    "Options beyond the lecture"); the defaults are the lecture's model."""
    specular: str = "phong"
    viewer: str = "local"
    ambient_attenuated: bool = False
    global_ambient: Vec3 = (0.0, 0.0, 0.0)
    output: str = "linear"
    dither: bool = False
    mistakes: tuple[str, ...] = ()


LECTURE = Lighting()
# OpenGL 1.x fixed-function lighting (GL 1.5 §2.14.1, GL_LIGHT_MODEL_LOCAL_VIEWER false).
OPENGL1 = Lighting(specular="blinn", viewer="infinite", ambient_attenuated=True,
                   global_ambient=(0.2, 0.2, 0.2))
LIGHTING_SHORTHANDS = {"lecture": LECTURE, "opengl1": OPENGL1}


@dataclass(frozen=True)
class Camera:
    eye: Vec3 = (0.0, 0.0, 3.0)
    target: Vec3 = (0.0, 0.0, 0.0)
    up: Vec3 = (0.0, 1.0, 0.0)
    fov_y_deg: float = 45.0
    near: float = 0.01
    far: float = 100.0


@dataclass(frozen=True)
class Transform:
    translate: Vec3 = (0.0, 0.0, 0.0)
    rotate_deg: Vec3 = (0.0, 0.0, 0.0)
    scale: Vec3 = (1.0, 1.0, 1.0)


@dataclass(frozen=True)
class MeshSpec:
    """Where the mesh comes from. A file `source` is stored as an absolute path."""
    source: str = "builtin:teapot"
    normalize: bool = True
    crease_angle_deg: float = 180.0


@dataclass(frozen=True)
class ImageSize:
    width: int = 800
    height: int = 600


@dataclass(frozen=True)
class Scene(_Checked):
    format: int = 1
    mesh: MeshSpec = field(default_factory=MeshSpec)
    transform: Transform = field(default_factory=Transform)
    shading: str = "phong"
    two_sided: bool = True
    camera: Camera = field(default_factory=Camera)
    lights: tuple[Light, ...] = (Light(),)
    material: Material = field(default_factory=Material)
    lighting: Lighting = field(default_factory=Lighting)
    background: Vec3 = (0.1, 0.1, 0.1)
    image: ImageSize = field(default_factory=ImageSize)

    def _repr_png_(self) -> bytes:
        """How Jupyter shows a Scene: a small picture of it, rendered headless."""
        from app import notebook  # rendering sits above this plain-data module: app/__init__.py fills the slot
        return notebook.scene_png(self)
