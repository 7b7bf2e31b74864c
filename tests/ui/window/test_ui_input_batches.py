"""Which frame takes each queued input event (app.ui.window.input_batches):
a burst's presses and characters in the next frame, the releases after,
Ctrl kept around the keys pressed under it. By hand, no window."""
from __future__ import annotations

from app.ui.window.input_batches import InputBatches

CTRL = "ctrl"


def frames_of(batches: InputBatches) -> list[list]:
    taken = []
    while any(batches.batches):
        taken.append(batches.next_frame())
    return taken


def typed(batches: InputBatches, text: str) -> None:
    for c in text:
        batches.key(c, True)
        batches.text(ord(c))
        batches.key(c, False)


def test_typing_burst_is_one_frame():
    batches = InputBatches(modifiers=frozenset({CTRL}))
    typed(batches, "abc")
    first, second = frames_of(batches)
    assert first == [("key", "a", True), ("text", 97), ("key", "b", True), ("text", 98),
                     ("key", "c", True), ("text", 99)]
    assert second == [("key", "a", False), ("key", "b", False), ("key", "c", False)]


def test_repeated_keys_and_characters_are_all_applied():
    batches = InputBatches()
    typed(batches, "ss;")
    assert frames_of(batches) == [[("key", "s", True), ("text", 115), ("text", 115), ("key", ";", True), ("text", 59)],
                                  [("key", "s", False), ("key", ";", False)]]
    for _ in range(2):  # Backspace types nothing: each press is ImGui's, a frame down
        batches.key("backspace", True)
        batches.key("backspace", False)
    assert frames_of(batches) == [[("key", "backspace", True)], [("key", "backspace", False)],
                                  [("key", "backspace", True)], [("key", "backspace", False)]]


def test_ctrl_holds_for_the_keys_pressed_under_it():
    batches = InputBatches(modifiers=frozenset({CTRL}))
    batches.key(CTRL, True)
    batches.key("z", True)
    batches.key("z", False)
    batches.key(CTRL, False)
    batches.key(CTRL, False)  # the same state again (sent with every key): no change
    batches.key("x", True)    # a plain x, after Ctrl's release
    assert frames_of(batches) == [[("key", CTRL, True), ("key", "z", True)],
                                  [("key", "z", False), ("key", CTRL, False), ("key", "x", True)]]


def test_click_down_a_frame_and_ctrl_click_carries_ctrl():
    batches = InputBatches(modifiers=frozenset({CTRL}))
    batches.pointer(10, 20)
    batches.button(0, True)
    batches.button(0, False)
    batches.pointer(30, 20)
    assert frames_of(batches) == [[("pos", 10, 20), ("button", 0, True)], [("button", 0, False), ("pos", 30, 20)]]
    batches.key(CTRL, True)
    batches.key("a", True)
    batches.key("a", False)
    batches.key(CTRL, False)
    batches.button(0, True)  # after Ctrl's release: no Ctrl+click
    taken = frames_of(batches)
    assert taken[-1][-1] == ("button", 0, True) and ("key", CTRL, False) in taken[-1]
    assert not batches.waiting()


def test_shift_is_not_held_back_but_ctrl_commands_are():
    shift = "shift"
    batches = InputBatches(modifiers=frozenset({CTRL, shift}))
    batches.key(shift, True)
    typed(batches, "A")
    batches.key(shift, False)
    typed(batches, "b")
    first = frames_of(batches)[0]
    assert [e for e in first if e[0] == "text"] == [("text", 65), ("text", 98)]  # both characters at once
    batches.key("backspace", True)  # then Ctrl: not seen as Ctrl+Backspace
    batches.key("backspace", False)
    batches.key(CTRL, True)
    assert frames_of(batches) == [[("key", "backspace", True)], [("key", "backspace", False), ("key", CTRL, True)]]
