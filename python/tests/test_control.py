"""Controlled suspensions from Python: the LQR's gain against SciPy's Riccati solver on the very
matrices halfcar prints, `halfcar.control` against `halfcar control --json`, and a controlled
ride's history and metrics."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest
from scipy.linalg import solve_continuous_are

import halfcar

WEIGHTS = {
    "seat_acc": 1.0,
    "body_acc": 0.5,
    "body_pitch_acc": 0.2,
    "suspension_travel": 1.0e4,
    "tire_deflection": 1.0e5,
}

LQR = {
    "control": {"law": "lqr", "lqr": {"weights": WEIGHTS, "force_weight": 1.0e-6}},
    "road": {"kind": "iso8608", "class": "C", "length_m": 100},
    "speed_kmh": 60,
}


def relative(x: np.ndarray, y: np.ndarray) -> float:
    return float(np.linalg.norm(x - y) / np.linalg.norm(y))


@pytest.mark.parametrize("force_weight", [1.0e-8, 1.0e-6, 1.0e-4])
@pytest.mark.parametrize("position_m", [0.3, 1.5, 2.6])
def test_the_gain_is_scipys_riccati_solution(force_weight, position_m):
    config = {
        **LQR,
        "control": {"law": "lqr", "lqr": {"weights": WEIGHTS, "force_weight": force_weight}},
        "vehicle": {"battery": {"position_m": position_m}},
    }
    d = halfcar.control(config)
    p = solve_continuous_are(d["a"], d["b"], d["q"], d["r"], s=d["n"])
    k = np.linalg.solve(d["r"], d["b"].T @ p + d["n"].T)
    assert relative(d["k"], k) < 1e-8
    assert relative(d["p"], p) < 1e-8
    closed = np.linalg.eigvals(d["a"] - d["b"] @ d["k"])
    assert np.all(closed.real < 0)
    np.testing.assert_allclose(np.sort_complex(d["poles"]), np.sort_complex(closed), rtol=1e-9)


def test_the_cost_enters_the_riccati_equation_as_the_weights_say():
    d = halfcar.control(LQR)
    w = np.diag(
        [
            WEIGHTS["seat_acc"],
            WEIGHTS["body_acc"],
            WEIGHTS["body_pitch_acc"],
            WEIGHTS["suspension_travel"],
            WEIGHTS["suspension_travel"],
            WEIGHTS["tire_deflection"],
            WEIGHTS["tire_deflection"],
        ]
    )
    c, dd = d["c"], d["d"]
    np.testing.assert_allclose(d["q"], c.T @ w @ c, rtol=1e-12, atol=0)
    np.testing.assert_allclose(d["r"], 1e-6 * np.eye(2) + dd.T @ w @ dd, rtol=1e-12)
    np.testing.assert_allclose(d["n"], c.T @ w @ dd, rtol=1e-12, atol=1e-300)
    # The seat's acceleration does not depend on the actuators; the body's does.
    assert d["outputs"][0] == "seat_acc" and not dd[0].any()
    assert dd[1].all()
    # The accelerations are the rows of A and B they are read from.
    for row, state in [(0, "v_seat_m_s"), (1, "v_body_m_s"), (2, "pitch_rate_rad_s")]:
        i = d["states"].index(state)
        np.testing.assert_array_equal(c[row], d["a"][i])
        np.testing.assert_array_equal(dd[row], d["b"][i])


def test_a_sweep_has_one_design_per_vehicle_as_the_command_line_prints(halfcar_bin, tmp_path):
    config = tmp_path / "lqr.yaml"
    config.write_text(
        json.dumps({**LQR, "vehicle": {"battery": {"position_m": [0.5, 2.0]}}, "speed_kmh": [40, 80]})
    )
    printed = subprocess.run(
        [str(halfcar_bin), "control", "--json", "--config", str(config)],
        check=True,
        capture_output=True,
        text=True,
    )
    expected = json.loads(printed.stdout)["designs"]
    designs = halfcar.control(str(config))
    # The speed changes no design: one per battery position.
    assert len(designs) == len(expected) == 2
    for got, want in zip(designs, expected):
        assert got["case"] == want["case"]
        for key in "abcdqrnpk":
            np.testing.assert_array_equal(got[key], np.array(want[key]))
    assert designs[0]["case"] == {"vehicle.battery.position_m": "0.5"}
    assert not np.array_equal(designs[0]["k"], designs[1]["k"])


def test_the_frequency_response_of_a_switching_law_is_refused_by_name():
    with pytest.raises(halfcar.ConfigError, match="control.law.*switches"):
        halfcar.frf({"control": {"law": "skyhook"}})
    closed = halfcar.frf({"control": {"law": "active_skyhook", "c_sky": 4000}})
    open_loop = halfcar.frf({})
    assert not np.array_equal(closed["body_acc_gain"].to_numpy(), open_loop["body_acc_gain"].to_numpy())


def test_a_law_without_a_design_is_refused_by_name():
    with pytest.raises(halfcar.ConfigError, match="control.law"):
        halfcar.control({**LQR, "control": {"law": "skyhook"}})


def test_a_controlled_ride_reports_its_dampers_and_actuators():
    sky = halfcar.simulate({**LQR, "control": {"law": "skyhook"}})
    assert sky.control_names == ["front_damper_coefficient_n_s_m", "rear_damper_coefficient_n_s_m"]
    assert sky.control.shape == (len(sky.t), 2)
    assert sky.control.min() >= 300 and sky.control.max() <= 4000
    assert sky.metrics["front_damper_power_mean_w"] > 0
    frame = sky.to_pandas()
    assert list(frame.columns[-2:]) == sky.control_names
    active = halfcar.simulate(LQR)
    assert active.control_names == ["front_actuator_force_n", "rear_actuator_force_n"]
    peak = np.abs(active.control).max(axis=0)
    assert peak[0] == active.metrics["front_actuator_force_max_n"]
    assert peak[1] == active.metrics["rear_actuator_force_max_n"]
    passive = halfcar.simulate({k: v for k, v in LQR.items() if k != "control"})
    assert passive.control_names == [] and passive.control.shape[1] == 0
    assert active.seat_acc_rms_m_s2 < passive.seat_acc_rms_m_s2


def test_results_gain_the_control_columns_only_where_a_case_is_controlled():
    columns = halfcar._api.COLUMNS
    plain = halfcar.run({"road": LQR["road"], "speed_kmh": 60}).cases
    assert not set(columns["control"] + columns["actuators"]) & set(plain.columns)
    mixed = halfcar.run({**LQR, "control": {**LQR["control"], "law": ["skyhook", "lqr"]}}).cases
    for column in columns["control"] + columns["actuators"]:
        assert column in mixed.columns
    semi, active = mixed.iloc[0], mixed.iloc[1]
    assert np.isnan(semi["front_actuator_power_mean_w"])
    assert active["front_actuator_power_mean_w"] > 0
