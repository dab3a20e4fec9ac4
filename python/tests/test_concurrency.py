"""Long calls release the GIL and stop on Ctrl-C."""

from __future__ import annotations

import _thread
import threading
import time

import pytest

import halfcar

# Dormand-Prince on a long, rough sinusoid: about 0.1 s of integration for one core, whose
# history is small next to the work, so the call is dominated by time spent without the GIL.
ONE_CASE = {
    "speed_kmh": 96,
    "model": {"motor_unbalance": False},
    "road": {"kind": "sine", "amplitude_m": 0.05, "wavelength_m": 0.5, "length_m": 300},
    "solver": {"method": "dopri5", "rtol": 1e-8, "atol": 1e-11},
}


def _timed(fn) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def test_other_python_threads_run_while_a_simulation_runs():
    ticks = 0
    worker = threading.Thread(target=halfcar.simulate, args=(ONE_CASE,))
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert ticks > 20


def test_two_threads_simulating_together_take_about_as_long_as_one():
    halfcar.simulate(ONE_CASE)  # warm up
    one = min(_timed(lambda: halfcar.simulate(ONE_CASE)) for _ in range(3))

    def two_at_once() -> None:
        threads = [threading.Thread(target=halfcar.simulate, args=(ONE_CASE,)) for _ in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    both = min(_timed(two_at_once) for _ in range(3))
    # Serialised by a held GIL, two would take 2x; released, about 1x on two cores.
    assert both < 1.6 * one, (both, one)


def test_ctrl_c_interrupts_a_long_sweep_within_a_second():
    long_sweep = {
        "vehicle": {"battery": {"position_m": {"from": -0.4, "to": 3.1, "step": 0.01}}},
        "speed_kmh": [30, 40, 50, 60],
    }
    timer = threading.Timer(0.5, _thread.interrupt_main)
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        halfcar.run(long_sweep)
    elapsed = time.perf_counter() - start
    timer.cancel()
    assert elapsed < 0.5 + 1.0, elapsed
