"""Design studies: ``halfcar optimize`` from Python, and the objectives of designs another
optimiser chooses (pymoo, optuna, SciPy), so that it can drive halfcar."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional

import pandas as pd

from . import _halfcar
from ._load import Config, load


@dataclass
class Design:
    """The outcome of :func:`optimize`: the command line's ``design.csv`` and ``pareto.csv``."""

    #: Every evaluated design: a column per variable key, per objective and constrained column,
    #: then ``feasible``, ``failed_cases`` and ``generation``.
    designs: pd.DataFrame
    #: The feasible non-dominated designs (for one objective, the single optimum).
    pareto: pd.DataFrame
    #: The search that ran: ``brent``, ``nelder-mead`` or ``nsga2``.
    method: str

    def __repr__(self) -> str:
        return (
            f"<halfcar.Design by {self.method}: {len(self.designs)} designs evaluated, "
            f"{len(self.pareto)} in the result>"
        )


def optimize(config: Config, client: Any = None, *, threads: Optional[int] = None) -> Design:
    """Searches the configuration's ``design:`` over its sweep as a duty cycle, exactly as
    ``halfcar optimize`` does (the same designs, the same result, for any ``threads``); writes no
    file. With ``client`` (a ``dask.distributed.Client``) each step's new designs ride on the
    cluster's workers, with the same result. Ctrl-C stops the search with ``KeyboardInterrupt``."""
    study = load(config)
    batch = None
    if client is not None:
        from ._dask import design_rows_on_cluster

        batch = design_rows_on_cluster(client, config)
    designs, pareto, method = _halfcar.design_optimize(study, threads, batch)
    return Design(designs=pd.DataFrame(designs), pareto=pd.DataFrame(pareto), method=method)


def evaluate(config: Config, designs: pd.DataFrame, *, threads: Optional[int] = None) -> pd.DataFrame:
    """The objective and constraint columns of ``designs`` (a DataFrame with a column per design
    variable key of ``config``'s ``design:``; other columns are ignored), each design ridden over
    the configuration's whole sweep and aggregated as ``halfcar optimize`` does; with ``feasible``
    and ``failed_cases``. Rows keep the order and index of ``designs``."""
    study = load(config)
    keys = _halfcar.design_variables(study)
    missing = [k for k in keys if k not in designs.columns]
    if missing:
        raise KeyError(
            f"designs has no column {', '.join(repr(k) for k in missing)}; "
            f"give one per design variable: {', '.join(keys)}"
        )
    values = designs[keys].to_numpy(dtype=float).tolist()
    table = pd.DataFrame(_halfcar.design_evaluate(study, values, threads))
    table.index = designs.index
    return table.drop(columns=keys + ["generation"])
