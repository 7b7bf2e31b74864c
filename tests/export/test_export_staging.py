"""A staging folder left by a killed export (`.NAME.<8 hex>.export`, see
app/export/folder.py) is removed by the next export into that folder once
older than STALE_TEMP_S; nothing else is (issue 20)."""
from __future__ import annotations

import os

from app.export.folder import replace_files
from app.scene.jsonfile import STALE_TEMP_S

OWNED = ("a.txt", "b.txt")


def _left(where, name, age_s, files=("a.txt",)):
    """A staging folder as a killed export leaves it, `age_s` old."""
    path = where / name
    path.mkdir()
    for file in files:
        (path / file).write_text("half")
    when = os.path.getmtime(path) - age_s
    os.utime(path, (when, when))
    return path


def test_stale_staging_inside_existing_folder_removed(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    old = _left(out, ".out.0123abcd.export", STALE_TEMP_S + 60)
    recent = _left(out, ".out.89abcdef.export", STALE_TEMP_S / 2)  # maybe another export at work
    replace_files(out, {"a.txt": "new"}, OWNED)
    assert not old.exists() and recent.exists()
    assert (out / "a.txt").read_text() == "new"


def test_stale_staging_beside_new_folder_removed(tmp_path):
    old = _left(tmp_path, ".out.0123abcd.export", STALE_TEMP_S + 60)
    replace_files(tmp_path / "out", {"a.txt": "new"}, OWNED)
    assert not old.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_only_our_own_stale_stagings_removed(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    age = STALE_TEMP_S + 60
    kept = [_left(out, ".other.0123abcd.export", age),      # another folder's export
            _left(out, ".out.0123abcd.exported", age),      # not our pattern
            _left(out, ".out.0123abcz.export", age),        # not 8 hex digits
            _left(tmp_path, ".elsewhere.0123abcd.export", age)]
    nested = _left(out, ".out.00000000.export", age)
    (nested / "sub").mkdir()                                # not what an export leaves
    os.utime(nested, (os.path.getmtime(nested) - age,) * 2)
    target = _left(tmp_path, "target", age)
    link = out / ".out.11111111.export"
    link.symlink_to(target, target_is_directory=True)      # a link: never followed or removed
    os.utime(link, (os.path.getmtime(target) - age,) * 2, follow_symlinks=False)
    replace_files(out, {"b.txt": "new"}, OWNED)
    assert all(path.exists() for path in [*kept, nested, target]) and link.is_symlink()
    assert (target / "a.txt").read_text() == "half"
