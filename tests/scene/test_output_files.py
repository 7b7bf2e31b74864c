"""Writing an output file (app.scene.jsonfile.write_atomic, under every PNG and
JSON the program writes): what already sits at the path decides. A link is
followed, a file keeps its permissions, a character device is written into,
and a folder, FIFO or socket is refused and left as it was."""
from __future__ import annotations

import json
import os
import socket
import stat

import pytest

from app.cli import main
from app.scene.jsonfile import NotAFileError, write_atomic


def test_a_link_is_followed_and_kept(tmp_path):
    target = tmp_path / "real.png"
    target.write_bytes(b"old")
    link = tmp_path / "link.png"
    link.symlink_to("real.png")
    write_atomic(link, b"new")
    assert link.is_symlink() and os.readlink(link) == "real.png"
    assert target.read_bytes() == b"new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.png", "real.png"]  # no temp file left


def test_a_link_to_a_file_not_yet_made_makes_its_target(tmp_path):
    (tmp_path / "out").mkdir()
    link = tmp_path / "link.png"
    link.symlink_to(tmp_path / "out" / "picture.png")
    write_atomic(link, b"png")
    assert link.is_symlink() and (tmp_path / "out" / "picture.png").read_bytes() == b"png"


@pytest.mark.parametrize("mode", [0o600, 0o640, 0o755])
def test_a_replaced_file_keeps_its_permission_bits(tmp_path, mode):
    path = tmp_path / "scene.json"
    path.write_text("{}")
    path.chmod(mode)
    write_atomic(path, "{\"format\": 1}\n")
    assert stat.S_IMODE(path.stat().st_mode) == mode and path.read_text() == "{\"format\": 1}\n"


def test_a_link_keeps_its_targets_permission_bits(tmp_path):
    target = tmp_path / "private.png"
    target.write_bytes(b"old")
    target.chmod(0o600)
    (tmp_path / "link.png").symlink_to(target)
    write_atomic(tmp_path / "link.png", b"new")
    assert stat.S_IMODE(target.stat().st_mode) == 0o600


def _socket_at(path):
    sock = socket.socket(socket.AF_UNIX)
    sock.bind(str(path))
    return sock


@pytest.mark.parametrize("kind, make, word", [
    ("fifo", lambda p: os.mkfifo(p), "FIFO"),
    ("folder", lambda p: p.mkdir(), "folder"),
    ("socket", _socket_at, "socket"),
])
def test_what_is_not_a_file_is_refused_and_kept(tmp_path, kind, make, word):
    path = tmp_path / f"{kind}.png"
    made = make(path)
    try:
        before = os.lstat(path)
        with pytest.raises(NotAFileError) as refused:
            write_atomic(path, b"png")
        assert refused.value.filename == str(path) and word in refused.value.strerror
        assert "not a regular file" in refused.value.strerror
        after = os.lstat(path)
        assert (after.st_ino, after.st_mode) == (before.st_ino, before.st_mode)
        assert sorted(p.name for p in tmp_path.iterdir()) == [path.name]  # no temp file either
    finally:
        if made is not None:
            made.close()


def test_a_link_to_a_fifo_is_refused_too(tmp_path):
    os.mkfifo(tmp_path / "pipe")
    (tmp_path / "link.png").symlink_to("pipe")
    with pytest.raises(NotAFileError, match="FIFO"):
        write_atomic(tmp_path / "link.png", b"png")
    assert stat.S_ISFIFO(os.stat(tmp_path / "pipe").st_mode) and (tmp_path / "link.png").is_symlink()


def test_a_character_device_is_written_into_not_replaced(tmp_path, monkeypatch):
    """/dev/null as --out discards the picture. Never tried on the real one: a
    plain file here that os.stat reports as a character device."""
    device = tmp_path / "null"
    device.write_bytes(b"")
    inode = device.stat().st_ino
    real_stat = os.stat

    def stat_as_device(path, *args, **kwargs):
        info = real_stat(path, *args, **kwargs)
        if os.fspath(path) != os.fspath(device):
            return info
        fields = list(info)
        fields[stat.ST_MODE] = stat.S_IFCHR | 0o666
        return os.stat_result(fields)
    monkeypatch.setattr(os, "stat", stat_as_device)
    write_atomic(device, b"png bytes")
    monkeypatch.undo()
    assert device.stat().st_ino == inode and device.read_bytes() == b"png bytes"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["null"]


def test_render_to_a_fifo_is_one_line_naming_it(tmp_path, capsys):
    scene = tmp_path / "s.json"
    scene.write_text(json.dumps({"image": {"width": 16, "height": 12}, "mesh": {"source": "builtin:cube"}}))
    fifo = tmp_path / "out.png"
    os.mkfifo(fifo)
    assert main(["render", str(scene), "--out", str(fifo)]) == 2
    err = capsys.readouterr().err
    assert err == (f"lighting-explorer: {fifo}: cannot write the PNG: it is a FIFO (named pipe), "
                   "not a regular file; refusing to replace it\n")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)


def test_stale_temporary_files_removed_at_next_write(tmp_path):
    """kill -9 during a write leaves `.NAME.xxxxxxxx.tmp`: the next write into
    the folder removes ours once older than STALE_TEMP_S, and nothing else."""
    from app.scene.jsonfile import STALE_TEMP_S
    old = os.path.getmtime(tmp_path) - STALE_TEMP_S - 60
    names = {"stale": ".scene.json.0123abcd.tmp", "other_stale": ".shot.png.deadbeef.tmp",
             "fresh": ".scene.json.89abcdef.tmp", "not_ours": ".scene.json.tmp",
             "not_hex": ".scene.json.0123abcz.tmp", "user_file": "notes.0123abcd.tmp"}
    for key, name in names.items():
        (tmp_path / name).write_bytes(b"x")
        if key != "fresh":
            os.utime(tmp_path / name, (old, old))
    (tmp_path / "elsewhere").write_bytes(b"kept")
    link = tmp_path / ".link.png.00112233.tmp"
    link.symlink_to(tmp_path / "elsewhere")
    os.utime(link, (old, old), follow_symlinks=False)
    write_atomic(tmp_path / "scene.json", "{}\n")
    left = sorted(p.name for p in tmp_path.iterdir())
    assert left == sorted([names["fresh"], names["not_ours"], names["not_hex"], names["user_file"],
                           "elsewhere", link.name, "scene.json"])
    assert (tmp_path / "elsewhere").read_bytes() == b"kept"


def test_failed_write_names_the_path_asked_for(tmp_path):
    wanted = tmp_path / "missing" / "out.png"  # the folder is not there: the temporary file cannot be made
    with pytest.raises(FileNotFoundError) as caught:
        write_atomic(wanted, b"png")
    assert caught.value.filename == str(wanted) and caught.value.filename2 is None
    assert ".tmp" not in str(caught.value)
