"""The PNG scene reader (the scene text chunk), fuzzed through `load_scene(x.png)`.

Starting from a PNG the program writes, chunks are rebuilt, corrupted, cut and
reordered, and the scene text is replaced by fuzzed scene JSON in every text
chunk kind. Any bytes give a Scene or a SceneError of one bounded line.
"""
from __future__ import annotations

import io
import json
import struct
import zlib

import numpy as np
from hypothesis import example, given
from hypothesis import strategies as st

from app.api import load_scene
from app.scene.errors import SceneError
from app.scene.limits import MAX_PNG_TEXT_BYTES
from app.scene.io import scene_to_dict
from app.scene.model import Scene
from app.scene.png_text import SCENE_CHUNK_KEY
from fuzz_support import outcome
from test_fuzz_scene import _text, check_scene, mutated_text, scene_text_with_tokens, scene_tree

SIGNATURE = b"\x89PNG\r\n\x1a\n"
KEY = SCENE_CHUNK_KEY.encode("latin-1")


def png_bytes(image: np.ndarray, scene: Scene) -> bytes:
    """A PNG written as the program writes its screenshots: Pillow, compressed iTXt."""
    from PIL import Image, PngImagePlugin
    info = PngImagePlugin.PngInfo()
    info.add_itxt(SCENE_CHUNK_KEY, json.dumps(scene_to_dict(scene)), zip=True)
    out = io.BytesIO()
    Image.fromarray(image, "RGB").save(out, "PNG", pnginfo=info)
    return out.getvalue()


def chunk(kind: bytes, data: bytes, crc: int | None = None) -> bytes:
    crc = zlib.crc32(kind + data) if crc is None else crc
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)


def chunks_of(png: bytes) -> list[tuple[bytes, bytes]]:
    """(kind, data) of each chunk of a well-formed PNG."""
    out, at = [], len(SIGNATURE)
    while at < len(png):
        length, kind = struct.unpack(">I4s", png[at:at + 8])
        out.append((kind, png[at + 8:at + 8 + length]))
        at += 12 + length
    return out


BASE = chunks_of(png_bytes(np.zeros((2, 3, 3), np.uint8), Scene()))
IMAGE = [c for c in BASE if not c[0].endswith(b"Xt")]  # IHDR, IDAT, IEND


def text_chunk(kind: bytes, text: str, compress: bool) -> tuple[bytes, bytes]:
    raw = text.encode("utf-8" if kind == b"iTXt" else "latin-1", "replace")
    if kind == b"tEXt":
        return kind, KEY + b"\0" + raw
    if kind == b"zTXt":
        return kind, KEY + b"\0\0" + zlib.compress(raw)
    body = zlib.compress(raw) if compress else raw
    return kind, KEY + b"\0" + bytes([compress, 0]) + b"\0\0" + body


SCENE_TEXTS = st.one_of(scene_tree().map(_text), scene_text_with_tokens(),
                        mutated_text(scene_tree().map(_text)))


@st.composite
def png_with_scene(draw) -> bytes:
    kind = draw(st.sampled_from([b"iTXt", b"iTXt", b"zTXt", b"tEXt"]))
    scene = text_chunk(kind, draw(SCENE_TEXTS), draw(st.booleans()))
    chunks = list(IMAGE)
    chunks.insert(draw(st.integers(1, len(chunks) - 1)), scene)
    return SIGNATURE + b"".join(chunk(k, d) for k, d in chunks)


@st.composite
def mutated_png(draw) -> bytes:
    """A PNG of ours with its chunks broken the ways files break."""
    chunks = [(k, d, None) for k, d in BASE]
    for _ in range(draw(st.integers(1, 3))):
        at = draw(st.integers(0, len(chunks) - 1))
        kind, data, crc = chunks[at]
        action = draw(st.sampled_from(["crc", "data", "kind", "drop", "copy", "keyword", "header"]))
        if action == "crc":
            chunks[at] = (kind, data, draw(st.integers(0, 2**32 - 1)))
        elif action == "data":
            cut = draw(st.integers(0, len(data)))
            chunks[at] = (kind, data[:cut] + draw(st.binary(max_size=20)) + data[cut + 1:], crc)
        elif action == "kind":
            chunks[at] = (draw(st.sampled_from([b"tEXt", b"zTXt", b"iTXt", b"IEND", b"IHDR",
                                                b"a\x00bc", b"IDAT"])), data, crc)
        elif action == "drop":
            del chunks[at]
        elif action == "copy":
            chunks.insert(draw(st.integers(0, len(chunks))), chunks[at])
        elif action == "keyword":
            chunks[at] = (b"iTXt", KEY + b"\0" + draw(st.binary(max_size=30)), None)
        else:
            chunks[at] = (kind, data, crc)
            header = draw(st.binary(min_size=8, max_size=8))
            png = SIGNATURE + b"".join(chunk(k, d, c) for k, d, c in chunks)
            return png[:8] + header + png[16:]
    png = SIGNATURE + b"".join(chunk(k, d, c) for k, d, c in chunks)
    return png[:draw(st.integers(0, len(png)))] if draw(st.integers(0, 4)) == 0 else png


def load_png(tmp_path, data: bytes):
    path = tmp_path / "fuzz.png"
    path.write_bytes(data)
    return outcome(lambda: load_scene(path), SceneError)


@given(png_with_scene())
def test_any_scene_text_in_any_text_chunk(tmp_path_factory, png):
    check_scene(load_png(tmp_path_factory.mktemp("png"), png))


@given(mutated_png())
@example(SIGNATURE + chunk(b"IHDR", BASE[0][1])
         + chunk(b"zTXt", KEY + b"\0\0" + zlib.compress(b" " * (MAX_PNG_TEXT_BYTES + 1)))
         + chunk(b"IEND", b""))
def test_broken_chunks(tmp_path_factory, png):
    check_scene(load_png(tmp_path_factory.mktemp("png"), png))


@given(st.one_of(st.binary(max_size=400), st.binary(max_size=400).map(lambda b: SIGNATURE + b)))
def test_random_bytes(tmp_path_factory, data):
    check_scene(load_png(tmp_path_factory.mktemp("png"), data))
