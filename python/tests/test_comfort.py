"""`halfcar.comfort`: the ISO 2631-1 weighting and metrics on any signal."""

from __future__ import annotations

import math

import numpy as np
import pytest

import halfcar
from halfcar import comfort


def test_a_one_hertz_sine_is_weighted_by_the_standards_0_4825():
    fs = 1000.0
    t = np.arange(0, 40.0, 1 / fs)
    weighted = comfort.weighting_wk(np.sin(2 * math.pi * t), fs)
    tail = weighted[int(20 * fs):]
    gain = math.sqrt(2 * np.mean(tail**2))
    assert gain == pytest.approx(0.4825, abs=5e-4)


def test_metrics_of_a_simulated_seat_equal_the_run_columns():
    config = {"speed_kmh": 40, "metrics": {"iso2631": True}, "road": {"length_m": 40, "obstacle_length_m": 20, "count": 4}}
    sim = halfcar.simulate(config)
    got = comfort.metrics(sim.seat_acceleration, fs=1e4)
    row = halfcar.run(config).cases.iloc[0]
    assert got["wk_rms_m_s2"] == pytest.approx(row["seat_acc_wk_rms_m_s2"], rel=1e-3)
    assert got["vdv_m_s1_75"] == pytest.approx(row["seat_vdv_m_s1_75"], rel=1e-3)
    assert got["mtvv_m_s2"] == pytest.approx(row["seat_mtvv_m_s2"], rel=1e-3)
    assert got["comfort"] == row["comfort"]
    assert sim.metrics["seat_acc_wk_rms_m_s2"] == row["seat_acc_wk_rms_m_s2"]


def test_a_bad_sampling_rate_is_a_value_error():
    with pytest.raises(ValueError, match="fs"):
        comfort.metrics([0.0, 1.0], fs=0.0)
