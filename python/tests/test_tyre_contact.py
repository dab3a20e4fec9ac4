"""Contact patches and suspension stops from Python: the keys reach the model, the frequency
response carries the patch's transfer function, and the stops' columns appear when a stop does."""

from __future__ import annotations

import numpy as np
import pytest

import halfcar
from halfcar._api import COLUMNS

SHORT_HUMPS = {"speed_kmh": 30, "road": {"length_m": 40, "obstacle_length_m": 20, "count": 4}}


def _with_patches(config: dict, front_m: float, rear_m: float) -> dict:
    vehicle = {"front": {"tire": {"footprint_m": front_m}}, "rear": {"tire": {"footprint_m": rear_m}}}
    return {**config, "vehicle": vehicle}


def test_the_frequency_response_of_a_single_tyre_is_the_point_contacts_times_the_patchs_sinc():
    # Front tyre alone: its input is the road's mean over the patch, sinc(f L / V) times the road.
    settings = {"frf": {"input": "front", "min_hz": 0.5, "max_hz": 60, "points": 40}, "speed_kmh": 36}
    point = halfcar.frf(settings)
    patch = halfcar.frf(_with_patches(settings, 0.15, 0.0))
    f = point["frequency_hz"].to_numpy()
    # numpy's sinc is the normalised one, sin(πx)/(πx); V = 10 m/s.
    gain = np.abs(np.sinc(f * 0.15 / 10.0))
    for output in ("seat_acc", "body_acc", "front_tire_load", "battery_acc"):
        np.testing.assert_allclose(
            patch[f"{output}_gain"].to_numpy(), gain * point[f"{output}_gain"].to_numpy(), rtol=1e-9
        )


def test_a_patch_smooths_the_humps_a_little_and_a_sinusoid_of_its_length_entirely():
    point = halfcar.run(SHORT_HUMPS).cases.iloc[0]
    patch = halfcar.run(_with_patches(SHORT_HUMPS, 0.15, 0.15)).cases.iloc[0]
    assert 0.99 * point["seat_acc_rms_m_s2"] < patch["seat_acc_rms_m_s2"] < point["seat_acc_rms_m_s2"]
    # A patch as long as the wave: the road under each tyre is flat, the car stays at rest.
    wave = {"road": {"kind": "sine", "amplitude_m": 0.01, "wavelength_m": 0.2, "length_m": 10},
            "model": {"motor_unbalance": False}}
    still = halfcar.run(_with_patches(wave, 0.2, 0.2)).cases.iloc[0]
    assert still["seat_acc_rms_m_s2"] < 1e-12


def test_the_stops_columns_appear_with_a_stop_and_report_it_met():
    plain = halfcar.run(SHORT_HUMPS).cases
    assert not set(COLUMNS["end_stops"]) & set(plain.columns)
    stops = {**SHORT_HUMPS, "vehicle": {"front": {"suspension": {
        "bump_stop": {"clearance_m": 0.05, "stiffness_n_m": 2e7, "exponent": 2}}}}}
    row = halfcar.run(stops).cases.iloc[0]
    for column in COLUMNS["end_stops"]:
        assert column in row.index
    assert row["front_bump_stop_contact_s"] > 0
    assert row["front_bump_stop_force_max_n"] > 0
    # No rear stop and no front rebound stop: empty cells.
    assert np.isnan(row["rear_bump_stop_contact_s"]) and np.isnan(row["front_rebound_stop_force_max_n"])
    sim = halfcar.simulate(stops)
    assert sim.metrics["front_bump_stop_force_max_n"] == row["front_bump_stop_force_max_n"]
    # Met, the stop changes the ride (its bounce may even carry the suspension further into
    # extension than the free ride goes, as on the humps: docs/tyre-contact.md).
    assert row["seat_acc_rms_m_s2"] != plain.iloc[0]["seat_acc_rms_m_s2"]


def test_a_stop_without_its_stiffness_names_the_key():
    bad = {"vehicle": {"rear": {"suspension": {"rebound_stop": {"clearance_m": 0.08}}}}}
    with pytest.raises(halfcar.ConfigError, match=r"rebound_stop.*stiffness_n_m"):
        halfcar.run(bad)
