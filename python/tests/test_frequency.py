"""The frequency domain from Python: `halfcar.frf` against `halfcar frf`, and the spectral method."""

from __future__ import annotations

import subprocess

import numpy as np
import pandas as pd

import halfcar

FRF_SWEEP = """\
vehicle:
  battery:
    position_m: [0.5, 1.9]
speed_kmh: [30, 60]
frf: { min_hz: 0.5, max_hz: 30, points: 60 }
"""


def test_frf_equals_the_cli_frf_csv(halfcar_bin, tmp_path):
    config = tmp_path / "frf.yaml"
    config.write_text(FRF_SWEEP)
    subprocess.run(
        [str(halfcar_bin), "frf", "-q", "--config", str(config), "--out", str(tmp_path / "out")],
        check=True,
    )
    expected = pd.read_csv(tmp_path / "out" / "frf.csv")
    frame = halfcar.frf(str(config))
    assert list(frame.columns) == list(expected.columns)
    assert len(frame) == 4 * 60
    # The CSV holds each number in its shortest exact form: the same bits.
    np.testing.assert_array_equal(frame.to_numpy(dtype=float), expected.to_numpy(dtype=float))
    assert frame.attrs["failures"] == []


def test_frf_gains_fall_off_as_the_tyre_filters_the_road():
    frame = halfcar.frf({"frf": {"min_hz": 0.01, "max_hz": 100, "points": 30}})
    # Far below the body modes the seat rides the road rigidly: acceleration gain ω² per metre.
    low = frame.iloc[0]
    omega = 2 * np.pi * low["frequency_hz"]
    assert abs(low["seat_acc_gain"] / omega**2 - 1) < 1e-3
    # Far above the wheel-hop mode the sprung mass barely moves.
    assert frame["seat_acc_gain"].iloc[-1] < 1e-2 * frame["seat_acc_gain"].max()


def test_spectral_results_scale_with_the_class_psd_without_unbalance():
    config = {
        "vehicle": {"battery": {"position_m": 1.1}},
        "model": {"motor_unbalance": False},
        "road": {"kind": "iso8608", "class": ["B", "D"]},
        "speed_kmh": 50,
        "solver": {"method": "spectral"},
    }
    cases = halfcar.run(config).cases
    assert list(cases["status"]) == ["ok", "ok"]
    # Gd(n0) of class D is 16 times class B's: every RMS of the linear model 4 times.
    ratio = cases["seat_acc_rms_m_s2"].iloc[1] / cases["seat_acc_rms_m_s2"].iloc[0]
    assert abs(ratio - 4.0) < 1e-9
    assert np.isnan(cases["seat_acc_peak_m_s2"]).all()
