"""The FMU against FMPy, the FMI importer Python users trust: its validation, its co-simulation
and model-exchange drivers (CVode), and its inputs."""

from __future__ import annotations

import io
import os
import pathlib
import zipfile
from contextlib import redirect_stdout

import numpy as np
import pytest

import halfcar

from conftest import ROOT, run_cli

fmpy = pytest.importorskip("fmpy")
from fmpy.validation import validate_fmu  # noqa: E402

CONFIG = ROOT / "configs" / "fmu.yaml"
EXTERNAL = ROOT / "configs" / "fmu-external.yaml"
STEP = 1e-4
OUTPUTS = ["a_seat_m_s2", "y_body_m", "theta_rad", "v_front_unsprung_m_s"]


@pytest.fixture(scope="module")
def fmus(tmp_path_factory: pytest.TempPathFactory) -> dict:
    folder = tmp_path_factory.mktemp("fmu")
    made = {}
    for kind in ["both", "co-simulation", "model-exchange"]:
        path = folder / f"{kind}.fmu"
        halfcar.fmu(CONFIG, path, kind=kind)
        made[kind] = path
    made["external"] = folder / "external.fmu"
    summary = halfcar.fmu(EXTERNAL, made["external"])
    assert summary["external_road"] is True
    return made


@pytest.fixture(scope="module")
def reference() -> halfcar.Simulation:
    """`halfcar.simulate`: the engine of `halfcar run`, every digit of its history."""
    return halfcar.simulate(CONFIG)


def reference_columns(sim: halfcar.Simulation) -> dict:
    names = list(sim.state_names) + list(sim.acceleration_names)
    values = np.hstack([sim.states, sim.accelerations])
    return {name: values[:, i] for i, name in enumerate(names)}


@pytest.mark.parametrize("kind", ["both", "co-simulation", "model-exchange"])
def test_fmpy_finds_nothing_to_report_and_lists_the_variables_with_units(fmus: dict, kind: str) -> None:
    assert validate_fmu(os.fspath(fmus[kind])) == []
    shown = io.StringIO()
    with redirect_stdout(shown):
        fmpy.dump(os.fspath(fmus[kind]))
    text = shown.getvalue()
    for name, unit in [("a_seat_m_s2", "m/s2"), ("front_force_n", "N"), ("theta_rad", "rad")]:
        line = next(line for line in text.splitlines() if line.strip().startswith(name))
        assert unit in line.split(), line
    description = fmpy.read_model_description(os.fspath(fmus[kind]))
    params = {v.name: v for v in description.modelVariables if v.causality == "parameter"}
    assert params["vehicle.battery.position_m"].start == "1.1"
    assert params["vehicle.battery.position_m"].unit == "m"
    assert params["vehicle.front.suspension.damper.linear"].variability == "tunable"
    assert params["model.nonlinear"].type == "Boolean"
    assert description.numberOfContinuousStates == 14
    assert (description.modelExchange is not None) == (kind != "co-simulation")
    assert (description.coSimulation is not None) == (kind != "model-exchange")


def test_the_command_line_and_python_write_the_same_model_description(fmus: dict, halfcar_bin, tmp_path) -> None:
    path = tmp_path / "cli.fmu"
    done = run_cli(halfcar_bin, "fmu", "--config", os.fspath(CONFIG), "--out", os.fspath(path))
    assert done.returncode == 0, done.stderr
    read = lambda p: zipfile.ZipFile(p).read("modelDescription.xml")  # noqa: E731
    assert read(path) == read(fmus["both"])


def test_co_simulation_at_the_solver_step_retraces_the_run(fmus: dict, reference, halfcar_bin, tmp_path) -> None:
    result = fmpy.simulate_fmu(
        os.fspath(fmus["co-simulation"]),
        fmi_type="CoSimulation",
        output_interval=STEP,
        output=OUTPUTS,
    )
    assert len(result) == len(reference.t)
    np.testing.assert_allclose(result["time"], reference.t, rtol=0, atol=1e-9)
    columns = reference_columns(reference)
    for name in OUTPUTS:
        want = columns[name]
        scale = np.max(np.abs(want))
        assert np.max(np.abs(result[name] - want)) <= 1e-12 * scale, name
    # The seat RMS the thesis takes (every RK4 sample counts once) is halfcar run's.
    out = tmp_path / "run"
    done = run_cli(halfcar_bin, "run", "--config", os.fspath(CONFIG), "--out", os.fspath(out), "--quiet")
    assert done.returncode == 0, done.stderr
    import pandas as pd

    results = pd.read_csv(out / "results.csv")
    rms = float(np.sqrt(np.mean(result["a_seat_m_s2"] ** 2)))
    assert rms == pytest.approx(results["seat_acc_rms_m_s2"][0], rel=1e-12)
    # And the history file, to the seven digits it is written with.
    history = pd.read_csv(out / "history.csv")
    for name in OUTPUTS:
        scale = np.max(np.abs(history[name]))
        assert np.max(np.abs(result[name] - history[name])) <= 1e-6 * scale, name


def test_model_exchange_under_cvode_follows_the_run(fmus: dict, reference) -> None:
    result = fmpy.simulate_fmu(
        os.fspath(fmus["model-exchange"]),
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-8,
        output_interval=1e-3,
        output=OUTPUTS,
    )
    # Every tenth RK4 grid point is an output point of the model exchange.
    at = np.rint(result["time"] / STEP).astype(int)
    assert np.all(np.abs(reference.t[at] - result["time"]) < 1e-9)
    columns = reference_columns(reference)
    for name in OUTPUTS:
        want = columns[name][at]
        scale = np.max(np.abs(want))
        assert np.max(np.abs(result[name] - want)) <= 1e-5 * scale, name


def road_input(sim: halfcar.Simulation) -> np.ndarray:
    names = ["u_front_m", "u_rear_m", "u_front_rate_m_s", "u_rear_rate_m_s"]
    signal = np.zeros(len(sim.t), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    signal["time"] = sim.t
    signal["u_front_m"] = sim.road_front
    signal["u_rear_m"] = sim.road_rear
    signal["u_front_rate_m_s"] = sim.road_front_rate
    signal["u_rear_rate_m_s"] = sim.road_rear_rate
    return signal


def ride_external(fmu: pathlib.Path, reference, interval: float, stop: float, kind: str = "CoSimulation"):
    """The external-road FMU fed the built-in road's heights and rates every ``interval``."""
    every = int(round(interval / STEP))
    options = dict(solver="CVode", relative_tolerance=1e-8) if kind == "ModelExchange" else {}
    return fmpy.simulate_fmu(
        os.fspath(fmu),
        fmi_type=kind,
        stop_time=stop,
        output_interval=interval,
        input=road_input(reference)[::every],
        output=["a_seat_m_s2", "y_body_m"],
        **options,
    )


def test_an_external_road_fed_the_humps_rides_as_the_built_in_one(fmus: dict, reference) -> None:
    seat = reference.accelerations[:, reference.acceleration_names.index("a_seat_m_s2")]
    body = reference.states[:, 5]
    travel = lambda window: np.max(np.abs(body[window] - body[0]))  # noqa: E731

    def body_error(result) -> float:
        at = np.rint(result["time"] / STEP).astype(int)
        return float(np.max(np.abs(result["y_body_m"] - body[at]))) / travel(slice(0, at[-1] + 1))

    # FMPy sets each input at each communication point and the FMU holds it over the step: the
    # stages of RK4 within a step see the road at its start. Over the whole ride at 0.1 ms that
    # hold leaves the seat RMS where the built-in road puts it.
    full = ride_external(fmus["external"], reference, STEP, float(reference.t[-1]))
    rms = lambda a: float(np.sqrt(np.mean(a**2)))  # noqa: E731
    assert rms(full["a_seat_m_s2"]) == pytest.approx(rms(seat), rel=1e-5)
    # The hold is a delay of half a sample: its error is first order in the sample interval,
    # halving with it, so the external road converges on the built-in one.
    errors = [body_error(ride_external(fmus["external"], reference, h, 4.0)) for h in (STEP, 2 * STEP, 4 * STEP)]
    assert errors[0] < 1e-3
    for coarse, fine in zip(errors[1:], errors):
        assert coarse / fine == pytest.approx(2.0, rel=0.05), errors
    # Model exchange: FMPy sets the inputs at its communication points (and wherever its CVode
    # driver evaluates the root function), holding them in between: the same kind of hold, so
    # the same order of error as the co-simulation's at that interval.
    me = ride_external(fmus["external"], reference, STEP, 2.0, kind="ModelExchange")
    cs = ride_external(fmus["external"], reference, STEP, 2.0)
    assert body_error(me) <= 2.0 * body_error(cs), (body_error(me), body_error(cs))


def test_a_skyhook_in_the_loop_calms_the_body(fmus: dict) -> None:
    """examples/fmu_skyhook.py: a controller in Python closing the loop through the forces."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("fmu_skyhook", ROOT / "examples" / "fmu_skyhook.py")
    assert spec is not None and spec.loader is not None
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    passive = example.ride(os.fspath(fmus["co-simulation"]), c_sky=0.0, stop_time=6.0)
    skyhook = example.ride(os.fspath(fmus["co-simulation"]), c_sky=4000.0, stop_time=6.0)
    assert skyhook["body_velocity_rms_m_s"] < 0.8 * passive["body_velocity_rms_m_s"]
    assert skyhook["actuator_power_mean_w"] > 0.0
    assert passive["actuator_power_mean_w"] == 0.0


def test_python_refuses_what_the_command_line_refuses(tmp_path: pathlib.Path) -> None:
    with pytest.raises(halfcar.ConfigError, match="one vehicle"):
        halfcar.fmu({"speed_kmh": [30, 60]}, tmp_path / "x.fmu")
    with pytest.raises(halfcar.ConfigError, match="inputs"):
        halfcar.fmu({"road": {"kind": "external", "height_m": 0.1}}, tmp_path / "x.fmu")
    with pytest.raises(ValueError, match="kind"):
        halfcar.fmu({"speed_kmh": 30}, tmp_path / "x.fmu", kind="hybrid")
    assert not (tmp_path / "x.fmu").exists()
    with pytest.raises(halfcar.ConfigError, match="halfcar fmu"):
        halfcar.simulate(EXTERNAL)


def test_parameters_set_through_fmpy_ride_as_the_configuration_with_those_keys(fmus: dict) -> None:
    changed = {
        "vehicle.battery.position_m": 0.5,
        "vehicle.seat.damper.linear": 900.0,
        "model.nonlinear": False,
        "model.seat_offset": "thesis",
    }
    result = fmpy.simulate_fmu(
        os.fspath(fmus["co-simulation"]),
        fmi_type="CoSimulation",
        stop_time=2.0,
        output_interval=STEP,
        start_values=changed,
        output=OUTPUTS,
    )
    config = {
        "vehicle": {"battery": {"position_m": 0.5}, "seat": {"damper": {"linear": 900.0}}},
        "model": {"nonlinear": False, "seat_offset": "thesis"},
        "speed_kmh": 30,
        "road": {"kind": "sine_squared", "height_m": 0.12, "count": 14, "obstacle_length_m": 70, "length_m": 140},
        "solver": {"method": "rk4", "step_s": STEP},
    }
    columns = reference_columns(halfcar.simulate(config))
    n = len(result)
    for name in OUTPUTS:
        want = columns[name][:n]
        assert np.max(np.abs(result[name] - want)) <= 1e-12 * np.max(np.abs(want)), name


def test_a_tunable_damper_changes_the_ride_from_where_it_is_tuned_and_a_fixed_key_does_not(fmus: dict) -> None:
    from fmpy.fmi2 import FMU2Slave

    description = fmpy.read_model_description(os.fspath(fmus["co-simulation"]))
    reference = {v.name: v.valueReference for v in description.modelVariables}
    folder = fmpy.extract(os.fspath(fmus["co-simulation"]))

    def ride(tune_at: float) -> np.ndarray:
        fmu = FMU2Slave(guid=description.guid, unzipDirectory=folder,
                        modelIdentifier="halfcar", instanceName="tuned")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        seat = []
        for k in range(10000):
            if k == int(round(tune_at / STEP)):
                fmu.setReal([reference["vehicle.front.suspension.damper.linear"]], [6000.0])
            seat.append(fmu.getReal([reference["a_seat_m_s2"]])[0])
            fmu.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
        with pytest.raises(Exception):  # a fixed parameter once the ride has begun
            fmu.setReal([reference["vehicle.battery.position_m"]], [0.5])
        fmu.terminate()
        fmu.freeInstance()
        return np.asarray(seat)

    untuned, tuned = ride(tune_at=10.0), ride(tune_at=0.5)
    at = int(round(0.5 / STEP))
    assert np.array_equal(untuned[:at], tuned[:at])
    assert np.max(np.abs(untuned[at + 10 :] - tuned[at + 10 :])) > 1e-3 * np.max(np.abs(untuned))
