"""`halfcar.run`, `simulate` and `equilibrium` give the command line's numbers."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

import halfcar

from conftest import ROOT, SMALL_SWEEP, run_cli


def test_equilibrium_reproduces_spec_table_to_four_decimals():
    # spec §11 at l_Bat = 0.5 m, both seat modes
    expected = {
        "theta_rad": -0.0025,
        "y_body_m": -0.1011,
        "y_front_motor_m": -0.0326,
        "y_rear_motor_m": -0.0338,
        "y_seat_m": -0.1445,
        "y_front_unsprung_m": -0.0198,
        "y_rear_unsprung_m": -0.0210,
    }
    for mode in ["signed", "thesis"]:
        eq = halfcar.equilibrium({"vehicle": {"battery": {"position_m": 0.5}}, "model": {"seat_offset": mode}})
        for key, value in expected.items():
            assert round(eq[key], 4) == value, (mode, key, eq[key])
        assert abs(eq["l_cg_m"] - 1.29019) < 5e-6


def test_equilibrium_has_the_keys_of_the_cli_json(halfcar_bin, tmp_path):
    config = tmp_path / "eq.yaml"
    config.write_text("vehicle: {battery: {position_m: 2.3}}\n")
    cli = json.loads(run_cli(halfcar_bin, "equilibrium", "--json", "--config", str(config)).stdout)
    py = halfcar.equilibrium(config)
    assert list(py) == list(cli)
    for key in cli:
        assert py[key] == cli[key]


def test_run_equals_the_cli_results_csv_row_for_row(halfcar_bin, small_sweep, tmp_path):
    out = tmp_path / "out"
    assert run_cli(halfcar_bin, "run", "-q", "--config", str(small_sweep), "--out", str(out)).returncode == 0
    res = halfcar.run(small_sweep)
    cli = pd.read_csv(out / "results.csv")
    assert list(res.cases.columns) == list(cli.columns)
    pd.testing.assert_frame_equal(res.cases, cli, check_dtype=False, rtol=0, atol=0)
    pd.testing.assert_frame_equal(res.optimum, pd.read_csv(out / "optimum.csv"), check_dtype=False, rtol=0, atol=0)
    pd.testing.assert_frame_equal(
        res.position_mean, pd.read_csv(out / "position_mean.csv"), check_dtype=False, rtol=0, atol=0
    )


def test_output_objective_ranks_the_python_optima_as_the_cli_does(halfcar_bin, tmp_path):
    config = tmp_path / "wk.yaml"
    config.write_text(
        SMALL_SWEEP + "metrics: {iso2631: true}\noutput: {objective: seat_acc_wk_rms_m_s2}\n"
    )
    out = tmp_path / "out"
    assert run_cli(halfcar_bin, "run", "-q", "--config", str(config), "--out", str(out)).returncode == 0
    res = halfcar.run(config)
    cli = pd.read_csv(out / "optimum.csv")
    pd.testing.assert_frame_equal(res.optimum, cli, check_dtype=False, rtol=0, atol=0)
    assert set(res.optimum["objective"]) == {"seat_acc_wk_rms_m_s2"}
    # Each scenario's best is the least Wk-weighted RMS of its row of results.
    for _, row in res.optimum.iterrows():
        at_speed = res.cases[res.cases["speed_kmh"] == row["speed_kmh"]]
        best = at_speed.loc[at_speed["seat_acc_wk_rms_m_s2"].idxmin()]
        assert row["battery_opt_m"] == best["vehicle.battery.position_m"]
        assert row["seat_acc_wk_rms_m_s2_min"] == best["seat_acc_wk_rms_m_s2"]
    pd.testing.assert_frame_equal(
        res.position_mean, pd.read_csv(out / "position_mean.csv"), check_dtype=False, rtol=0, atol=0
    )


def test_a_yaml_string_a_dict_and_a_path_are_the_same_configuration(small_sweep):
    from_path = halfcar.run(small_sweep).cases
    from_text = halfcar.run(SMALL_SWEEP).cases
    as_dict = {
        "vehicle": {"battery": {"position_m": [0.5, 1.1, 1.9]}},
        "road": {"kind": "sine_squared", "height_m": 0.12, "count": 2, "obstacle_length_m": 10, "length_m": 20},
        "speed_kmh": [30, 60],
    }
    from_dict = halfcar.run(as_dict).cases
    pd.testing.assert_frame_equal(from_path, from_text)
    pd.testing.assert_frame_equal(from_path, from_dict)


def test_results_carry_the_resolved_config_and_no_failures(small_sweep):
    res = halfcar.run(small_sweep, threads=1)
    assert res.config["vehicle"]["seat"]["mass_kg"] == 85.0
    assert res.config["vehicle"]["battery"]["position_m"] == [0.5, 1.1, 1.9]
    assert res.failures == []
    assert len(res.cases) == 6 and (res.cases["status"] == "ok").all()


def test_simulate_shapes_units_and_rms_agree_with_run():
    config = {"road": {"length_m": 20, "obstacle_length_m": 10, "count": 2}, "speed_kmh": 36}
    sim = halfcar.simulate(config)
    n = len(sim.t)
    assert n == 20001  # 2 s at 0.1 ms, both ends
    assert sim.states.shape == (n, 14)
    assert sim.accelerations.shape == (n, 7)
    assert sim.seat_acceleration.shape == (n,)
    assert sim.t[0] == 0.0 and sim.t[-1] == pytest.approx(2.0, abs=1e-12)
    assert np.all(np.diff(sim.t) > 0)
    # the thesis' RMS: every sample counts once
    rms = math.sqrt(np.mean(sim.seat_acceleration**2))
    assert rms == pytest.approx(sim.seat_acc_rms_m_s2, rel=1e-12)
    row = halfcar.run(config).cases.iloc[0]
    assert row["seat_acc_rms_m_s2"] == sim.seat_acc_rms_m_s2
    # the road: the humps' crest height, and the rear following the front by l/V = 0.27 s
    assert sim.road_front.max() == pytest.approx(0.12, abs=1e-6)
    k = int(round(0.27 / 1e-4))
    assert np.allclose(sim.road_rear[k:], sim.road_front[: n - k], atol=1e-9)
    frame = sim.to_pandas()
    assert list(frame.columns)[:2] == ["t_s", "y_rear_motor_m"] and frame.shape == (n, 27)
    assert list(frame.columns)[-1] == "a_battery_m_s2"


def test_simulate_thins_its_rows_as_history_every_s_says_and_keeps_the_points_it_keeps():
    config = {"road": {"length_m": 20, "obstacle_length_m": 10, "count": 2}, "speed_kmh": 36}
    full = halfcar.simulate(config)
    thinned = halfcar.simulate({**config, "output": {"history_every_s": 0.01}})
    # 2 s at a row every 10 ms: 201 rows, the first and the last point included.
    assert len(thinned.t) == 201
    assert thinned.t[0] == 0.0 and thinned.t[-1] == full.t[-1]
    # Every 100th point of the 0.1 ms ride, exactly as computed.
    assert np.array_equal(thinned.t, full.t[::100])
    assert np.array_equal(thinned.states, full.states[::100])
    assert np.array_equal(thinned.accelerations, full.accelerations[::100])
    assert thinned.seat_acc_rms_m_s2 == full.seat_acc_rms_m_s2


def test_progress_reports_every_case_up_to_the_total(small_sweep):
    calls = []
    halfcar.run(small_sweep, progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (6, 6)
    assert all(total == 6 for _, total in calls)
    assert [d for d, _ in calls] == sorted(d for d, _ in calls)


def test_the_published_humps_column_through_python():
    text = (ROOT / "configs" / "humps-thesis.yaml").read_text()
    text = text.replace("speed_kmh: { from: 30, to: 120, step: 10 }", "speed_kmh: 30")
    res = halfcar.run(text)
    table = res.cases.set_index("vehicle.battery.position_m")["seat_acc_rms_m_s2"]
    for position, expected in [(-0.4, 3.0937), (0.5, 1.9533), (1.1, 1.1189), (1.5, 1.5450), (3.1, 4.6877)]:
        assert abs(table[position] - expected) / expected < 1e-3
    assert res.optimum["battery_opt_m"].iloc[0] == 1.1


def test_road_profile_is_the_configured_road():
    x, u = halfcar.road_profile({"road": {"kind": "sine", "amplitude_m": 0.02, "wavelength_m": 5, "length_m": 20}})
    assert x[0] == 0.0 and x[-1] == pytest.approx(20.0)
    assert np.allclose(u, 0.02 * np.sin(2 * np.pi * x / 5), atol=1e-12)


def test_an_iso8608_road_is_the_same_for_the_same_seed_and_has_its_class_variance():
    config = {"road": {"kind": "iso8608", "class": "D", "seed": 3, "length_m": 2000, "fade_in_m": 0}}
    x, u = halfcar.road_profile(config)
    x2, u2 = halfcar.road_profile(config)
    assert np.array_equal(u, u2)
    _, other = halfcar.road_profile({"road": dict(config["road"], seed=4)})
    assert not np.array_equal(u, other)
    expected = 1024e-6 * 0.1**2 * (1 / 0.011 - 1 / 2.83)
    assert np.var(u) == pytest.approx(expected, rel=0.1)


def test_modes_are_a_dataframe_with_the_cli_columns(halfcar_bin, tmp_path):
    config = tmp_path / "m.yaml"
    config.write_text("vehicle: {battery: {position_m: [0.5, 2.5]}}\n")
    out = tmp_path / "out"
    assert run_cli(halfcar_bin, "modes", "--config", str(config), "--out", str(out)).returncode == 0
    frame = halfcar.modes(config)
    pd.testing.assert_frame_equal(frame, pd.read_csv(out / "modes.csv"), check_dtype=False, rtol=0, atol=0)
    assert len(frame) == 14 and frame["frequency_hz"].between(1.0, 13.5).all()


def test_the_equilibrium_of_a_sweep_is_a_dataframe_with_the_cli_columns(halfcar_bin, tmp_path):
    config = tmp_path / "e.yaml"
    config.write_text("vehicle: {battery: {position_m: [0.5, 2.5]}}\nspeed_kmh: [30, 60]\n")
    out = tmp_path / "out"
    assert run_cli(halfcar_bin, "equilibrium", "--config", str(config), "--out", str(out)).returncode == 0
    frame = halfcar.equilibrium(config)
    assert isinstance(frame, pd.DataFrame)
    pd.testing.assert_frame_equal(frame, pd.read_csv(out / "equilibrium.csv"), check_dtype=False, rtol=0, atol=0)
    # one row per vehicle, each the single case's equilibrium
    assert len(frame) == 2
    single = halfcar.equilibrium({"vehicle": {"battery": {"position_m": 2.5}}})
    assert frame["theta_rad"].iloc[1] == single["theta_rad"]
