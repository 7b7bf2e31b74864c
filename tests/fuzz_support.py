"""What every fuzz test shares: the hypothesis profiles, and the promise they check.

Profiles, chosen by HYPOTHESIS_PROFILE (default "ci"):
  ci    a few dozen examples per test, all fuzz tests together well under a minute;
  long  thousands per test, for a run of an hour or more (docs/limits.md);
  dev   a handful, while editing a strategy.
The promise: any input gives a result or the reader's own error, whose message
is one line of bounded length; never another exception, a hang or a memory blow-up.
"""
from __future__ import annotations

import contextlib
import os
import signal
import tracemalloc

from hypothesis import HealthCheck, event, settings

from app.messages import MESSAGE_CHARS

# Timing is never asserted (the machine is shared); a hang is caught by HANG_SECONDS.
# print_blob: a failure prints the line that replays it (@reproduce_failure).
_COMMON = dict(deadline=None, print_blob=True,
               suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
settings.register_profile("ci", max_examples=40, **_COMMON)
settings.register_profile("long", max_examples=5000, **_COMMON)
settings.register_profile("dev", max_examples=10, **_COMMON)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

# Far beyond what any example here needs (milliseconds): only a real hang trips it.
HANG_SECONDS = 30
# Peak Python-and-numpy memory one example may use: inputs are at most tens of
# kilobytes, so this is a blow-up, not an honest parse.
MEMORY_BYTES = 64 << 20


class Hang(Exception):
    """A reader ran past HANG_SECONDS on one small input."""


@contextlib.contextmanager
def bounded():
    """Fail the example on a hang or on a memory blow-up."""
    def hang(signum, frame):
        raise Hang(f"no answer after {HANG_SECONDS} s")

    previous = signal.signal(signal.SIGALRM, hang)
    signal.alarm(HANG_SECONDS)
    tracemalloc.start()
    try:
        yield
        _, peak = tracemalloc.get_traced_memory()
        assert peak < MEMORY_BYTES, f"peak memory {peak} bytes"
    finally:
        tracemalloc.stop()
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def assert_one_line(error: BaseException) -> str:
    """The error's message is one printable line of bounded length."""
    message = str(error)
    assert message, "an empty message"
    assert len(message.splitlines()) == 1 and "\n" not in message and "\r" not in message, message
    assert len(message) <= MESSAGE_CHARS, f"{len(message)} characters: {message[:200]}"
    return message


def outcome(read, error_type):
    """read() within bounds: its result, or the message of its `error_type`.

    Any other exception propagates and fails the test.
    """
    with bounded():
        try:
            result = read()
        except error_type as exc:
            event("refused")  # --hypothesis-show-statistics shows the mix
            return assert_one_line(exc)
    event("loaded")
    return result
