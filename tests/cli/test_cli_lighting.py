"""Bad lighting input through `render`: exit 2, one line naming the key path,
nothing written; a good one renders (the options reach the picture)."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest
from PIL import Image

from app.cli import main

SMALL = {"image": {"width": 32, "height": 24}, "mesh": {"source": "builtin:icosphere:1"}}
SPOT = {"type": "spot", "position": [0, 0, 3], "direction": [0, 0, -1], "cutoff_deg": 30}

BAD = {
    "unknown option": ({"lighting": {"fresnel": True}}, "lighting.fresnel"),
    "unknown shorthand": ({"lighting": "opengl3"}, "lighting:"),
    "unknown mistake": ({"lighting": {"mistakes": ["gamma_twice"]}}, "lighting.mistakes[0]"),
    "edge beyond cutoff": ({"lights": [{**SPOT, "edge_deg": 45}]}, "lights[0].edge_deg"),
    "negative edge": ({"lights": [{**SPOT, "edge_deg": -2}]}, "lights[0].edge_deg"),
    "edge on a point light": ({"lights": [{"type": "point", "edge_deg": 5}]}, "lights[0].edge_deg"),
    "negative emission": ({"material": {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "specular": [0, 0, 0],
                                        "shininess": 1, "emission": [0, 0, -0.1]}}, "material.emission[2]"),
    # 1e999 parses as infinity (a literal NaN or Infinity is refused by the JSON reader
    # itself, at its line and column): the key path is named.
    "non-finite emission": ('{"material": {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "specular": [0, 0, 0],'
                            ' "shininess": 1, "emission": [1e999, 0, 0]}}', "material.emission[0]"),
    "negative global ambient": ({"lighting": {"global_ambient": [0.2, 0.2, -1]}}, "lighting.global_ambient[2]"),
    "non-finite global ambient": ('{"lighting": {"global_ambient": [-1e999, 0.2, 0.2]}}',
                                  "lighting.global_ambient[0]"),
}


@pytest.mark.parametrize("case", BAD)
def test_bad_lighting_exits_2_with_one_line_and_no_file(tmp_path, capsys, case):
    data, where = BAD[case]
    scene_file = tmp_path / "bad.json"
    scene_file.write_text(data if isinstance(data, str) else json.dumps({**SMALL, **data}))
    out = tmp_path / "out.png"
    code = main(["render", str(scene_file), "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "bad.json" in err and where in err, err
    assert "Traceback" not in err
    assert os.listdir(tmp_path) == ["bad.json"]


def test_opengl1_shorthand_renders_and_is_embedded_expanded(tmp_path, capsys):
    scene_file = tmp_path / "gl.json"
    scene_file.write_text(json.dumps({**SMALL, "lighting": "opengl1", "shading": "gouraud"}))
    out = tmp_path / "gl.png"
    assert main(["render", str(scene_file), "--out", str(out)]) == 0
    lecture = tmp_path / "lecture.png"
    scene_file.write_text(json.dumps({**SMALL, "shading": "gouraud"}))
    assert main(["render", str(scene_file), "--out", str(lecture)]) == 0
    with Image.open(out) as a, Image.open(lecture) as b:
        assert np.abs(np.asarray(a, dtype=int) - np.asarray(b, dtype=int)).max() > 5
        embedded = [v for v in a.info.values() if isinstance(v, str) and '"lighting"' in v]
    assert embedded and '"viewer": "infinite"' in embedded[0]
