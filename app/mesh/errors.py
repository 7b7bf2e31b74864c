"""The one exception type every bad mesh input raises."""
from __future__ import annotations

from app.messages import one_line, shown


class MeshError(ValueError):
    """A mesh source that cannot be read or makes no sense.

    The message is one line naming the file (or built-in), where, and what is
    wrong, e.g. ``model.obj: line 12: vertex has non-finite coordinate 'nan'``,
    so the command line can print it as is and exit with status 2.
    """

    def __init__(self, source: str, problem: str, line: int | None = None):
        self.source = source
        self.problem = problem
        self.line = line
        name = shown(source)  # a megabyte path would bury the problem
        where = f"{name}: line {line}: " if line is not None else f"{name}: "
        # Keep the message on one line whatever the wrapped exception said.
        super().__init__(one_line(where + problem))
