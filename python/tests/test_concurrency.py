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


def test_other_python_threads_run_while_a_simulation_runs():
    ticks = 0
    worker = threading.Thread(target=halfcar.simulate, args=(ONE_CASE,))
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert ticks > 20


def test_a_short_simulation_finishes_while_a_long_one_runs_in_another_thread():
    # Held by the long call, the GIL would keep the short one from even starting until the long
    # one returned; released, the short one overtakes it. (The speed of two threads together is a
    # benchmark's business, not a test's.)
    long_case = dict(ONE_CASE, road=dict(ONE_CASE["road"], length_m=1200))
    short_case = {"speed_kmh": 60, "road": {"length_m": 5, "obstacle_length_m": 5, "count": 1}}
    finished = {}
    started = threading.Event()

    def long_run() -> None:
        started.set()
        halfcar.simulate(long_case)
        finished["long"] = time.perf_counter()

    worker = threading.Thread(target=long_run)
    worker.start()
    started.wait()
    time.sleep(0.05)
    halfcar.simulate(short_case)
    finished["short"] = time.perf_counter()
    worker.join()
    assert finished["short"] < finished["long"], finished


# Work that no machine finishes before its interrupt, however fast or however loaded: a road of
# a thousand kilometres whose step budget never runs out. The promise tested is the latency from
# the interrupt to the exception, measured from the moment the interrupt is sent.
ENDLESS = dict(
    ONE_CASE,
    road=dict(ONE_CASE["road"], length_m=1_000_000),
    solver=dict(ONE_CASE["solver"], max_steps=10**15),
    output={"history_every_s": 10.0},
)


def _interrupted_within_a_second(call) -> None:
    """Runs ``call`` while another thread interrupts it once it is under way; asserts that it
    raises KeyboardInterrupt within a second of the interrupt."""
    sent = {}

    def interrupt() -> None:
        sent["at"] = time.perf_counter()
        _thread.interrupt_main()

    # A short delay lets the call reach its work; if the machine is slow to start it, the
    # interrupt simply arrives earlier in the call, which must stop all the same.
    timer = threading.Timer(0.3, interrupt)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
    finally:
        timer.cancel()
    latency = time.perf_counter() - sent["at"]
    assert latency < 1.0, latency


def test_ctrl_c_interrupts_a_long_sweep_within_a_second():
    endless_sweep = dict(ENDLESS, vehicle={"battery": {"position_m": [0.1, 1.1, 2.1]}}, speed_kmh=[40, 60, 80])
    del endless_sweep["output"]
    _interrupted_within_a_second(lambda: halfcar.run(endless_sweep))


def test_ctrl_c_interrupts_one_long_case_within_a_second():
    # One case that would take hours: the stop must reach inside the integration.
    _interrupted_within_a_second(lambda: halfcar.simulate(ENDLESS))


def test_ctrl_c_interrupts_a_long_lock_step_group_within_a_second():
    # Eight positions of one endless case go through the lanes together: one unit of work.
    group = dict(ENDLESS, vehicle={"battery": {"position_m": [0.1, 0.4, 0.7, 1.0, 1.3, 1.6, 1.9, 2.2]}})
    del group["output"]
    _interrupted_within_a_second(lambda: halfcar.run(group, threads=1))
