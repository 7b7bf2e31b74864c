"""Reading the lecture's data files, shipped in the package: each one is JSON,
validated by the caller, errors naming the file as `app/lecture/<name>`."""
from __future__ import annotations

from importlib import resources
from typing import Any

from app.scene.jsonfile import parse_json

PACKAGE = "app.lecture"


def data_source(name: str) -> str:
    """How errors name a data file: its path in the source tree."""
    return f"app/lecture/{name}"


def read_data(name: str) -> Any:
    """The parsed JSON of app/lecture/<name> (SceneError naming it when malformed)."""
    text = resources.files(PACKAGE).joinpath(name).read_text(encoding="utf-8")
    return parse_json(text, data_source(name))
