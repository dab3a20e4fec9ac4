"""`halfcar.optimize` and `halfcar.evaluate` give the command line's designs, to the last digit."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

import halfcar

from conftest import run_cli

DESIGN = """\
model: {seat_offset: signed, motor_unbalance: true}
road: {kind: sine_squared, height_m: 0.12, count: 4, obstacle_length_m: 20, length_m: 40}
speed_kmh: [30, 60]
weights: {speed_kmh: [3, 1]}
solver: {method: rk4, step_s: 1.0e-4}
design:
  variables:
    vehicle.battery.position_m: {min: -0.4, max: 3.1}
    vehicle.front.motor.isolator.spring.linear: {min: 1.0e4, max: 1.0e5}
  objectives: [seat_acc_rms_m_s2, front_tire_load_rms_ratio]
  constraints: {front_suspension_travel_max_m: {max: 0.108}}
  population: 12
  generations: 3
"""


@pytest.fixture
def design_config(tmp_path):
    path = tmp_path / "design.yaml"
    path.write_text(DESIGN)
    return path


def test_optimize_gives_the_command_lines_design_and_pareto_files(halfcar_bin, design_config, tmp_path):
    out = tmp_path / "out"
    run_cli(halfcar_bin, "optimize", "-q", "--config", str(design_config), "--out", str(out))
    found = halfcar.optimize(design_config, threads=1)
    assert found.method == "nsga2"
    for frame, name in [(found.designs, "design.csv"), (found.pareto, "pareto.csv")]:
        cli = pd.read_csv(out / name)
        pd.testing.assert_frame_equal(frame, cli, check_exact=True, check_dtype=False)
    assert "nsga2" in repr(found)


def test_evaluate_reproduces_the_fronts_objectives_exactly(design_config):
    found = halfcar.optimize(design_config)
    front = found.pareto
    assert len(front) > 0
    keys = ["vehicle.battery.position_m", "vehicle.front.motor.isolator.spring.linear"]
    # Shuffled, with a column evaluate ignores and an index it keeps.
    designs = front[keys].iloc[::-1].copy()
    designs.index = [f"d{i}" for i in range(len(designs))]
    designs["note"] = "ignored"
    values = halfcar.evaluate(design_config, designs)
    assert list(values.index) == list(designs.index)
    assert list(values.columns) == [
        "seat_acc_rms_m_s2",
        "front_tire_load_rms_ratio",
        "front_suspension_travel_max_m",
        "feasible",
        "failed_cases",
    ]
    expected = front.iloc[::-1].reset_index(drop=True)
    for column in values.columns:
        assert list(values[column]) == list(expected[column]), column


def test_evaluate_names_the_missing_variable(design_config):
    with pytest.raises(KeyError, match="vehicle.front.motor.isolator.spring.linear"):
        halfcar.evaluate(design_config, pd.DataFrame({"vehicle.battery.position_m": [1.0]}))


def test_a_configuration_without_a_design_is_refused_with_what_to_add():
    with pytest.raises(halfcar.ConfigError, match="design"):
        halfcar.optimize({"speed_kmh": 30})


def _hypervolume(points, reference):
    inside = sorted(p for p in points if p[0] < reference[0] and p[1] < reference[1])
    area, ceiling = 0.0, reference[1]
    for x, y in inside:
        if y < ceiling:
            area += (reference[0] - x) * (ceiling - y)
            ceiling = y
    return area


def test_the_pymoo_problem_reproduces_and_reaches_the_command_lines_front(halfcar_bin, tmp_path):
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.optimize import minimize

    from halfcar.pymoo import DesignProblem

    config = tmp_path / "battery.yaml"
    config.write_text(
        DESIGN.replace("    vehicle.front.motor.isolator.spring.linear: {min: 1.0e4, max: 1.0e5}\n", "")
        .replace("population: 12", "population: 20")
        .replace("generations: 3", "generations: 10")
    )
    out = tmp_path / "out"
    run_cli(halfcar_bin, "optimize", "-q", "--config", str(config), "--out", str(out))
    cli = pd.read_csv(out / "pareto.csv")
    problem = DesignProblem(config)
    objectives = ["seat_acc_rms_m_s2", "front_tire_load_rms_ratio"]
    # The command line's front, evaluated by the problem: the same numbers to the last digit.
    answer = problem.evaluate(cli[["vehicle.battery.position_m"]].to_numpy(), return_as_dictionary=True)
    assert answer["F"].tolist() == cli[objectives].to_numpy().tolist()
    assert (answer["G"] <= 0).all()
    # pymoo's own NSGA-II on the problem reaches the command line's front.
    result = minimize(problem, NSGA2(pop_size=20), ("n_gen", 10), seed=1, verbose=False)
    ours = cli[objectives].to_numpy().tolist()
    theirs = np.atleast_2d(result.F).tolist()
    reference = [max(p[k] for p in ours + theirs) for k in range(2)]
    assert _hypervolume(theirs, reference) >= 0.97 * _hypervolume(ours, reference)
