"""The native half of halfcar (private: use the ``halfcar`` package)."""

from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

from typing_extensions import final

__all__ = [
    "Equilibrium",
    "Study",
    "__version__",
    "column_names",
    "comfort_metrics",
    "load_dict",
    "load_path",
    "load_yaml",
    "weighting_wk",
]
__version__: str

@final
class Equilibrium:
    """The static equilibrium of one case: the quantities of ``halfcar equilibrium --json``, each
    an attribute (``theta_rad``, ``y_body_m``, ..., ``residual_n``)."""

    def __getattr__(self, name: str) -> Any: ...
    def items(self) -> List[Tuple[str, Any]]: ...

@final
class Study:
    """A validated configuration: its sweep and every case, ready to run."""

    @property
    def case_count(self) -> int: ...
    @property
    def axis_keys(self) -> List[str]: ...
    @property
    def columns(self) -> List[str]: ...
    def resolved_json(self) -> str: ...
    def run(
        self,
        start: Optional[int] = None,
        stop: Optional[int] = None,
        threads: Optional[int] = None,
        progress: Optional[Callable[[int, int], object]] = None,
    ) -> Tuple[Dict[str, Any], List[Tuple[int, str, str]]]: ...
    def reductions(
        self, rms: npt.NDArray[np.float64], threads: Optional[int] = None
    ) -> Dict[str, Optional[Dict[str, Any]]]: ...
    def simulate(self) -> Dict[str, Any]: ...
    def equilibrium(self) -> Equilibrium: ...
    def modes(self) -> Dict[str, Any]: ...
    def road_profile(self) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...

def load_path(path: str) -> Study: ...
def load_yaml(text: str, source_name: str = "<string>") -> Study: ...
def load_dict(config: Dict[str, Any]) -> Study: ...
def weighting_wk(signal: npt.NDArray[np.float64], fs: float) -> npt.NDArray[np.float64]: ...
def comfort_metrics(signal: npt.NDArray[np.float64], fs: float) -> Dict[str, Any]: ...
def column_names() -> Dict[str, Any]: ...
