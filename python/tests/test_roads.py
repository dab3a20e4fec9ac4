"""Roads as engineers receive them: OpenCRG surfaces cross-checked against an independent reader
and writer (pyopencrg), and `halfcar.road` against `halfcar road --json`."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest

import halfcar

pyopencrg = pytest.importorskip("pyopencrg")

# The number of significant digits each format keeps (relative), and the absolute floor of the
# text formats' fixed decimals.
PRECISION = {"LRFI": 1e-7, "LDFI": 1e-14, "KRBI": 2e-7, "KDBI": 1e-15}


def _surface() -> "pyopencrg.CrgRoad":
    """A 30 m, 3 m wide random-looking surface on a sloped and banked reference line, both given by
    channel (they vary along the road)."""
    rng = np.random.default_rng(7)
    u_inc = 0.1
    nu, v = 301, np.linspace(-1.5, 1.5, 7)
    u = np.arange(nu) * u_inc
    z = 0.01 * np.sin(2 * np.pi * u / 4.0)[:, None] + 0.003 * rng.standard_normal((nu, v.size))
    slope = 0.02 * np.sin(2 * np.pi * u[1:] / 30.0)
    banking = 0.01 + 0.005 * np.cos(2 * np.pi * u / 15.0)
    return pyopencrg.CrgRoad(z, u_inc=u_inc, v=v, slope=slope, banking=banking)


def _stations(config: dict, count: int, u_inc: float) -> "tuple[np.ndarray, np.ndarray]":
    """halfcar's road under the front tyre at the samples nearest each of the file's stations:
    where (m from the start) and how high (relative to the start)."""
    x, h = halfcar.road_profile(config)
    at = np.rint(np.arange(count) * u_inc / (x[1] - x[0])).astype(int)
    np.testing.assert_allclose(x[at], np.arange(count) * u_inc, atol=1e-9)
    return x[at], h[at]


@pytest.mark.parametrize("fmt", ["LRFI", "LDFI", "KRBI", "KDBI"])
def test_a_crg_cut_is_the_surface_along_its_offset_to_the_files_precision(tmp_path, fmt):
    road = _surface()
    path = tmp_path / f"road-{fmt}.crg"
    road.save(str(path), fmt=fmt)
    back = pyopencrg.read(str(path))
    for v in (-1.5, -0.7, 0.0, 0.25, 1.5):
        config = {"road": {"kind": "crg", "file": str(path), "v_m": v}}
        x, heights = _stations(config, road.nu, road.u_inc)
        u = road.u_start + x
        at = np.full_like(u, v)
        # The other reader of the same file: the same numbers, up to the order of the arithmetic.
        read = back.uv_to_z(u, at) - back.uv_to_z(road.u_start, v)
        np.testing.assert_allclose(heights, read, rtol=0, atol=1e-15)
        # The surface as written: to the precision the format keeps.
        exact = road.uv_to_z(u, at) - road.uv_to_z(road.u_start, v)
        scale = np.abs(exact).max()
        np.testing.assert_allclose(heights, exact, rtol=0, atol=4 * PRECISION[fmt] * scale)


def test_road_describes_a_crg_cut_like_the_command_line_and_the_same_heights_as_a_csv(halfcar_bin, tmp_path):
    road = _surface()
    path = tmp_path / "road.crg"
    road.save(str(path), fmt="KDBI")
    config = tmp_path / "crg.yaml"
    config.write_text(f"road: {{kind: crg, file: '{path}', v_m: 0.5}}\n")
    described = halfcar.road(str(config))
    cli = subprocess.run(
        [str(halfcar_bin), "road", "--json", "--config", str(config)],
        check=True,
        capture_output=True,
        text=True,
    )
    assert described == json.loads(cli.stdout)
    assert described["kind"] == "crg"
    assert described["length_m"] == pytest.approx(30.0)
    assert set(described) == {"kind", "length_m", "rms_height_m", "iri_m_km", "iso8608_class", "psd_gd0_m3"}
    # The cut at (within 1e-9 m of) its stations, as a measured profile: the same road, described
    # alike to the sampling.
    _, heights = _stations({"road": {"kind": "crg", "file": str(path), "v_m": 0.5}}, road.nu, road.u_inc)
    csv = tmp_path / "cut.csv"
    csv.write_text("x_m,height_m\n" + "".join(f"{float(i * road.u_inc)!r},{float(h)!r}\n" for i, h in enumerate(heights)))
    as_profile = halfcar.road({"road": {"kind": "profile", "file": str(csv)}})
    assert as_profile["iri_m_km"] == pytest.approx(described["iri_m_km"], rel=1e-12)
    assert as_profile["iso8608_class"] == described["iso8608_class"]


def test_road_is_a_list_with_the_swept_keys_where_roads_are_swept():
    described = halfcar.road({"road": {"kind": "iso8608", "class": ["B", "D"]}, "speed_kmh": [30, 60]})
    assert [r["road.class"] for r in described] == ["B", "D"]
    assert [r["iso8608_class"] for r in described] == ["B", "D"]
    assert described[0]["iri_m_km"] < described[1]["iri_m_km"]
