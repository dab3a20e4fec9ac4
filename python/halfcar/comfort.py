"""ISO 2631-1 whole-body vibration on any signal, by the same core code as the simulations.

    from halfcar import comfort
    a_w = comfort.weighting_wk(acceleration, fs=1000.0)     # Wk-weighted, m/s²
    comfort.metrics(acceleration, fs=1000.0)                # a_w, VDV, MTVV, crest factor, label

The Wk weighting (vertical, seated) is the standard's exact continuous filter, integrated with the
signal interpolated linearly between samples; the signal is taken to start from rest.
"""

from __future__ import annotations

from typing import Any, Dict

import numpy as np
import numpy.typing as npt

from . import _halfcar


def weighting_wk(signal: npt.ArrayLike, fs: float) -> npt.NDArray[np.float64]:
    """The Wk-weighted signal of ``signal`` (m/s²) sampled at ``fs`` Hz."""
    return _halfcar.weighting_wk(np.ascontiguousarray(signal, dtype=float), float(fs))


def metrics(signal: npt.ArrayLike, fs: float) -> Dict[str, Any]:
    """``wk_rms_m_s2`` (a_w), ``vdv_m_s1_75``, ``mtvv_m_s2``, ``crest_factor`` and the ISO 2631-1
    Annex C ``comfort`` label of ``signal`` (m/s², unweighted) sampled at ``fs`` Hz."""
    return _halfcar.comfort_metrics(np.ascontiguousarray(signal, dtype=float), float(fs))
