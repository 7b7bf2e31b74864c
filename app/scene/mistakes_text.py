"""Moved to app.scene.mistakes (the one table of the classic mistakes); this
name stays until app/ui reads the new one."""
from .mistakes import MISTAKE_TITLES, MISTAKE_WRONGS, acts_in_text, ignored_text  # noqa: F401
