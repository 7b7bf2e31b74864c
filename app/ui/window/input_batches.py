"""Every input event that came in since the last frame goes into the next
frame, except what must wait: a key's or button's second change (its
release after a press in the same batch: ImGui would never see it down).

ImGui's own answer, the input queue's trickling, lets one change of any key
through a frame and holds text after it: under software GL, at 10 frames a
second, a quick burst of typing then came out a character a frame, seconds
behind. Here a burst's presses and characters go in one frame and their
releases in the next. Order is kept where it means something: a modifier's
change waits for the keys pressed before it (Ctrl+A is still Ctrl+A), a key
pressed after a modifier's change goes no sooner than that change, and the
mouse keeps its own order. Plain data: `batches[0]` is what the next frame
takes in."""
from __future__ import annotations

from dataclasses import dataclass, field

Event = tuple  # ("key", key, down) ("text", codepoint) ("pos", x, y) ("button", index, down) ("wheel", dx, dy)


@dataclass
class InputBatches:
    modifiers: frozenset = frozenset()          # the keys whose order with the others matters
    batches: list = field(default_factory=lambda: [[]])
    _last: dict = field(default_factory=dict)   # key or ("button", i) -> batch of its last change
    _state: dict = field(default_factory=dict)  # modifier -> the state last queued
    _typed: dict = field(default_factory=dict)  # key -> batch of its press, when that press typed a character
    _floor: int = 0        # the least batch a key press may take (after a modifier's change)
    _command: int = -1     # the latest batch of a press that typed nothing (Backspace, Ctrl+A's A, a click)
    _press: tuple | None = None  # (key, batch) of the last press, until it is known whether it typed
    _pressed: int = 0      # the batch of the last key press: characters go there, in order
    _mouse: int = 0        # the batch of the last mouse button change
    _key: object = None    # the key pressed last (the character that follows is its)

    def _put(self, index: int, event: Event) -> None:
        while len(self.batches) <= index:
            self.batches.append([])
        self.batches[index].append(event)

    def _settle(self) -> None:
        """The last press typed no character if none came right after it."""
        if self._press is not None:
            self._command = max(self._command, self._press[1])
            self._press = None

    def key(self, key, down: bool) -> None:
        self._settle()
        last = self._last.get(key, -1)
        if key in self.modifiers:
            if self._state.get(key) == down:
                return  # the state it already has: no change to order
            self._state[key] = down
            # A modifier changes after the frame of the commands pressed before
            # it (Backspace then Ctrl is no Ctrl+Backspace, Ctrl+A and Ctrl+click
            # keep their Ctrl); a typed character does not care (its text says
            # which), and with nothing pressed under it a modifier's own
            # press and release need no frame of their own.
            index = self._floor = max(0, self._command + 1)
        elif down and key in self._typed and last > self._typed[key]:
            # A character key pressed again before its release went in: the
            # character is what counts, so the key stays down (the release
            # waiting is dropped; the next one comes after the press).
            self.batches[last].remove(("key", key, False))
            self._last[key], self._key = self._typed[key], key
            return
        elif down:
            index = self._pressed = max(self._pressed, self._floor, last + 1)
            self._typed.pop(key, None)
            self._key, self._press = key, (key, index)
        else:
            index = max(0, last + 1)
        self._last[key] = index
        self._put(index, ("key", key, down))

    def text(self, codepoint: int) -> None:
        self._put(self._pressed, ("text", codepoint))
        self._press = None  # the press typed: no command
        if self._key is not None and self._key not in self._typed and self._last.get(self._key) is not None:
            self._typed[self._key] = self._last[self._key]

    def pointer(self, x: float, y: float) -> None:
        self._settle()
        self._put(self._mouse, ("pos", x, y))

    def wheel(self, dx: float, dy: float) -> None:
        self._settle()
        self._put(self._mouse, ("wheel", dx, dy))

    def button(self, index_of_button: int, down: bool) -> None:
        self._settle()
        last = self._last.get(("button", index_of_button), -1)
        index = max(self._mouse, self._floor, last + 1)  # after the modifiers it carries (Ctrl+click)
        self._last[("button", index_of_button)] = self._mouse = index
        if down:
            self._command = max(self._command, index)
        self._put(index, ("button", index_of_button, down))

    def waiting(self) -> bool:
        """Events held for a later frame than the next."""
        return any(self.batches[1:])

    def next_frame(self) -> list:
        """The events for the frame about to start; the later ones move up a frame."""
        self._settle()
        taken = self.batches.pop(0)
        if not self.batches:
            self.batches.append([])
        self._last = {k: i - 1 for k, i in self._last.items() if i >= 1}
        self._typed = {k: i - 1 for k, i in self._typed.items() if i >= 1}
        self._floor, self._command = max(0, self._floor - 1), max(-1, self._command - 1)
        self._pressed, self._mouse = max(0, self._pressed - 1), max(0, self._mouse - 1)
        return taken
