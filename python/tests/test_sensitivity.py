"""`halfcar.sensitivity` against SALib, the package engineers use for it: SALib's own analyses of
our samples give our indices; the command line and Python give the same tables; a cluster gives
the local ones."""

from __future__ import annotations

import copy
import json
import pathlib

import distributed
import numpy as np
import pandas as pd
from SALib.analyze import morris as salib_morris
from SALib.analyze import sobol as salib_sobol

import halfcar

from conftest import run_cli

# A duty cycle of two ISO 8608 roads, ridden from their spectra (fast and linear).
DUTY_CYCLE = {
    "model": {"seat_offset": "signed", "motor_unbalance": True},
    "road": [
        {"name": "rural", "kind": "iso8608", "class": "C", "length_m": 300},
        {"name": "highway", "kind": "iso8608", "class": "B", "length_m": 500},
    ],
    "speed_kmh": [60, 100],
    "zip": [["road", "speed_kmh"]],
    "weights": {"road": [0.6, 0.4]},
    "solver": {"method": "spectral"},
    "metrics": {"iso2631": True},
}

FACTORS = {
    "vehicle.battery.position_m": {"min": 0.0, "max": 2.7},
    "vehicle.chassis.mass_kg": {"distribution": "normal", "mean": 725, "sd": 25},
    "vehicle.front.suspension.damper.linear": {"min": 2800, "max": 4400},
    "vehicle.seat.spring.linear": {"distribution": "lognormal", "mu": float(np.log(19000)), "sigma": 0.08},
}

OUTPUTS = ["seat_acc_wk_rms_m_s2", "front_tire_load_rms_ratio"]


def study(**sensitivity: object) -> dict:
    config = copy.deepcopy(DUTY_CYCLE)
    config["sensitivity"] = {"factors": copy.deepcopy(FACTORS), "outputs": OUTPUTS, **sensitivity}
    return config


def problem(keys: list) -> dict:
    # SALib reads only the number of factors from the problem; the bounds are those of the unit
    # hypercube our samples were drawn in.
    return {"num_vars": len(keys), "names": keys, "bounds": [[0.0, 1.0]] * len(keys)}


def test_salibs_sobol_analysis_of_our_samples_gives_our_indices():
    found = halfcar.sensitivity(study(method="sobol", samples=256, second_order=True, bootstrap=10))
    keys = list(FACTORS)
    assert len(found.samples) == 256 * (2 * len(keys) + 2)
    assert list(found.samples.columns[: len(keys) + len(OUTPUTS)]) == keys + OUTPUTS
    for output in OUTPUTS:
        theirs = salib_sobol.analyze(
            problem(keys), found.samples[output].to_numpy(), calc_second_order=True, num_resamples=10, seed=1
        )
        ours = found.indices[found.indices["output"] == output]
        assert list(ours["factor"]) == keys
        np.testing.assert_allclose(ours["S1"], theirs["S1"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(ours["ST"], theirs["ST"], rtol=0, atol=1e-12)
        pairs = found.second_order[found.second_order["output"] == output]
        for _, row in pairs.iterrows():
            j, k = keys.index(row["factor_1"]), keys.index(row["factor_2"])
            assert abs(row["S2"] - theirs["S2"][j, k]) <= 1e-12
        # The intervals are bootstrap estimates from other random resamples: alike in size only.
        assert np.all(ours["ST_conf"] > 0)
        # The battery's position decides both outputs on this duty cycle.
        assert ours.set_index("factor")["ST"].idxmax() == "vehicle.battery.position_m"


def test_the_first_order_indices_sum_to_at_most_one_within_their_interval():
    # Σ S1 ≤ 1 holds for the true indices; an estimate exceeds it only by its sampling error,
    # which the bootstrap intervals bound (2σ of the sum: the intervals are 1.96σ each).
    found = halfcar.sensitivity(study(method="sobol", samples=1024, bootstrap=50))
    for output in OUTPUTS:
        ours = found.indices[found.indices["output"] == output]
        spread = np.sqrt(np.sum((ours["S1_conf"] / 1.96) ** 2))
        assert ours["S1"].sum() <= 1.0 + 2.0 * spread, (output, ours["S1"].sum(), spread)
        assert np.all(ours["ST"] >= -1e-12)


def test_salibs_morris_analysis_of_our_trajectories_gives_our_measures():
    factors = {k: v for k, v in FACTORS.items() if "distribution" not in v}
    config = study(method="morris", trajectories=12, levels=6, bootstrap=10)
    config["sensitivity"]["factors"] = factors
    found = halfcar.sensitivity(config)
    keys = list(factors)
    x = found.samples[keys].to_numpy()
    for output in OUTPUTS:
        theirs = salib_morris.analyze(
            problem(keys), x, found.samples[output].to_numpy(), num_levels=6, num_resamples=10, seed=1
        )
        ours = found.indices[found.indices["output"] == output]
        for ours_column, their_key in [("mu", "mu"), ("mu_star", "mu_star"), ("sigma", "sigma")]:
            np.testing.assert_allclose(ours[ours_column], np.asarray(theirs[their_key]), rtol=1e-12, atol=1e-15)


def test_a_monte_carlo_spread_is_numpys_of_the_samples():
    config = study(method="monte_carlo", samples=300)
    config["design"] = {
        "variables": {"vehicle.seat.damper.linear": {"min": 400, "max": 800}},
        "objectives": ["seat_acc_wk_rms_m_s2"],
        "constraints": {"seat_acc_wk_rms_m_s2": {"max": 0.5}},
    }
    found = halfcar.sensitivity(config)
    table = found.uncertainty.set_index("output")
    for output in OUTPUTS:
        values = found.samples[output].to_numpy()
        row = table.loc[output]
        np.testing.assert_allclose(row["mean"], np.mean(values), rtol=1e-14)
        np.testing.assert_allclose(row["sd"], np.std(values, ddof=1), rtol=1e-12)
        for p in (5, 50, 95):
            np.testing.assert_allclose(row[f"p{p}"], np.percentile(values, p), rtol=1e-14)
    worst = found.samples["seat_acc_wk_rms_m_s2_worst"].to_numpy()
    assert table.loc["seat_acc_wk_rms_m_s2_worst", "breaks_fraction"] == np.mean(worst > 0.5)
    # The normal chassis mass is drawn as its distribution: mean and spread as configured.
    mass = found.samples["vehicle.chassis.mass_kg"]
    assert abs(mass.mean() - 725) < 2 and abs(mass.std() - 25) < 2


def test_the_command_line_writes_the_tables_python_returns(halfcar_bin: pathlib.Path, tmp_path: pathlib.Path):
    config = study(method="sobol", samples=64, bootstrap=10)
    path = tmp_path / "sensitivity.yaml"
    # JSON is YAML: the command line reads it as the configuration it is.
    path.write_text(json.dumps(config))
    done = run_cli(halfcar_bin, "sensitivity", "-q", "--config", str(path), "--out", str(tmp_path / "out"))
    assert done.returncode == 0, done.stderr
    found = halfcar.sensitivity(path)
    pd.testing.assert_frame_equal(pd.read_csv(tmp_path / "out" / "sensitivity.csv"), found.indices, check_exact=True)
    written = pd.read_csv(tmp_path / "out" / "samples.csv")
    pd.testing.assert_frame_equal(written, found.samples, check_exact=True, check_dtype=False)
    figure = found.plot()
    assert len(figure.axes) == len(OUTPUTS)


def test_a_study_on_a_cluster_gives_the_local_tables():
    config = study(method="sobol", samples=32, bootstrap=5)
    local = halfcar.sensitivity(config)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            remote = halfcar.sensitivity(config, client)
    pd.testing.assert_frame_equal(remote.samples, local.samples, check_exact=True)
    pd.testing.assert_frame_equal(remote.indices, local.indices, check_exact=True)
