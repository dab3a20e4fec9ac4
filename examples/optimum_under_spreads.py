"""How far the best battery position moves when the vehicle varies as production and use make it
vary: a Monte Carlo sample of the configuration's `sensitivity.factors` (all but the battery's
position), and for each sampled vehicle the constrained optimum of the battery's position over the
duty cycle, by `halfcar optimize`'s one-variable search (Brent's method).

    python examples/optimum_under_spreads.py configs/sensitivity.yaml 64
"""

from __future__ import annotations

import copy
import sys
from typing import Any, Dict, List

import numpy as np
import yaml

import halfcar

POSITION = "vehicle.battery.position_m"


def set_key(config: Dict[str, Any], key: str, value: float) -> None:
    node = config
    *groups, leaf = key.split(".")
    for group in groups:
        node = node.setdefault(group, {})
    node[leaf] = value


def best_positions(config: Dict[str, Any], samples: int, output: str) -> List[float]:
    factors = dict(config["sensitivity"]["factors"])
    bounds = factors.pop(POSITION)
    spread = copy.deepcopy(config)
    spread["sensitivity"] = {"method": "monte_carlo", "samples": samples, "factors": factors, "outputs": [output]}
    vehicles = halfcar.sensitivity(spread).samples[list(factors)]
    best = []
    for _, vehicle in vehicles.iterrows():
        one = copy.deepcopy(config)
        del one["sensitivity"]
        for key, value in vehicle.items():
            set_key(one, key, float(value))
        one["design"] = {"variables": {POSITION: bounds}, "objectives": [output]}
        best.append(float(halfcar.optimize(one).pareto[POSITION].iloc[0]))
    return best


def main() -> None:
    path, samples = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 64
    with open(path) as f:
        config = yaml.safe_load(f)
    for output in config["sensitivity"]["outputs"]:
        nominal = copy.deepcopy(config)
        bounds = nominal["sensitivity"]["factors"][POSITION]
        del nominal["sensitivity"]
        nominal["design"] = {"variables": {POSITION: bounds}, "objectives": [output]}
        at_nominal = float(halfcar.optimize(nominal).pareto[POSITION].iloc[0])
        best = np.array(best_positions(config, samples, output))
        print(
            f"{output}: nominal vehicle {at_nominal:.3f} m; over {samples} sampled vehicles "
            f"mean {best.mean():.3f} m, sd {best.std(ddof=1):.3f} m, "
            f"5-95 % {np.percentile(best, 5):.3f} ... {np.percentile(best, 95):.3f} m"
        )


if __name__ == "__main__":
    main()
