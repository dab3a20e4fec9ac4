"""A sweep on a Dask cluster gives exactly the local result."""

from __future__ import annotations

import pandas as pd
import pytest

import halfcar

distributed = pytest.importorskip("distributed")

SWEEP = {
    "road": {"kind": "sine", "amplitude_m": [0.01, 0.1], "wavelength_m": [0.2, 5], "length_m": 10},
    "speed_kmh": [30, 96],
    "vehicle": {"battery": {"position_m": {"from": -0.4, "to": 3.1, "step": 0.5}}},
    "model": {"motor_unbalance": False},
}


def test_a_local_cluster_of_two_worker_processes_gives_the_local_dataframe():
    local = halfcar.run(SWEEP)
    # some rows fail (RK4 diverges on the harshest case): they must travel identically too
    assert (local.cases["status"] != "ok").any()
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            seen = []
            remote = halfcar.run(SWEEP, client=client, progress=lambda d, t: seen.append((d, t)))
    pd.testing.assert_frame_equal(remote.cases, local.cases, check_exact=True)
    pd.testing.assert_frame_equal(remote.optimum, local.optimum, check_exact=True)
    assert [(f.case, f.status) for f in remote.failures] == [(f.case, f.status) for f in local.failures]
    assert seen[-1] == (len(local.cases), len(local.cases))


def test_a_design_search_on_a_cluster_gives_the_local_designs():
    config = {
        "road": {"kind": "sine_squared", "count": 2, "obstacle_length_m": 10, "length_m": 20},
        "speed_kmh": [30, 60],
        "design": {
            "variables": {
                "vehicle.battery.position_m": {"min": -0.4, "max": 3.1},
                "vehicle.rear.motor.isolator.spring.linear": {"min": 1.0e4, "max": 1.0e5},
            },
            "objectives": ["seat_acc_rms_m_s2", "rear_tire_load_rms_ratio"],
            "population": 8,
            "generations": 2,
        },
    }
    local = halfcar.optimize(config)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            remote = halfcar.optimize(config, client)
    pd.testing.assert_frame_equal(remote.designs, local.designs, check_exact=True)
    pd.testing.assert_frame_equal(remote.pareto, local.pareto, check_exact=True)


def test_controlled_cases_on_a_cluster_give_the_local_dataframe():
    config = {
        "road": {"kind": "iso8608", "class": "C", "length_m": 60},
        "speed_kmh": 60,
        "vehicle": {"battery": {"position_m": [0.2, 0.9, 1.6, 2.3]}},
        "control": {
            "law": ["passive", "sh_add", "active_skyhook", "lqr"],
            "lqr": {"weights": {"seat_acc": 1, "suspension_travel": 1.0e4}},
        },
    }
    local = halfcar.run(config)
    assert (local.cases["status"] == "ok").all()
    assert local.cases["front_damper_power_mean_w"].gt(0).all()
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            remote = halfcar.run(config, client=client)
    pd.testing.assert_frame_equal(remote.cases, local.cases, check_exact=True)
    pd.testing.assert_frame_equal(remote.optimum, local.optimum, check_exact=True)
