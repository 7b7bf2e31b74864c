"""How a Scene shows itself in a notebook (Jupyter calls Scene._repr_png_):
a slot app/__init__.py fills from above, since app.scene sits below the
rendering that makes the picture (app.preview). Imports nothing, so
`import app` stays light."""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

scene_png: Callable[[Any], bytes] | None = None   # Scene -> PNG bytes
