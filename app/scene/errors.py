"""The one error a scene or preset file can raise: where it is and what was wrong."""
from __future__ import annotations

from app.messages import one_line, shown


class SceneError(ValueError):
    """Invalid scene or preset input, located by file and key path.

    source:  the file as the caller named it, or '<scene>' for a dict.
    path:    the key path inside it, e.g. 'lights[0].cutoff_deg'; '' when the
             problem is the file as a whole (unreadable, malformed JSON).
    message: what was expected and what was found.

    str() is one line, fit for stderr: 'scene.json: lights[0].cutoff_deg: ...'.
    """

    def __init__(self, source: str, path: str, message: str) -> None:
        self.source = source
        self.path = path
        self.message = message
        super().__init__(self._one_line())

    def _one_line(self) -> str:
        parts = [shown(self.source), shown(self.path), self.message]
        # Newlines would break the "one line on stderr" promise of the CLI, and
        # a megabyte key or file name would bury what went wrong.
        return one_line(": ".join(p for p in parts if p))

    def __reduce__(self):  # keep pickling (multiprocessing) working
        return (type(self), (self.source, self.path, self.message))
