"""Sensitivity and uncertainty: ``halfcar sensitivity`` from Python, its samples riding here or
on a Dask cluster, its tables as DataFrames."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional

import pandas as pd

from . import _halfcar
from ._load import Config, load


@dataclass
class Sensitivity:
    """The outcome of :func:`sensitivity`: the command line's ``samples.csv`` and
    ``sensitivity.csv``, ``sensitivity_s2.csv`` or ``uncertainty.csv``."""

    #: ``sobol``, ``morris`` or ``monte_carlo``.
    method: str
    #: Every sample: a column per factor key, per output and constrained column, then
    #: ``feasible``, ``failed_cases`` and ``generation`` — in the layout SALib's ``analyze`` reads.
    samples: pd.DataFrame
    #: Per output and factor: ``S1, S1_conf, ST, ST_conf`` (Sobol) or
    #: ``mu, mu_star, mu_star_conf, sigma`` (Morris); ``None`` for Monte Carlo.
    indices: Optional[pd.DataFrame]
    #: Per output and pair of factors: ``S2, S2_conf``; ``None`` unless ``second_order``.
    second_order: Optional[pd.DataFrame]
    #: Per output (and constrained column): ``mean, sd, p5, p50, p95`` and the fraction of
    #: samples breaking each ``design.constraints``; ``None`` unless Monte Carlo.
    uncertainty: Optional[pd.DataFrame]
    #: Samples of which a case failed (their indices are left empty).
    failed_samples: int

    def __repr__(self) -> str:
        return f"<halfcar.Sensitivity by {self.method}: {len(self.samples)} samples>"

    def plot(self, output: Optional[str] = None) -> Any:
        """Bars of each factor's first- and total-order index (Morris: μ* and σ) with their
        intervals, ranked, one panel per output (or only ``output``); a Monte Carlo study's
        histograms instead. Returns a :class:`matplotlib.figure.Figure` (extra ``halfcar[plot]``)."""
        from .plot import sensitivity_bars, uncertainty_histograms

        if self.indices is None:
            return uncertainty_histograms(self, output)
        return sensitivity_bars(self, output)


def _frame(tables: dict, name: str) -> Optional[pd.DataFrame]:
    return pd.DataFrame(tables[name]) if name in tables else None


def sensitivity(config: Config, client: Any = None, *, threads: Optional[int] = None) -> Sensitivity:
    """Runs the configuration's ``sensitivity:`` study exactly as ``halfcar sensitivity`` does
    (the same samples, the same numbers, for any ``threads``); writes no file. With ``client`` (a
    ``dask.distributed.Client``) the samples ride on the cluster's workers, with the same result.
    Ctrl-C stops the study with ``KeyboardInterrupt``."""
    study = load(config)
    rows = None
    if client is not None:
        from ._dask import sensitivity_rows_on_cluster

        rows = sensitivity_rows_on_cluster(client, config, _halfcar.sensitivity_samples(study))
    tables = _halfcar.sensitivity_tables(study, rows, threads)
    return Sensitivity(
        method=tables["method"],
        samples=pd.DataFrame(tables["samples"]),
        indices=_frame(tables, "sensitivity"),
        second_order=_frame(tables, "second_order"),
        uncertainty=_frame(tables, "uncertainty"),
        failed_samples=int(tables["failed_samples"]),
    )
