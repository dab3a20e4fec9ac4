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
    "design_evaluate",
    "design_optimize",
    "design_rows",
    "design_settings",
    "design_variables",
    "fatigue_of_history",
    "fatigue_of_psd",
    "load_dict",
    "load_path",
    "load_yaml",
    "sensitivity_rows",
    "sensitivity_samples",
    "sensitivity_tables",
    "weighting_wk",
    "write_fmu_file",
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
    def objective(self) -> str: ...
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
    def frf(self) -> Tuple[Dict[str, Any], List[Tuple[int, str, str]]]: ...
    def battery_fds(
        self, threads: Optional[int] = None
    ) -> Tuple[Dict[str, Any], Optional[Dict[str, Any]], List[Tuple[int, str, str]]]: ...
    def road_profile(self) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def road_json(self) -> str: ...
    def control_json(self) -> str: ...
    def equilibria(self) -> Dict[str, Any]: ...

def load_path(path: str) -> Study: ...
def load_yaml(text: str, source_name: str = "<string>") -> Study: ...
def load_dict(config: Dict[str, Any]) -> Study: ...
def weighting_wk(signal: npt.NDArray[np.float64], fs: float) -> npt.NDArray[np.float64]: ...
def comfort_metrics(signal: npt.NDArray[np.float64], fs: float) -> Dict[str, Any]: ...
def column_names() -> Dict[str, Any]: ...
def design_variables(study: Study) -> List[str]: ...
def design_optimize(
    study: Study,
    threads: Optional[int] = None,
    evaluate_batch: Optional[
        Callable[[List[List[float]]], List[Tuple[List[Optional[float]], List[Optional[float]], bool, int]]]
    ] = None,
) -> Tuple[Dict[str, Any], Dict[str, Any], str]: ...
def design_rows(
    study: Study, designs: List[List[float]], threads: Optional[int] = None
) -> List[Tuple[List[Optional[float]], List[Optional[float]], bool, int]]: ...
def design_evaluate(
    study: Study, designs: List[List[float]], threads: Optional[int] = None
) -> Dict[str, Any]: ...
def design_settings(study: Study) -> Dict[str, Any]: ...
def sensitivity_samples(study: Study) -> List[List[float]]: ...
def sensitivity_rows(
    study: Study, samples: List[List[float]], threads: Optional[int] = None
) -> List[Tuple[List[Optional[float]], List[Optional[float]], bool, int]]: ...
def sensitivity_tables(
    study: Study,
    rows: Optional[List[Tuple[List[Optional[float]], List[Optional[float]], bool, int]]] = None,
    threads: Optional[int] = None,
) -> Dict[str, Any]: ...

# (f_min_hz, f_max_hz, points, q, b, k, c), as metrics.battery_fds names them.
_FatigueSettings = Tuple[float, float, int, float, float, float, float]
# (f0_hz, fds, ers_m_s2, duration_s)
_FatigueArrays = Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], float]

def fatigue_of_history(
    t: npt.NDArray[np.float64], a: npt.NDArray[np.float64], settings: _FatigueSettings
) -> _FatigueArrays: ...
def fatigue_of_psd(
    frequency: npt.NDArray[np.float64],
    psd: npt.NDArray[np.float64],
    duration_s: float,
    settings: _FatigueSettings,
) -> _FatigueArrays: ...

def write_fmu_file(
    config: Any, is_path: bool, out: str, kind: str, binary: str
) -> Dict[str, Any]: ...
