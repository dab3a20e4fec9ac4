"""halfcar against the tools an engineer would otherwise use, on the thesis' sinusoid study
(model spec section 10), in one run on one machine:

- a numba-compiled classic RK4 at the thesis' 0.1 ms step, one thread, against halfcar's RK4 on
  one thread, over the same cases;
- SciPy's `solve_ivp` (RK45, DOP853, LSODA) at rtol 1e-6 / atol 1e-9 with a plain numpy
  right-hand side and with a numba-compiled one, against halfcar's Dormand-Prince on one thread;
- halfcar's whole adaptive sweep with each embedded pair (Dormand-Prince, Tsitouras 5(4), Verner
  6(5)) on one thread and on every core, from Python, and from the command line;
- diffrax (JAX on the CPU, float64), the modern peer, on the whole study: its Dopri5 and Tsit5 at
  rtol 1e-6 / atol 1e-9, one compiled solve `vmap`ped over each scenario's battery positions,
  against halfcar's same pair on one thread, the compile time reported apart.

Every peer's seat-acceleration RMS is checked against halfcar's before its time is reported.
Compilation (numba, JAX) happens before any clock starts. Run from the repository root:

    python benches/peers/peers.py            # the whole study for RK4, a sample for SciPy
    python benches/peers/peers.py --quick    # a small sample everywhere
"""

import argparse
import itertools
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import model  # noqa: E402
from diffrax_study import diffrax_rms  # noqa: E402

import halfcar  # noqa: E402

STUDY = {
    "amplitude_m": [0.01, 0.02, 0.03, 0.04, 0.05, 0.1],
    "wavelength_m": [0.2, 0.5, 1.0, 5.0, 10.0, 15.0, 20.0, 30.0],
    "speed_kmh": [30.0, 50.0, 96.0],
    "battery_m": [round(-0.4 + 0.1 * i, 10) for i in range(36)],
}
# A sample of the study that keeps its extremes: both ends of every axis, and the middle.
SAMPLE = {
    "amplitude_m": [0.01, 0.05, 0.1],
    "wavelength_m": [0.2, 1.0, 10.0, 30.0],
    "speed_kmh": [30.0, 50.0, 96.0],
    "battery_m": [-0.4, 0.8, 2.0, 3.1],
}
SMALL = {
    "amplitude_m": [0.01, 0.1],
    "wavelength_m": [0.5, 10.0],
    "speed_kmh": [30.0, 96.0],
    "battery_m": [1.2],
}
LENGTH_M = 60.0
RTOL, ATOL, STEP_S = 1e-6, 1e-9, 1e-4


def cases(grid):
    """The grid's cases in halfcar's sweep order (file order of the keys: road, speed, battery)."""
    return list(
        itertools.product(
            grid["amplitude_m"], grid["wavelength_m"], grid["speed_kmh"], grid["battery_m"]
        )
    )


def config(grid, solver):
    return {
        "road": {
            "kind": "sine",
            "amplitude_m": grid["amplitude_m"],
            "wavelength_m": grid["wavelength_m"],
            "length_m": LENGTH_M,
        },
        "speed_kmh": grid["speed_kmh"],
        "vehicle": {"battery": {"position_m": grid["battery_m"]}},
        "model": {"seat_offset": "signed", "motor_unbalance": False},
        "solver": solver,
        "output": {"refine_optimum": False},
    }


RK4 = {"method": "rk4", "step_s": STEP_S}
DOPRI5 = {"method": "dopri5", "rtol": RTOL, "atol": ATOL}
# The whole study's adaptive runs: (name, solver, diffrax's twin of the pair or None).
PAIRS = [
    ("Dormand–Prince", DOPRI5, "Dopri5"),
    ("Tsitouras 5(4)", {"method": "tsit5", "rtol": RTOL, "atol": ATOL}, "Tsit5"),
    ("Verner 6(5)", {"method": "vern6", "rtol": RTOL, "atol": ATOL}, None),
    # The target: every case within 5e-5 of RK4, faster than Dormand-Prince at 1e-6.
    ("Verner 6(5) rtol 1e-5", {"method": "vern6", "rtol": 1e-5, "atol": ATOL}, None),
]


def halfcar_rms(grid, solver, threads):
    """halfcar's RMS of every case (NaN where a case failed) and the wall time of the sweep."""
    started = time.perf_counter()
    result = halfcar.run(config(grid, solver), threads=threads)
    elapsed = time.perf_counter() - started
    rms = result.cases["seat_acc_rms_m_s2"].to_numpy(dtype=float).copy()
    rms[result.cases["status"].to_numpy() != "ok"] = math.nan
    return rms, elapsed


def numba_rk4(grid, step_s=STEP_S):
    rms = []
    started = time.perf_counter()
    for amplitude, wavelength, speed, battery in cases(grid):
        p = model.parameters(battery, amplitude, wavelength, speed)
        y0 = model.equilibrium(p)
        value, _ = model.rk4_seat_rms(p, y0, LENGTH_M / p[model.P_SPEED], step_s)
        rms.append(value)
    return np.array(rms), time.perf_counter() - started


def with_quadrature(rhs):
    """The right-hand side with ∫ a_seat² dt appended as a 15th state (spec section 7)."""

    def augmented(t, y, p):
        dy = rhs(t, y[:14], p)
        return np.append(dy, dy[11] * dy[11])

    return augmented


def scipy_rms(grid, method, rhs):
    fun = with_quadrature(rhs)
    rms, evals = [], 0
    started = time.perf_counter()
    for amplitude, wavelength, speed, battery in cases(grid):
        p = model.parameters(battery, amplitude, wavelength, speed)
        y0 = np.append(model.equilibrium(p), 0.0)
        t_end = LENGTH_M / p[model.P_SPEED]
        sol = solve_ivp(fun, (0.0, t_end), y0, method=method, rtol=RTOL, atol=ATOL, args=(p,))
        evals += sol.nfev
        rms.append(math.sqrt(max(sol.y[14, -1], 0.0) / t_end) if sol.success else math.nan)
    return np.array(rms), time.perf_counter() - started, evals


def worst_relative(a, b):
    """Largest relative difference over the cases both solved, and how many only one solved."""
    both = np.isfinite(a) & np.isfinite(b)
    mismatched = int(np.sum(np.isfinite(a) != np.isfinite(b)))
    worst = float(np.max(np.abs(a[both] - b[both]) / np.abs(b[both]))) if both.any() else 0.0
    return worst, mismatched


def cli_wall(binary, grid, solver, threads):
    import json

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "study.yaml")
        document = config(grid, solver)
        document["output"]["dir"] = os.path.join(tmp, "out")
        with open(path, "w") as f:
            json.dump(document, f)  # JSON is YAML
        started = time.perf_counter()
        subprocess.run(
            [binary, "run", "--config", path, "--threads", str(threads), "--quiet"], check=True
        )
        return time.perf_counter() - started


def fastest(repeat, run):
    """`run()` `repeat` times: its last result and the shortest of its wall times (the machine is
    shared, so the minimum is the figure least disturbed by others)."""
    best, result = math.inf, None
    for _ in range(repeat):
        result, seconds = run()
        best = min(best, seconds)
    return result, best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small samples everywhere")
    parser.add_argument(
        "--repeat", type=int, default=3, help="runs of each RK4 and halfcar sweep (the fastest counts)"
    )
    parser.add_argument("--cli", default="target/release/halfcar", help="the halfcar binary")
    args = parser.parse_args()
    rk4_grid = SAMPLE if args.quick else STUDY
    threads = os.cpu_count() or 1
    n_rk4, n_scipy, n_study = len(cases(rk4_grid)), len(cases(SMALL)), len(cases(STUDY))

    # Compile every numba function before any clock starts.
    warm = model.parameters(1.2, 0.01, 1.0, 96.0)
    model.rk4_seat_rms(warm, model.equilibrium(warm), 0.01, STEP_S)
    model.rhs_numba_for_scipy(0.0, np.zeros(14), warm)

    rows = []  # (what, cases, seconds, seconds of the row it is compared with, worst difference, mismatched)

    # 1. The thesis' method, one thread.
    # Alternated, so that both see the same load on a shared machine.
    t_rk4 = t_peer = math.inf
    for _ in range(args.repeat):
        reference, seconds = halfcar_rms(rk4_grid, RK4, threads=1)
        t_rk4 = min(t_rk4, seconds)
        peer, seconds = numba_rk4(rk4_grid)
        t_peer = min(t_peer, seconds)
    rows.append(("halfcar RK4 0.1 ms, 1 thread", n_rk4, t_rk4, t_rk4, 0.0, 0))
    rows.append(("numba RK4 0.1 ms, 1 thread", n_rk4, t_peer, t_rk4, *worst_relative(peer, reference)))

    # SciPy on a sample, against halfcar's Dormand-Prince on the same cases, one thread.
    adaptive, t_dp5 = fastest(args.repeat, lambda: halfcar_rms(SMALL, DOPRI5, threads=1))
    rows.append(("halfcar Dormand-Prince, 1 thread", n_scipy, t_dp5, t_dp5, 0.0, 0))
    for method in ("RK45", "DOP853", "LSODA"):
        for label, rhs in (("numpy", model.rhs_numpy), ("numba", model.rhs_numba_for_scipy)):
            rms, seconds, _ = scipy_rms(SMALL, method, rhs)
            name = f"SciPy {method}, {label} RHS, 1 thread"
            rows.append((name, n_scipy, seconds, t_dp5, *worst_relative(rms, adaptive)))
            print(f"  {name}: {seconds:.1f} s", file=sys.stderr)

    # 2-4. The whole study adaptively with each pair: accuracy against RK4, threads, diffrax.
    full_rk4, _ = halfcar_rms(STUDY, RK4, threads=threads) if not args.quick else (None, 0)
    if full_rk4 is not None:
        # Where RK4 at 0.1 ms diverges (spec section 10's harshest sinusoid), RK4 at 0.01 ms is the
        # reference instead.
        harsh = {"amplitude_m": [0.1], "wavelength_m": [0.2], "speed_kmh": [96.0], "battery_m": STUDY["battery_m"]}
        harsh_rk4, _ = halfcar_rms(harsh, {"method": "rk4", "step_s": STEP_S / 10}, threads=threads)
        index = {case: i for i, case in enumerate(cases(STUDY))}
        for case, value in zip(cases(harsh), harsh_rk4):
            if not np.isfinite(full_rk4[index[case]]):
                full_rk4[index[case]] = value
    diffrax_grid = SAMPLE if args.quick else STUDY
    n_diffrax = len(cases(diffrax_grid))
    t_dopri5 = None
    for name, solver, twin in PAIRS:
        full, t_full = fastest(args.repeat, lambda: halfcar_rms(STUDY, solver, threads=threads))
        single, t_full_1 = fastest(args.repeat, lambda: halfcar_rms(STUDY, solver, threads=1))
        t_dopri5 = t_dopri5 or t_full
        worst = worst_relative(full, full_rk4) if full_rk4 is not None else (math.nan, 0)
        rows.append((f"halfcar {name}, whole study, {threads} threads, Python", n_study, t_full, t_dopri5, *worst))
        rows.append((f"halfcar {name}, whole study, 1 thread, Python", n_study, t_full_1, t_full, math.nan, 0))
        if solver is DOPRI5 and os.path.exists(args.cli):
            _, t_cli = fastest(args.repeat, lambda: (None, cli_wall(args.cli, STUDY, solver, threads)))
            rows.append((f"halfcar {name}, whole study, {threads} threads, CLI", n_study, t_cli, t_full, math.nan, 0))
        if twin is None:
            continue
        if diffrax_grid is not STUDY:
            single, t_full_1 = halfcar_rms(diffrax_grid, solver, threads=1)
        rms, wall, cpu, compile_s, steps = diffrax_rms(cases(diffrax_grid), LENGTH_M, twin, RTOL, ATOL)
        print(f"  diffrax {twin}: {wall:.1f} s wall, {cpu:.1f} s CPU, {steps} steps, compiled in {compile_s:.1f} s", file=sys.stderr)
        label = f"diffrax {twin}, whole study, vmap, CPU seconds on {cpu / wall:.1f} cores (compile {compile_s:.1f} s apart)"
        # Per core: diffrax's CPU seconds against halfcar's single-thread wall time.
        rows.append((label, n_diffrax, cpu, t_full_1, *worst_relative(rms, single)))

    print("\n| run | cases | seconds | ratio | worst rel. diff of RMS | solved by one only |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, n, seconds, base, worst, mismatched in rows:
        diff = "" if math.isnan(worst) else f"{worst:.1e}"
        print(f"| {name} | {n} | {seconds:.2f} | {seconds / base:.2f} | {diff} | {mismatched} |")
    print(
        "\nRatio: against a halfcar row (RK4: halfcar RK4; SciPy: halfcar Dormand-Prince on the same"
        " cases; a pair's whole study on every core: Dormand-Prince's; on one thread, or from the"
        " CLI: the pair's multi-threaded run; diffrax, its CPU seconds: halfcar's same pair on one"
        " thread). Differences: RK4 against halfcar's RK4; SciPy against halfcar's Dormand-Prince;"
        " halfcar's whole study against its RK4 at 0.1 ms, or at 0.01 ms where 0.1 ms diverges;"
        " diffrax against halfcar's same pair."
    )


if __name__ == "__main__":
    main()
