"""A ready pymoo problem over a configuration's ``design:`` (``pip install halfcar[pymoo]``)::

    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.optimize import minimize
    from halfcar.pymoo import DesignProblem

    result = minimize(DesignProblem("configs/design-duty-cycle.yaml"), NSGA2(pop_size=40),
                      ("n_gen", 25), seed=1)

Each population is one call of :func:`halfcar.evaluate`: every design's duty cycle rides in one
parallel sweep, its objectives and constraints aggregated exactly as ``halfcar optimize`` does.
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np
import pandas as pd
from pymoo.core.problem import Problem

from . import _halfcar
from ._design import evaluate
from ._load import Config, load

#: What a design whose duty cycle did not ride (a case failed) scores in every objective.
FAILED_OBJECTIVE = 1e9


class DesignProblem(Problem):  # type: ignore[misc]
    """The ``design:`` of ``config`` as a pymoo problem: ``x`` the variables (in the order of
    ``design.variables``, between their bounds), ``F`` the objectives, ``G`` each constraint's
    violation (its worst case over the duty cycle less its limit under ``max``, the limit less it
    under ``min``; ≤ 0 where it holds, 1 for a design that did not ride)."""

    def __init__(self, config: Config, *, threads: Optional[int] = None) -> None:
        self.config = config
        self.threads = threads
        settings = _halfcar.design_settings(load(config))
        self.keys = [key for key, _, _ in settings["variables"]]
        self.objectives = list(settings["objectives"])
        self.constraints = list(settings["constraints"])
        super().__init__(
            n_var=len(self.keys),
            n_obj=len(self.objectives),
            n_ieq_constr=len(self.constraints),
            xl=np.array([low for _, low, _ in settings["variables"]], dtype=float),
            xu=np.array([high for _, _, high in settings["variables"]], dtype=float),
        )

    def _evaluate(self, x: np.ndarray, out: dict, *args: Any, **kwargs: Any) -> None:
        designs = pd.DataFrame(np.atleast_2d(x), columns=self.keys)
        values = evaluate(self.config, designs, threads=self.threads)
        f = values[self.objectives].to_numpy(dtype=float, copy=True)
        f[np.isnan(f)] = FAILED_OBJECTIVE
        out["F"] = f
        if self.constraints:
            g = np.empty((len(values), len(self.constraints)))
            for j, (column, side, limit) in enumerate(self.constraints):
                worst = values[column].to_numpy(dtype=float)
                g[:, j] = worst - limit if side == "max" else limit - worst
            g[np.isnan(g)] = 1.0
            out["G"] = g
