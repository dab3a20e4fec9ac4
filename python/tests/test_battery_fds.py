"""The battery's vibration life against FatigueDS, the open implementation of Lalanne's fatigue
damage and extreme response spectra: the same spectra from a PSD, from a sine and from a ride of
halfcar's own; the pack's acceleration from the body's kinematics; the duty cycle's damage
against a test profile recomputed from the spectra."""

from __future__ import annotations

import contextlib
import io
import json
import pathlib
import subprocess

import FatigueDS
import numpy as np
import pandas as pd
import pytest

import halfcar

# Lalanne's usual relative spectrum, as FatigueDS names it: Q, and Basquin's k (b), C, p (K).
Q, B = 10.0, 8.0


def fatigueds_time(signal: np.ndarray, dt: float, f0: np.ndarray) -> FatigueDS.Spectrum:
    """FatigueDS's time-domain path (Duhamel convolution, rainflow, Miner) on `signal`."""
    spectrum = FatigueDS.Spectrum(freq_data=f0.copy(), Q=Q)
    with contextlib.redirect_stderr(io.StringIO()):  # its progress bars
        spectrum.set_random_load((signal, dt), unit="ms2")
        spectrum.get_fds(k=B, C=1, p=1)
        spectrum.get_ers()
    return spectrum


def fatigueds_ers_both_ways(signal: np.ndarray, dt: float, f0: np.ndarray) -> np.ndarray:
    """FatigueDS's ERS is the largest positive response; halfcar's the largest of either sign:
    the larger of the signal's and of its negative's."""
    return np.maximum(fatigueds_time(signal, dt, f0).ers, fatigueds_time(-signal, dt, f0).ers)


def test_a_white_noise_psd_gives_fatigueds_narrow_band_spectra() -> None:
    f0 = np.geomspace(5.0, 100.0, 12)
    df = 0.5
    frequency = np.arange(1.0, 500.0 + df / 2, df)
    psd = np.full_like(frequency, 0.1)
    reference = FatigueDS.Spectrum(freq_data=f0.copy(), Q=Q)
    reference.set_random_load((psd, frequency), T=3600.0, unit="ms2")
    reference.get_fds(k=B, C=2.0, p=3.0)
    reference.get_ers()
    ours = halfcar.fatigue_spectrum(
        frequency_hz=[1.0, 500.0],
        psd_m2_s4_hz=[0.1, 0.1],
        duration_s=3600.0,
        f_min_hz=5.0,
        f_max_hz=100.0,
        points=12,
        k=3.0,
        c=2.0,
    )
    np.testing.assert_allclose(ours.f0_hz, f0, rtol=1e-12)
    # The same closed forms (Lalanne's) over the same flat band: agreement to rounding, far
    # inside the 1 % asked for.
    np.testing.assert_allclose(ours.fds, reference.fds, rtol=1e-6)
    np.testing.assert_allclose(ours.ers_m_s2, reference.ers, rtol=1e-6)


def test_a_pure_sine_gives_fatigueds_time_domain_spectra() -> None:
    dt = 1e-4
    t = np.arange(0.0, 20.0 + dt / 2, dt)
    a = 3.0 * np.sin(2 * np.pi * 12.0 * t)
    f0 = np.geomspace(5.0, 50.0, 10)
    ours = halfcar.fatigue_spectrum(t=t, acceleration=a, f_min_hz=5.0, f_max_hz=50.0, points=10)
    reference = fatigueds_time(a, dt, f0)
    np.testing.assert_allclose(ours.fds, reference.fds, rtol=0.01)
    np.testing.assert_allclose(ours.ers_m_s2, fatigueds_ers_both_ways(a, dt, f0), rtol=0.01)


HUMPS = {
    "vehicle": {"battery": {"position_m": 2.2}},
    "road": {"kind": "sine_squared", "height_m": 0.075, "count": 4, "obstacle_length_m": 16, "length_m": 100},
    "speed_kmh": 30,
    "solver": {"method": "rk4", "step_s": 1e-4},
    "metrics": {"battery_fds": {"f_min_hz": 1.0, "f_max_hz": 50.0, "points": 12}},
}


def test_a_ride_of_halfcars_own_gives_fatigueds_time_domain_spectra() -> None:
    ride = halfcar.simulate(HUMPS)
    dt = float(np.median(np.diff(ride.t)))
    spectra = halfcar.battery_fds(HUMPS)
    f0 = spectra.f0_hz.to_numpy()
    reference = fatigueds_time(ride.battery_acceleration, dt, f0)
    np.testing.assert_allclose(spectra.fds, reference.fds, rtol=0.01)
    np.testing.assert_allclose(
        spectra.ers_m_s2, fatigueds_ers_both_ways(ride.battery_acceleration, dt, f0), rtol=0.01
    )
    # Far above the pack's motion an oscillator follows its base: the ERS tends to the largest
    # acceleration.
    assert spectra.ers_m_s2.iloc[-1] == pytest.approx(ride.metrics["battery_acc_peak_m_s2"], rel=0.03)


def test_the_pack_acceleration_is_the_body_point_at_the_battery() -> None:
    ride = halfcar.simulate(HUMPS)
    history = ride.to_pandas()
    arm = 2.2 - ride.metrics["l_cg_m"]
    theta, rate = history["theta_rad"], history["pitch_rate_rad_s"]
    expected = history["a_body_m_s2"] - arm * (
        history["pitch_acc_rad_s2"] * np.cos(theta) - rate**2 * np.sin(theta)
    )
    np.testing.assert_allclose(history["a_battery_m_s2"], expected, rtol=1e-12, atol=1e-12)
    rms = np.sqrt(np.trapezoid(history["a_battery_m_s2"] ** 2, ride.t) / (ride.t[-1] - ride.t[0]))
    assert ride.metrics["battery_acc_rms_m_s2"] == pytest.approx(rms, rel=1e-12)
    assert ride.metrics["battery_acc_peak_m_s2"] == pytest.approx(np.abs(expected).max(), rel=1e-12)


def test_the_pack_frequency_response_is_the_body_combination() -> None:
    config = {
        "vehicle": {"battery": {"position_m": [0.3, 2.6]}},
        "frf": {"min_hz": 0.5, "max_hz": 30.0, "points": 40},
    }
    frf = halfcar.frf(config)
    for position, block in frf.groupby("vehicle.battery.position_m"):
        case = {"vehicle": {"battery": {"position_m": float(position)}}}
        theta0 = halfcar.equilibrium(case)["theta_rad"]
        arm = (float(position) - halfcar.run(case).cases["l_cg_m"].iloc[0]) * np.cos(theta0)

        def complex_gain(name: str) -> np.ndarray:
            return block[f"{name}_gain"] * np.exp(1j * np.radians(block[f"{name}_phase_deg"]))

        expected = complex_gain("body_acc") - arm * complex_gain("body_pitch_acc")
        np.testing.assert_allclose(complex_gain("battery_acc"), expected, rtol=1e-9)


# NAVMAT P-9492 (US Navy, 1979): 20–80 Hz at +3 dB/octave from 0.01 g²/Hz, 0.04 g²/Hz to
# 350 Hz, then −3 dB/octave to 0.007 g²/Hz at 2000 Hz; 6.06 g RMS.
NAVMAT = "frequency_hz,psd_g2_hz\n20,0.01\n80,0.04\n350,0.04\n2000,0.007\n"


def duty_cycle(tmp_path: pathlib.Path) -> dict:
    (tmp_path / "navmat.csv").write_text(NAVMAT)
    return {
        "vehicle": {"battery": {"position_m": [0.0, 1.2, 2.4]}},
        "road": [
            {"name": "city", "kind": "sine_squared", "height_m": 0.075, "count": 4, "obstacle_length_m": 16, "length_m": 100},
            {"name": "rural", "kind": "iso8608", "class": "C", "length_m": 300},
        ],
        "speed_kmh": [30, 60],
        "zip": [["road", "speed_kmh"]],
        "weights": {"road": [0.6, 0.4]},
        "solver": {"method": "dopri5"},
        "metrics": {
            "battery_fds": {
                "f_min_hz": 10.0,
                "f_max_hz": 100.0,
                "points": 20,
                "duration_h": 5000,
                "test": {"file": str(tmp_path / "navmat.csv"), "duration_h": 1},
            }
        },
    }


def test_the_duty_cycles_damage_against_the_test_is_the_spectra_summed(tmp_path: pathlib.Path) -> None:
    config = duty_cycle(tmp_path)
    spectra = halfcar.battery_fds(config)
    mean = spectra.attrs["position_mean"]
    cases = halfcar.run(config).cases
    # FatigueDS's PSD path on the test, sampled finely (it takes a PSD as flat segments).
    knots = np.array([[20, 0.01], [80, 0.04], [350, 0.04], [2000, 0.007]])
    frequency = np.arange(20.0, 2000.0 + 0.025, 0.05)
    psd = np.exp(np.interp(np.log(frequency), np.log(knots[:, 0]), np.log(knots[:, 1])))
    f0 = np.geomspace(10.0, 100.0, 20)
    test = FatigueDS.Spectrum(freq_data=f0.copy(), Q=Q)
    test.set_random_load((psd, frequency), T=3600.0, unit="g")
    test.get_fds(k=B, C=1, p=1)
    for _, row in mean.iterrows():
        position = row["vehicle.battery.position_m"]
        life = np.zeros_like(f0)
        for road, share, speed in [("city", 0.6, 30.0), ("rural", 0.4, 60.0)]:
            fds = spectra[(spectra["vehicle.battery.position_m"] == position) & (spectra["road.name"] == road)]
            ride_s = {"city": 100.0, "rural": 300.0}[road] / (speed / 3.6)
            life += fds.fds.to_numpy() * share * 5000 * 3600 / ride_s
        assert row["battery_fds_max"] == pytest.approx(life.max(), rel=1e-9)
        in_band = f0 >= 20.0
        ratio = life[in_band] / test.fds[in_band]
        # FatigueDS sees the test as 0.05 Hz steps (and as 9.81 m/s² per g, halfcar 9.80665).
        assert row["battery_damage_ratio"] == pytest.approx(ratio.max(), rel=0.01)
        assert row["battery_test_equivalent_h"] == pytest.approx(ratio.max(), rel=0.01)
        assert row["battery_damage_worst_f0_hz"] == pytest.approx(f0[in_band][ratio.argmax()], rel=1e-9)
        # Below 20 Hz the test does not shake the pack: it cannot cover the road's damage there.
        assert not row["battery_test_covers"]
    assert len(cases) == 6


def test_the_command_line_writes_the_same_spectra(tmp_path: pathlib.Path, halfcar_bin: pathlib.Path) -> None:
    config = duty_cycle(tmp_path)
    path = tmp_path / "duty.yaml"
    path.write_text(json.dumps(config))  # JSON is YAML
    out = tmp_path / "out"
    subprocess.run([str(halfcar_bin), "run", "--config", str(path), "--out", str(out), "--quiet"], check=True)
    written = pd.read_csv(out / "battery_fds.csv")
    ours = halfcar.battery_fds(config)
    np.testing.assert_allclose(written.fds, ours.fds, rtol=1e-15)
    np.testing.assert_allclose(written.ers_m_s2, ours.ers_m_s2, rtol=1e-15)
    mean = pd.read_csv(out / "position_mean.csv")
    np.testing.assert_allclose(mean.battery_damage_ratio, ours.attrs["position_mean"].battery_damage_ratio, rtol=1e-15)
    assert (out / "battery_fds.svg").stat().st_size > 1000
