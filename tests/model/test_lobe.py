"""The lobe (issue 18): app.model.lobe against a hand formula written here in
plain `math` (no numpy, no project code), and the `lobe` command as a user runs it."""
from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from app.cli import main
from app.model.lobe import LobeError, hemisphere_lobe, lobe
from app.scene.io import scene_from_dict

MATERIAL = {"ambient": [0.1, 0.2, 0.05], "diffuse": [0.5, 0.3, 0.6], "specular": [0.9, 0.7, 0.8],
            "shininess": 12, "emission": [0.3, 0.3, 0.3]}
LIGHTS = [{"type": "point", "ambient": [0.2, 0.3, 0.4], "diffuse": [1.0, 0.8, 0.6], "specular": [0.7, 0.9, 1.0],
           "attenuation": [1, 2, 3]},
          {"type": "spot", "ambient": [0.0, 0.1, 0.0], "diffuse": [0.4, 0.4, 0.4], "specular": [1, 1, 1],
           "cutoff_deg": 5}]


def make_scene(**lighting):
    return scene_from_dict({"material": MATERIAL, "lights": LIGHTS, "lighting": lighting,
                            "shading": "phong"}, source="<test>")


def hand(light, theta_deg, phi_deg, blinn=False, everywhere=False, alpha=12.0):
    """I by the spec's formula in the plane of incidence, one channel list."""
    t, p = math.radians(theta_deg), math.radians(phi_deg)
    n_dot_l = math.cos(t)
    r_dot_v = math.cos(t - p)                                      # R = (sin θ, 0, cos θ)
    l_dot_v = math.cos(t + p)                                      # L·V = −sin θ sin φ + cos θ cos φ
    if blinn:   # H = normalize(L + V), N where L + V has no direction
        h_length = math.sqrt(max(2.0 + 2.0 * l_dot_v, 0.0))
        n_dot_h = (math.cos(t) + math.cos(p)) / h_length if h_length > 1e-12 else 1.0
    base = max(n_dot_h if blinn else r_dot_v, 0.0)
    spec = base ** alpha if (n_dot_l > 0 or everywhere) else 0.0
    out = []
    for c in range(3):
        out.append(MATERIAL["ambient"][c] * light["ambient"][c]
                   + MATERIAL["diffuse"][c] * light["diffuse"][c] * max(n_dot_l, 0.0)
                   + MATERIAL["specular"][c] * light["specular"][c] * spec)
    return out


@pytest.mark.parametrize("theta", [0.0, 25.0, 60.0, 89.0])
@pytest.mark.parametrize("blinn", [False, True])
@pytest.mark.parametrize("light", [0, 1])
def test_lobe_is_the_hand_formula(theta, blinn, light):
    scene = make_scene(specular="blinn" if blinn else "phong", ambient_attenuated=True,
                       global_ambient=[0.5, 0.5, 0.5], viewer="infinite")
    result = lobe(scene, theta, light=light, samples=37)
    assert result.angles_deg[0] == -90.0 and result.angles_deg[-1] == 90.0 and len(result.angles_deg) == 37
    expected = np.array([hand(LIGHTS[light], theta, phi, blinn) for phi in result.angles_deg])
    np.testing.assert_allclose(result.rgb, expected, rtol=1e-10, atol=1e-15)


def test_the_peak_is_at_the_mirror_direction():
    result = lobe(make_scene(), 30.0, samples=181)
    specular = result.rgb - result.rgb.min(axis=0)
    assert result.angles_deg[np.argmax(specular[:, 0])] == 30.0 == result.mirror_deg


def test_specular_everywhere_leaks_below_the_horizon():
    theta = 120.0
    assert np.allclose(lobe(make_scene(), theta).rgb, np.multiply(MATERIAL["ambient"], LIGHTS[0]["ambient"]))
    leaked = lobe(make_scene(mistakes=["specular_everywhere"]), theta, samples=19)
    expected = [hand(LIGHTS[0], theta, phi, everywhere=True) for phi in leaked.angles_deg]
    np.testing.assert_allclose(leaked.rgb, expected, rtol=1e-10, atol=1e-15)
    assert leaked.rgb.max() > 0.1   # ks·Ls·cos(30°)^12 ≈ 0.13 at φ = 90: the leak is there


def test_hemisphere_lobe_holds_the_plane_of_incidence():
    scene = make_scene()
    half = hemisphere_lobe(scene, 40.0, polar_samples=10, azimuth_samples=5)   # ψ = 0, 90, 180, 270, 360
    assert half.rgb.shape == (10, 5, 3)
    for k, polar in enumerate(half.polar_deg):
        np.testing.assert_allclose(half.rgb[k, 0], hand(LIGHTS[0], 40.0, polar), rtol=1e-12)   # ψ = 0: φ = polar
        np.testing.assert_allclose(half.rgb[k, 2], hand(LIGHTS[0], 40.0, -polar), rtol=1e-12)  # ψ = 180: φ = −polar
    x, y, z = half.surface(channel=0)
    np.testing.assert_allclose(np.sqrt(x * x + y * y + z * z), half.rgb[..., 0], rtol=1e-12)


@pytest.mark.parametrize("kwargs, key", [({"incidence_deg": 181.0}, "incidence"),
                                          ({"incidence_deg": float("nan")}, "incidence"),
                                          ({"incidence_deg": 10.0, "light": 2}, "light"),
                                          ({"incidence_deg": 10.0, "samples": 1}, "samples")])
def test_out_of_range_arguments_are_refused(kwargs, key):
    with pytest.raises(LobeError, match=f"^{key}: expected"):
        lobe(make_scene(), **kwargs)


def _write_scene(tmp_path):
    import json
    path = tmp_path / "s.json"
    path.write_text(json.dumps({"material": MATERIAL, "lights": LIGHTS}), encoding="utf-8")
    return path


def test_lobe_command_writes_the_csv(tmp_path, capsys):
    scene, out = _write_scene(tmp_path), tmp_path / "lobe.csv"
    code = main(["lobe", str(scene), "--incidence", "35", "--light", "1", "--samples", "7", "--out", str(out)])
    assert (code, capsys.readouterr().err) == (0, "")
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["angle_deg", "r", "g", "b"]
    angles = [float(r[0]) for r in rows[1:]]
    assert angles == [-90.0, -60.0, -30.0, 0.0, 30.0, 60.0, 90.0]
    for row in rows[1:]:
        assert [float(v) for v in row[1:]] == pytest.approx(hand(LIGHTS[1], 35.0, float(row[0])), rel=1e-10)


@pytest.mark.parametrize("argv, says", [
    (["--incidence", "200"], "--incidence: expected degrees from 0 to 180, got 200.0"),
    (["--incidence", "nan"], "--incidence"),
    (["--incidence", "x"], "--incidence"),
    (["--incidence", "10", "--light", "5"], "--light: expected a light index from 0 to 1 (the scene has 2), got 5"),
    (["--incidence", "10", "--light", "-1"], "--light"),
    (["--incidence", "10", "--samples", "1"], "--samples: expected a whole number from 2 to 100001, got 1"),
    (["--incidence", "10", "--samples", "2.5"], "--samples"),
    ([], "--incidence"),
])
def test_lobe_command_refuses_bad_input(tmp_path, capsys, argv, says):
    scene, out = _write_scene(tmp_path), tmp_path / "lobe.csv"
    out.write_text("kept\n")
    code = main(["lobe", str(scene), *argv, "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and says in err, err
    assert out.read_text() == "kept\n"


def test_lobe_command_refuses_a_bad_scene(tmp_path, capsys):
    bad, out = tmp_path / "bad.json", tmp_path / "lobe.csv"
    bad.write_text('{"lights": [{"cutoff_deg": 95}]}')
    code = main(["lobe", str(bad), "--incidence", "10", "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "lights[0].cutoff_deg" in err
    assert not out.exists()


def test_luminance_is_the_bt709_weighting():
    from app.model.lobe import luminance
    result = lobe(make_scene(), 20.0, samples=5)
    by_hand = [0.2126 * r + 0.7152 * g + 0.0722 * b for r, g, b in result.rgb.tolist()]
    np.testing.assert_allclose(luminance(result.rgb), by_hand, rtol=1e-15)
    assert luminance([1.0, 1.0, 1.0]) == pytest.approx(1.0, abs=1e-15)
