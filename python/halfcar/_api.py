"""The public calls: run a sweep, simulate one case, solve an equilibrium."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Union

import numpy as np
import pandas as pd

from . import _halfcar
from ._load import Config, load

Progress = Callable[[int, int], object]

# The column names come from the Rust tables, so that they are typed once.
COLUMNS: Dict[str, Any] = _halfcar.column_names()
RMS: str = COLUMNS["metrics"][0]


@dataclass
class Failure:
    """A case that failed numerically: its index in sweep order, status and reason."""

    case: int
    status: str
    reason: str


@dataclass
class Results:
    """What :func:`run` returns.

    ``cases`` has exactly the columns of ``results.csv``, one row per case in sweep order;
    ``optimum`` those of ``optimum.csv`` (``None`` unless the battery position is swept);
    ``position_mean`` those of ``position_mean.csv`` (``None`` unless position and speed are swept).
    """

    cases: pd.DataFrame
    optimum: Optional[pd.DataFrame]
    position_mean: Optional[pd.DataFrame]
    config: Dict[str, Any]
    failures: List[Failure] = field(default_factory=list)
    wall_time_s: float = 0.0
    swept_keys: List[str] = field(default_factory=list)

    def to_xarray(self) -> Any:
        """``cases`` as an ``xarray.Dataset``: one dimension per swept key (in sweep order, with
        the swept values as coordinates), one variable per column of ``results.csv``. Needs the
        optional ``xarray`` extra (``pip install .[xarray]``)."""
        import xarray as xr

        if not self.swept_keys:
            return xr.Dataset({name: ((), values.iloc[0]) for name, values in self.cases.items()})
        return xr.Dataset.from_dataframe(self.cases.set_index(self.swept_keys))

    def __repr__(self) -> str:
        parts = [f"{len(self.cases)} cases", f"{len(self.failures)} failed"]
        if self.optimum is not None:
            parts.append(f"{len(self.optimum)} optima")
        return f"Results({', '.join(parts)}, {self.wall_time_s:.2f} s)"


def _frame(columns: Dict[str, Any]) -> pd.DataFrame:
    return pd.DataFrame({name: values for name, values in columns.items()})


def _results(
    study: _halfcar.Study,
    columns: Dict[str, Any],
    failures: List[Failure],
    started: float,
    threads: Optional[int] = None,
) -> Results:
    cases = _frame(columns)
    # The column the optima minimise: `output.objective` (the seat RMS by default).
    rms = np.ascontiguousarray(cases[study.objective], dtype=float)
    reduced = study.reductions(rms, threads)
    return Results(
        cases=cases,
        optimum=None if reduced["optimum"] is None else _frame(reduced["optimum"]),
        position_mean=None if reduced["position_mean"] is None else _frame(reduced["position_mean"]),
        config=json.loads(study.resolved_json()),
        failures=failures,
        wall_time_s=time.perf_counter() - started,
        swept_keys=list(study.axis_keys),
    )


def run(
    config: Config,
    *,
    threads: Optional[int] = None,
    progress: Optional[Progress] = None,
    client: Any = None,
) -> Results:
    """Runs every case of ``config`` (a path, a YAML string or a dict; the command line's semantics).

    ``threads`` sizes the worker pool (all cores by default; results do not depend on it).
    ``progress(done, total)`` is called as cases finish. With ``client`` (a
    ``dask.distributed.Client``) the sweep is split into chunks run on the cluster's workers; the
    result is identical to a local run. The GIL is released while cases run, and Ctrl-C stops the
    sweep with ``KeyboardInterrupt``.

    Writes no file (``halfcar run`` writes ``results.csv``, ``optimum.csv``, the figures …): the
    tables are in the returned :class:`Results`; ``output`` settings other than
    ``refine_optimum`` are ignored.
    """
    started = time.perf_counter()
    study = load(config)
    if client is not None:
        from ._dask import run_on_cluster

        columns, raw_failures = run_on_cluster(client, config, study, progress)
    else:
        columns, raw_failures = study.run(threads=threads, progress=progress)
    failures = [Failure(case, status, reason) for case, status, reason in raw_failures]
    return _results(study, columns, failures, started, threads)


@dataclass
class Simulation:
    """One simulated case with its time history, at every output point of the integrator (each
    RK4 step, or each accepted Dormand–Prince step).

    ``states`` columns are the 7 coordinates (m, rad) then their 7 velocities, in the order
    ``state_names`` gives; ``accelerations`` the 7 accelerations (m/s², rad/s²);
    ``battery_acceleration`` the body's vertical acceleration at the battery's centre of gravity
    (m/s²). For a controlled suspension, ``control`` holds each axle's damper coefficient
    (N·s/m, semi-active) or actuator force (N, active), front then rear, as ``control_names``
    names them (the columns ``history.csv`` adds); empty for the passive car.
    """

    t: np.ndarray
    states: np.ndarray
    accelerations: np.ndarray
    road_front: np.ndarray
    road_rear: np.ndarray
    road_front_rate: np.ndarray
    road_rear_rate: np.ndarray
    battery_acceleration: np.ndarray
    state_names: List[str]
    acceleration_names: List[str]
    metrics: Dict[str, float]
    control: np.ndarray = field(default_factory=lambda: np.empty((0, 0)))
    control_names: List[str] = field(default_factory=list)

    @property
    def seat_acceleration(self) -> np.ndarray:
        """The seat's vertical acceleration ``ÿ_S``, m/s²."""
        return self.accelerations[:, self.acceleration_names.index("a_seat_m_s2")]

    @property
    def seat_acc_rms_m_s2(self) -> float:
        """The ride-comfort figure: RMS of the seat acceleration, m/s²."""
        return self.metrics[RMS]

    def to_pandas(self) -> pd.DataFrame:
        """The history with the columns of ``history.csv``."""
        data: Dict[str, Any] = {"t_s": self.t}
        for j, name in enumerate(self.state_names):
            data[name] = self.states[:, j]
        for j, name in enumerate(self.acceleration_names):
            data[name] = self.accelerations[:, j]
        road = (self.road_front, self.road_rear, self.road_front_rate, self.road_rear_rate)
        for name, values in zip(COLUMNS["history_road"], road):
            data[name] = values
        data[COLUMNS["history_battery"]] = self.battery_acceleration
        for j, name in enumerate(self.control_names):
            data[name] = self.control[:, j]
        return pd.DataFrame(data)


def simulate(config: Config) -> Simulation:
    """Simulates the single case of ``config`` and returns its time history (in memory: no
    ``history.csv`` is written; :meth:`Simulation.to_pandas` gives its columns): every output
    point, or one at most every ``output.history_every_s`` seconds and the last, as the command
    line's files."""
    raw = load(config).simulate()
    road = raw["road"]
    return Simulation(
        t=raw["t"],
        states=raw["states"],
        accelerations=raw["accelerations"],
        road_front=road[:, 0],
        road_rear=road[:, 1],
        road_front_rate=road[:, 2],
        road_rear_rate=road[:, 3],
        battery_acceleration=raw["battery_acceleration"],
        state_names=list(raw["state_names"]),
        acceleration_names=list(raw["acceleration_names"]),
        metrics=dict(raw["metrics"]),
        control=raw.get("control", np.empty((len(raw["t"]), 0))),
        control_names=list(raw.get("control_names", [])),
    )


def equilibrium(config: Config) -> Union[Dict[str, Any], pd.DataFrame]:
    """The static equilibrium of ``config``: for a single case a dict with the keys of
    ``halfcar equilibrium --json``; for a sweep, as :func:`modes` treats one, a DataFrame with the
    columns of ``equilibrium.csv`` (one row per distinct vehicle: the swept ``vehicle.`` and
    ``model.`` keys, ``status``, the coordinates and body properties). Writes no file."""
    study = load(config)
    if study.case_count == 1:
        return dict(study.equilibrium().items())
    return _frame(study.equilibria())


_CONTROL_MATRICES = ("a", "b", "c", "d", "q", "r", "n", "p", "k")


def control(config: Config) -> Union[Dict[str, Any], List[Dict[str, Any]]]:
    """The LQR design of ``config`` (``control.law: lqr``), as ``halfcar control --json`` gives
    it: ``A``, ``B``, ``C``, ``D`` of the model linearised at its static equilibrium (states in
    the order of ``history.csv``), ``Q``, ``R``, ``N`` exactly as they enter the Riccati equation,
    its solution ``P`` and the gain ``K`` as numpy arrays under the keys ``"a"`` … ``"k"``;
    ``"poles"`` the closed-loop poles (complex), ``"states"``, ``"inputs"`` and ``"outputs"``
    the names of the rows and columns. One dict for a single vehicle; a list with one per
    distinct vehicle and cost of a sweep, each with its swept keys under ``"case"``. Writes no
    file."""
    designs = json.loads(load(config).control_json())
    for design in designs:
        for key in _CONTROL_MATRICES:
            design[key] = np.array(design[key], dtype=float)
        design["poles"] = np.array([complex(p["re"], p["im"]) for p in design["poles"]])
    if len(designs) == 1:
        single: Dict[str, Any] = designs[0]
        return single
    return list(designs)


def road_profile(config: Config) -> "tuple[np.ndarray, np.ndarray]":
    """The road of the single case of ``config`` under the front tyre: distance ``x`` (m) and
    height ``u`` (m), sampled every centimetre (finer for finer roads)."""
    x, u = load(config).road_profile()
    return x, u


def road(config: Config) -> Union[Dict[str, Any], List[Dict[str, Any]]]:
    """The road of ``config`` described, with the keys of ``halfcar road --json``: ``kind``,
    ``length_m``, ``rms_height_m``, ``iri_m_km`` (ASTM E1926), ``iso8608_class`` and
    ``psd_gd0_m3`` (the displacement PSD at 0.1 cycles/m of the fitted ISO 8608 line). One dict
    for a single road; where roads are swept (a road list, or swept keys under ``road.``), a
    list with one dict per road, each also holding its swept road keys. Writes no file."""
    described: Union[Dict[str, Any], List[Dict[str, Any]]] = json.loads(load(config).road_json())
    return described


def modes(config: Config) -> pd.DataFrame:
    """Natural frequency (Hz), damping ratio and dominant coordinate of every mode of every distinct
    vehicle of ``config`` (the road and speed change no mode), linearised at its static
    equilibrium: the columns of ``modes.csv`` (none is written)."""
    return _frame(load(config).modes())


def frf(config: Config) -> pd.DataFrame:
    """The frequency response of every case of ``config``, linearised at its static equilibrium:
    exactly the columns of ``frf.csv`` (the swept keys, ``frequency_hz``, then each output's
    ``_gain`` per metre of road and ``_phase_deg``), at the frequencies of the ``frf:`` settings.

    Writes no file (``halfcar frf`` does). A case without a static equilibrium has no rows; it is
    listed in ``DataFrame.attrs["failures"]`` and named in a warning.
    """
    columns, failed = load(config).frf()
    frame = _frame(columns)
    failures = [Failure(case, status, reason) for case, status, reason in failed]
    frame.attrs["failures"] = failures
    if failures:
        import warnings

        names = ", ".join(f"case {f.case} ({f.status})" for f in failures)
        warnings.warn(f"no frequency response for {names}", RuntimeWarning, stacklevel=2)
    return frame


def battery_fds(config: Config, threads: Optional[int] = None) -> pd.DataFrame:
    """The battery's fatigue damage spectrum and extreme response spectrum of every case of
    ``config`` (which asks for ``metrics.battery_fds``): exactly the columns of
    ``battery_fds.csv`` (the swept keys, ``f0_hz``, ``fds``, ``ers_m_s2``), one row per case and
    natural frequency. ``DataFrame.attrs["position_mean"]`` holds ``position_mean.csv`` with the
    duty cycle's damage against the test (``None`` where the sweep has no such table) and
    ``attrs["failures"]`` the failed cases. Writes no file; Ctrl-C raises KeyboardInterrupt."""
    columns, mean, failed = load(config).battery_fds(threads)
    frame = _frame(columns)
    frame.attrs["position_mean"] = None if mean is None else _frame(mean)
    frame.attrs["failures"] = [Failure(case, status, reason) for case, status, reason in failed]
    return frame


def fatigue_spectrum(
    *,
    t: Optional[Any] = None,
    acceleration: Optional[Any] = None,
    frequency_hz: Optional[Any] = None,
    psd_m2_s4_hz: Optional[Any] = None,
    duration_s: Optional[float] = None,
    f_min_hz: float = 1.0,
    f_max_hz: float = 100.0,
    points: int = 100,
    q: float = 10.0,
    b: float = 8.0,
    k: float = 1.0,
    c: float = 1.0,
) -> pd.DataFrame:
    """The fatigue damage spectrum and extreme response spectrum (Lalanne) of any vertical
    acceleration, by the engine ``metrics.battery_fds`` uses: of a history (``t`` in s and
    ``acceleration`` in m/s², linear between samples: rainflow and Miner), or of a Gaussian
    acceleration given by its one-sided PSD (``frequency_hz`` and ``psd_m2_s4_hz`` in
    (m/s²)²/Hz, straight in log-log between the points, lasting ``duration_s``: the narrow-band
    formula). Returns ``f0_hz``, ``fds``, ``ers_m_s2``; ``attrs["duration_s"]`` the duration."""
    settings = (float(f_min_hz), float(f_max_hz), int(points), float(q), float(b), float(k), float(c))
    as_array = lambda x: np.ascontiguousarray(np.asarray(x, dtype=np.float64).ravel())  # noqa: E731
    if t is not None and acceleration is not None and frequency_hz is None and psd_m2_s4_hz is None:
        f0, fds, ers, duration = _halfcar.fatigue_of_history(
            as_array(t), as_array(acceleration), settings
        )
    elif frequency_hz is not None and psd_m2_s4_hz is not None and t is None and acceleration is None:
        if duration_s is None:
            raise ValueError("a PSD needs its duration: duration_s")
        f0, fds, ers, duration = _halfcar.fatigue_of_psd(
            as_array(frequency_hz), as_array(psd_m2_s4_hz), float(duration_s), settings
        )
    else:
        raise ValueError(
            "give either t and acceleration (a history) or frequency_hz, psd_m2_s4_hz and duration_s (a PSD)"
        )
    frame = pd.DataFrame({"f0_hz": f0, "fds": fds, "ers_m_s2": ers})
    frame.attrs["duration_s"] = duration
    return frame
