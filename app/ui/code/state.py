"""The code view's state: whether it is shown."""
from __future__ import annotations

from dataclasses import dataclass, replace


@dataclass(frozen=True)
class CodeState:
    show: bool = False

    def with_(self, **changes) -> "CodeState":
        return replace(self, **changes)
