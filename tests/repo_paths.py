"""Where the repository's files are, for tests at any depth under tests/
(import it like the other support modules: pyproject puts tests/ on the path)."""
from pathlib import Path

TESTS = Path(__file__).resolve().parent
ROOT = TESTS.parent
TEST_DATA = TESTS / "data"
MESHES = TEST_DATA / "meshes"  # sources in SOURCES.md there
