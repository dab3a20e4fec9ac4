"""Figures a reader of a battery-position study expects (optional extra ``halfcar[plot]``).

Each function returns a :class:`matplotlib.figure.Figure`; nothing is shown or saved.
"""

from __future__ import annotations

from typing import Any, List, Optional

import numpy as np
import pandas as pd

from ._api import COLUMNS, RMS, Results, Simulation

POSITION: str = COLUMNS["keys"]["position"]
SPEED: str = COLUMNS["keys"]["speed"]


def _figure(panels: int, width: float = 6.4, height: float = 4.0) -> Any:
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height * panels), layout="constrained")
    axes = fig.subplots(panels, 1, squeeze=False)[:, 0]
    return fig, list(axes)


def _swept(frame: pd.DataFrame, results: Results) -> List[str]:
    """The swept keys: the columns before ``status``."""
    columns = list(results.cases.columns)
    return columns[: columns.index("status")]


def _groups(frame: pd.DataFrame, keys: List[str]) -> List[Any]:
    if not keys:
        return [("", frame)]
    return list(frame.groupby(keys if len(keys) > 1 else keys[0], sort=False))


def _label(keys: List[str], values: Any) -> str:
    if not keys:
        return ""
    values = values if isinstance(values, tuple) else (values,)
    return ", ".join(f"{k} = {v}" for k, v in zip(keys, values))


def rms_vs_position(results: Results) -> Any:
    """Seat-acceleration RMS against battery position: one curve per speed, one panel per
    combination of the other swept keys (per road, say)."""
    cases = results.cases
    swept = _swept(cases, results)
    if POSITION not in swept:
        raise ValueError("rms_vs_position needs a sweep over vehicle.battery.position_m")
    curve_key = [SPEED] if SPEED in swept else []
    panel_keys = [k for k in swept if k not in (POSITION, SPEED)]
    panels = _groups(cases, panel_keys)
    fig, axes = _figure(len(panels))
    for ax, (panel, frame) in zip(axes, panels):
        for curve, data in _groups(frame, curve_key):
            data = data.sort_values(POSITION)
            label = f"{curve:g} km/h" if curve_key else None
            ax.plot(data[POSITION], data[RMS], marker="o", markersize=3, label=label)
        ax.set_xlabel("battery position from rear axle, l_Bat (m)")
        ax.set_ylabel("seat acceleration RMS (m/s²)")
        ax.set_title(_label(panel_keys, panel) or "seat acceleration RMS")
        ax.grid(True, alpha=0.3)
        if curve_key:
            ax.legend(title="speed", fontsize="small", ncol=2)
    return fig


def optimum(results: Results) -> Any:
    """The best battery position: against speed when the speed is swept, or, for a sinusoidal road
    swept over wavelength, against wavelength with one curve per amplitude (a panel per speed)."""
    if results.optimum is None:
        raise ValueError("optimum needs a sweep over vehicle.battery.position_m")
    best = results.optimum
    keys = list(best.columns[: list(best.columns).index("battery_opt_m")])
    if "road.wavelength_m" in keys:
        x_key = "road.wavelength_m"
        curve_keys = [k for k in ["road.amplitude_m"] if k in keys]
        xlabel = "road wavelength λ (m)"
    elif SPEED in keys:
        x_key = SPEED
        curve_keys = []
        xlabel = "speed (km/h)"
    else:
        raise ValueError("optimum needs a sweep over speed_kmh or road.wavelength_m")
    panel_keys = [k for k in keys if k != x_key and k not in curve_keys]
    panels = _groups(best, panel_keys)
    fig, axes = _figure(len(panels))
    for ax, (panel, frame) in zip(axes, panels):
        for curve, data in _groups(frame, curve_keys):
            data = data.sort_values(x_key)
            label = _label(curve_keys, curve) or None
            ax.plot(data[x_key], data["battery_opt_m"], marker="o", label=label)
        if x_key == "road.wavelength_m":
            ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("best battery position, l_Bat (m)")
        ax.set_title(_label(panel_keys, panel) or "best battery position")
        ax.grid(True, alpha=0.3)
        if curve_keys:
            ax.legend(fontsize="small")
    return fig


def history(sim: Simulation, channels: Optional[List[str]] = None) -> Any:
    """Time histories: seat acceleration, body heave and pitch, axles, motors, road inputs."""
    frame = sim.to_pandas()
    t = frame["t_s"].to_numpy()
    panels = [
        ("seat acceleration (m/s²)", ["a_seat_m_s2"]),
        ("body heave and seat (m)", ["y_body_m", "y_seat_m"]),
        ("body pitch (rad)", ["theta_rad"]),
        ("unsprung masses (m)", ["y_front_unsprung_m", "y_rear_unsprung_m"]),
        ("in-wheel motors (m)", ["y_front_motor_m", "y_rear_motor_m"]),
        ("road input (m)", ["u_front_m", "u_rear_m"]),
    ]
    if channels is not None:
        panels = [(name, cols) for name, cols in panels if any(c in channels for c in cols)]
    fig, axes = _figure(len(panels), height=2.0)
    for ax, (ylabel, cols) in zip(axes, panels):
        for col in cols:
            ax.plot(t, np.asarray(frame[col]), linewidth=0.8, label=col)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if len(cols) > 1:
            ax.legend(fontsize="small")
    axes[-1].set_xlabel("time (s)")
    return fig


def sensitivity_bars(study: Any, output: Optional[str] = None) -> Any:
    """A :class:`halfcar.Sensitivity`'s bars: per output, each factor's S1 and ST (Morris: μ* and
    σ) with their confidence intervals, the factors ranked, as ``sensitivity.svg`` draws them."""
    indices = study.indices
    outputs = [output] if output is not None else list(dict.fromkeys(indices["output"]))
    morris = study.method == "morris"
    first, second = ("mu_star", "sigma") if morris else ("S1", "ST")
    fig, axes = _figure(len(outputs), height=0.45 * indices["factor"].nunique() + 1.2)
    for ax, name in zip(axes, outputs):
        rows = indices[indices["output"] == name].sort_values(first if morris else second)
        y = np.arange(len(rows))
        ax.barh(y + 0.2, rows[first], height=0.38, xerr=rows[f"{first}_conf"], label=first)
        second_err = None if morris else rows[f"{second}_conf"]
        ax.barh(y - 0.2, rows[second], height=0.38, xerr=second_err, label=second)
        ax.set_yticks(y, rows["factor"])
        ax.set_title(name)
        ax.set_xlabel("effect per unit range" if morris else "share of the output's variance")
        ax.grid(True, axis="x", alpha=0.3)
        ax.legend(fontsize="small")
    return fig


def uncertainty_histograms(study: Any, output: Optional[str] = None) -> Any:
    """A Monte Carlo :class:`halfcar.Sensitivity`'s histograms of each output, with its 5th,
    50th and 95th percentiles."""
    table = study.uncertainty
    outputs = [output] if output is not None else [o for o in table["output"] if o in study.samples]
    fig, axes = _figure(len(outputs), height=3.0)
    for ax, name in zip(axes, outputs):
        values = study.samples[name].dropna()
        ax.hist(values, bins=int(np.clip(np.sqrt(len(values)), 10, 40)))
        row = table[table["output"] == name].iloc[0]
        for p in ("p5", "p50", "p95"):
            ax.axvline(row[p], color="C3")
        ax.set_xlabel(name)
        ax.set_ylabel("samples")
        ax.grid(True, alpha=0.3)
    return fig
