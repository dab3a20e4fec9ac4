"""Sweeps that outgrow one machine: chunks of cases on a ``dask.distributed`` cluster."""

from __future__ import annotations

import math
from typing import Any, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np

from . import _halfcar
from ._load import Config, load, portable

Chunk = Tuple[Dict[str, Any], List[Tuple[int, str, str]]]


def _worker_threads() -> Optional[int]:
    """The threads of the Dask worker this runs on (None outside a worker: all cores)."""
    from distributed import get_worker

    try:
        return int(get_worker().state.nthreads)
    except (ValueError, AttributeError):
        return None


def _run_chunk(config: Union[str, Mapping[str, Any]], start: int, stop: int) -> Chunk:
    """On a worker: load the configuration and run cases ``start..stop`` on the worker's threads."""
    threads = _worker_threads()
    return load(config).run(start=start, stop=stop, threads=threads)


def _concat(chunks: List[Chunk]) -> Chunk:
    columns: Dict[str, Any] = {}
    for name in chunks[0][0]:
        parts = [chunk[0][name] for chunk in chunks]
        if all(isinstance(p, np.ndarray) for p in parts):
            if len({p.dtype for p in parts}) > 1:
                parts = [np.asarray(p, dtype=float) for p in parts]
            columns[name] = np.concatenate(parts)
        else:
            columns[name] = [v for p in parts for v in list(p)]
    failures = [f for chunk in chunks for f in chunk[1]]
    return columns, failures


def run_on_cluster(client: Any, config: Config, study: _halfcar.Study, progress: Optional[Any]) -> Chunk:
    """Splits the sweep into a few chunks per worker thread, runs them on ``client``'s cluster and
    gathers the rows back in sweep order."""
    from distributed import as_completed

    total = study.case_count
    slots = max(1, sum(client.nthreads().values()))
    size = max(1, math.ceil(total / (4 * slots)))
    payload = portable(config)
    bounds = [(start, min(start + size, total)) for start in range(0, total, size)]
    futures = [client.submit(_run_chunk, payload, a, b, pure=False) for a, b in bounds]
    done = 0
    if progress is not None:
        for future in as_completed(futures):
            index = futures.index(future)
            done += bounds[index][1] - bounds[index][0]
            progress(done, total)
    chunks = client.gather(futures)
    if not chunks:
        return study.run(start=0, stop=0)
    return _concat(chunks)


DesignRow = Tuple[List[Optional[float]], List[Optional[float]], bool, int]


def _design_chunk(config: Union[str, Mapping[str, Any]], designs: List[List[float]]) -> List[DesignRow]:
    """On a worker: ride ``designs`` over the configuration's duty cycle on the worker's threads."""
    threads = _worker_threads()
    return _halfcar.design_rows(load(config), designs, threads)


def design_rows_on_cluster(client: Any, config: Config) -> Any:
    """A batch evaluator for a design search: each batch of designs split into a chunk per worker
    thread, ridden on ``client``'s cluster, the rows gathered back in the batch's order."""
    payload = portable(config)

    def evaluate_batch(designs: List[List[float]]) -> List[DesignRow]:
        slots = max(1, sum(client.nthreads().values()))
        size = max(1, math.ceil(len(designs) / slots))
        futures = [
            client.submit(_design_chunk, payload, designs[start : start + size], pure=False)
            for start in range(0, len(designs), size)
        ]
        return [row for chunk in client.gather(futures) for row in chunk]

    return evaluate_batch


def _sensitivity_chunk(config: Union[str, Mapping[str, Any]], samples: List[List[float]]) -> List[DesignRow]:
    """On a worker: ride a sensitivity study's ``samples`` over the duty cycle on its threads."""
    threads = _worker_threads()
    return _halfcar.sensitivity_rows(load(config), samples, threads)


def sensitivity_rows_on_cluster(client: Any, config: Config, samples: List[List[float]]) -> List[DesignRow]:
    """Every sample of a sensitivity study ridden on ``client``'s cluster, a few chunks per worker
    thread, the rows gathered back in the samples' order."""
    payload = portable(config)
    slots = max(1, sum(client.nthreads().values()))
    size = max(1, math.ceil(len(samples) / (4 * slots)))
    futures = [
        client.submit(_sensitivity_chunk, payload, samples[start : start + size], pure=False)
        for start in range(0, len(samples), size)
    ]
    return [row for chunk in client.gather(futures) for row in chunk]
