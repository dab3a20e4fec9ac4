"""Bad input raises ConfigError naming the key; numerical failures are rows, not exceptions."""

from __future__ import annotations

import math

import pytest

import halfcar


def test_a_bad_key_raises_config_error_naming_it_with_its_line():
    with pytest.raises(halfcar.ConfigError) as info:
        halfcar.run("vehicle:\n  seat:\n    mass_gk: 80\n")
    err = info.value
    assert isinstance(err, ValueError) and isinstance(err, halfcar.HalfcarError)
    assert err.path == "vehicle.seat.mass_gk"
    assert (err.line, err.column) == (3, 5)
    assert "mass_kg" in str(err)


def test_a_nan_in_a_dict_config_is_rejected():
    with pytest.raises(halfcar.ConfigError) as info:
        halfcar.run({"vehicle": {"battery": {"position_m": math.nan}}})
    assert info.value.path == "vehicle.battery.position_m"
    assert "finite" in str(info.value)


def test_a_non_positive_speed_in_a_dict_names_the_key():
    with pytest.raises(halfcar.ConfigError, match="speed_kmh"):
        halfcar.run({"speed_kmh": [30, 0]})


def test_an_unsupported_value_type_is_a_config_error():
    with pytest.raises(halfcar.ConfigError, match="speed_kmh"):
        halfcar.run({"speed_kmh": object()})


def test_a_missing_file_is_a_config_error():
    with pytest.raises(halfcar.ConfigError, match="cannot read"):
        halfcar.run("no/such/config.yaml")


def test_simulate_needs_a_single_case_and_equilibrium_treats_a_sweep_as_modes_does():
    with pytest.raises(halfcar.ConfigError, match="single case"):
        halfcar.simulate({"speed_kmh": [30, 40]})
    # The speed changes no equilibrium: one vehicle, one row.
    frame = halfcar.equilibrium({"speed_kmh": [30, 40]})
    assert len(frame) == 1
    assert list(frame["status"]) == ["ok"]


HARSH = {
    "road": {"kind": "sine", "amplitude_m": [0.01, 0.1], "wavelength_m": 0.2, "length_m": 60},
    "speed_kmh": 96,
    "model": {"motor_unbalance": False},
    "vehicle": {"battery": {"position_m": 1.5}},
}


def test_a_diverging_case_is_a_row_with_its_status_not_an_exception():
    res = halfcar.run(HARSH)
    assert list(res.cases["status"]) == ["ok", "diverged"]
    assert math.isnan(res.cases["seat_acc_rms_m_s2"].iloc[1])
    assert [(f.case, f.status) for f in res.failures] == [(1, "diverged")]


def test_a_single_diverging_simulation_raises_simulation_error():
    single = dict(HARSH, road=dict(HARSH["road"], amplitude_m=0.1))
    with pytest.raises(halfcar.SimulationError) as info:
        halfcar.simulate(single)
    assert info.value.status == "diverged"


def test_a_profile_of_a_road_too_long_to_sample_is_refused_not_an_abort():
    road = {"speed_kmh": 50, "road": {"kind": "sine", "length_m": 1e9}, "solver": {"method": "dopri5"}}
    with pytest.raises(halfcar.ConfigError, match="road.length_m"):
        halfcar.road_profile(road)


def test_a_history_too_long_to_hold_is_refused_before_it_runs():
    road = {"speed_kmh": 50, "road": {"kind": "sine", "length_m": 1e7}, "solver": {"max_steps": 10**12}}
    with pytest.raises(halfcar.ConfigError, match="history"):
        halfcar.simulate(road)


@pytest.mark.parametrize(
    "signal, fs, words",
    [
        ([], 100.0, "empty"),
        ([0.0, math.nan, 1.0], 100.0, "sample 1"),
        ([0.0, math.inf], 100.0, "sample 1"),
        ([1.0] * 10, 1e-300, "sampling rate"),
        ([1.0] * 10, math.nan, "sampling rate"),
    ],
)
def test_comfort_metrics_refuse_signals_that_mean_nothing(signal, fs, words):
    with pytest.raises(ValueError, match=words):
        halfcar.comfort.metrics(signal, fs)
    with pytest.raises(ValueError, match=words):
        halfcar.comfort.weighting_wk(signal, fs)


@pytest.mark.parametrize(
    "config, key",
    [
        ({"speed_kmh": {"from": 1, "to": 2, "step": 1e-16}}, "speed_kmh"),
        ({"speed_kmh": {"from": 1, "to": 1e300, "step": 1}}, "speed_kmh"),
        ({"road": {"kind": "iso8608", "harmonics": 100_000_000}}, "road.harmonics"),
        ({"speed_kmh": 1e5}, "speed_kmh"),
        ({"vehicle": {"battery": {"position_m": 100.0}}}, "vehicle.battery.position_m"),
    ],
)
def test_hostile_values_are_config_errors_naming_their_key(config, key):
    with pytest.raises(halfcar.ConfigError) as info:
        halfcar.run(config)
    assert info.value.path == key, str(info.value)


def test_a_step_too_fine_to_ride_fails_the_ride_but_not_what_takes_no_step():
    config = {"solver": {"method": "rk4", "step_s": 1e-300}}
    x, u = halfcar.road_profile(config)
    assert len(x) == len(u) > 1
    assert halfcar.road(config)["length_m"] > 0
    results = halfcar.run(config)
    assert [f.status for f in results.failures] == ["invalid"]
    assert "RK4 steps" in results.failures[0].reason
    with pytest.raises(halfcar.SimulationError, match="RK4 steps"):
        halfcar.simulate(config)
