"""halfcar: ride comfort of an electric vehicle with in-wheel motors.

A 7-degree-of-freedom nonlinear half-car (Duffing springs, cubic dampers, motor unbalance) over
speed humps, bumps and sinusoidal roads; the RMS of the seat's vertical acceleration, swept over
the battery's position along the wheelbase, the speed and the road.

    import halfcar
    res = halfcar.run("configs/humps.yaml")
    res.cases        # one row per case, the columns of results.csv
    res.optimum      # best battery position per scenario

Every number comes from the Rust core; configurations are read by the same loader as the command
line's.
"""

import typing as _typing

from . import comfort
from ._api import (
    Failure,
    Results,
    Simulation,
    battery_fds,
    control,
    equilibrium,
    fatigue_spectrum,
    frf,
    modes,
    road,
    road_profile,
    run,
    simulate,
)
from ._design import Design, evaluate, optimize
from ._errors import ConfigError, HalfcarError, SimulationError
from ._fmu import fmu
from ._sensitivity import Sensitivity, sensitivity
from ._halfcar import __version__

__all__ = [
    "ConfigError",
    "Design",
    "Failure",
    "HalfcarError",
    "Results",
    "Sensitivity",
    "Simulation",
    "SimulationError",
    "battery_fds",
    "comfort",
    "control",
    "__version__",
    "equilibrium",
    "evaluate",
    "fatigue_spectrum",
    "fmu",
    "frf",
    "modes",
    "optimize",
    "road",
    "road_profile",
    "run",
    "sensitivity",
    "simulate",
]


def __getattr__(name: str) -> _typing.Any:
    # `halfcar.plot` on first use, so that matplotlib stays an optional extra.
    if name == "plot":
        import importlib

        return importlib.import_module(".plot", __name__)
    raise AttributeError(f"module 'halfcar' has no attribute {name!r}")
