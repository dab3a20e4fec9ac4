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


def test_simulate_and_equilibrium_need_a_single_case():
    with pytest.raises(halfcar.ConfigError, match="single case"):
        halfcar.simulate({"speed_kmh": [30, 40]})
    with pytest.raises(halfcar.ConfigError, match="single case"):
        halfcar.equilibrium({"speed_kmh": [30, 40]})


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
