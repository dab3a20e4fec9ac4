"""``halfcar.fmu``: the configured vehicle as an FMI 2.0 FMU, for Simulink, Dymola,
OpenModelica or FMPy."""

from __future__ import annotations

import os
import pathlib
from typing import Any, Dict, Mapping, Union

from . import _halfcar
from ._load import Config, _looks_like_path

#: The environment variable that names the FMU's binary when the package carries none.
LIBRARY_VARIABLE = "HALFCAR_FMI_LIBRARY"

#: The FMU's binary as the wheel carries it, beside the native module.
_BUNDLED = pathlib.Path(__file__).resolve().parent / "libhalfcar_fmi.so"


def _library() -> str:
    given = os.environ.get(LIBRARY_VARIABLE)
    if given:
        return given
    if _BUNDLED.is_file():
        return os.fspath(_BUNDLED)
    from ._errors import HalfcarError

    raise HalfcarError(
        "this installation of halfcar carries no FMU binary (libhalfcar_fmi.so): install the "
        "wheel that ./scripts/test builds, or build it with `cargo build --release -p "
        f"halfcar-fmi` and name target/release/libhalfcar_fmi.so in {LIBRARY_VARIABLE}"
    )


def fmu(
    config: Config,
    path: Union[str, "os.PathLike[str]"] = "halfcar.fmu",
    kind: str = "both",
) -> Dict[str, Any]:
    """Writes the FMU of ``config`` (a path, a YAML string or a dict: one vehicle, no swept key)
    to ``path``, offering ``kind``: ``"co-simulation"``, ``"model-exchange"`` or ``"both"``, as
    ``halfcar fmu`` does. Every vehicle and model key is a parameter at its configured value,
    the columns of ``history.csv`` and the tyre loads and suspension travels are outputs, and
    ``front_force_n`` / ``rear_force_n`` (and, with ``road: {kind: external}``, the road under
    each tyre) are inputs. Returns the path written, the number of variables and of parameters,
    and whether the road is external."""
    if isinstance(config, Mapping):
        source: Any = dict(config)
        is_path = False
    elif isinstance(config, os.PathLike) or (isinstance(config, str) and _looks_like_path(config)):
        source = os.fspath(config)
        is_path = True
    elif isinstance(config, str):
        source = config
        is_path = False
    else:
        raise TypeError(
            f"config must be a path, a YAML string or a dict, not {type(config).__name__}"
        )
    return dict(_halfcar.write_fmu_file(source, is_path, os.fspath(path), kind, _library()))
