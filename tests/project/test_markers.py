"""The gl and window markers come from the fixtures a test uses (tests/conftest.py),
so `pytest -m "not window"` leaves out exactly the tests that open a real window."""
from __future__ import annotations

import conftest


class Item:
    def __init__(self, *fixturenames):
        self.fixturenames, self.marks = list(fixturenames), []

    def add_marker(self, mark):
        self.marks.append(mark.name)


def marks_of(*fixturenames):
    item = Item(*fixturenames)
    conftest.pytest_collection_modifyitems(None, [item])
    return sorted(item.marks)


def test_fixtures_decide_the_marks():
    assert marks_of("tmp_path") == []
    assert marks_of("gl_context", "tmp_path") == ["gl"]
    assert marks_of("pool") == ["gl"]  # pool is on gl_context; its closure names both
    assert marks_of("xvfb_display", "tmp_path") == ["gl", "window"]


def own_marks(request):
    return {mark.name for mark in request.node.iter_markers()} & {"gl", "window"}


def test_a_plain_test_of_this_run_is_not_marked(request):
    assert own_marks(request) == set()


def test_a_test_on_the_gl_context_is_marked_gl(request, gl_context):
    assert own_marks(request) == {"gl"}
