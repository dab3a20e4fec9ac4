"""The sinusoid study in diffrax, the modern peer: JAX on the CPU in float64, one compiled solve
`vmap`ped over the battery positions of a scenario, the scenarios one after another.

The right-hand side is the peers' one text of the equations (`model.py`) compiled by JAX, with
the integral of the seat acceleration squared appended as a 15th state, as for SciPy (spec
section 7). Compilation happens once per solver, before any clock starts, and is reported apart.
"""

import math
import os
import time

os.environ.setdefault("JAX_PLATFORMS", "cpu")

import diffrax  # noqa: E402
import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402
import numpy as np  # noqa: E402

import model  # noqa: E402

jax.config.update("jax_enable_x64", True)

_accelerations, _ = model._build(lambda f: f, jnp)

SOLVERS = {"Dopri5": diffrax.Dopri5, "Tsit5": diffrax.Tsit5}
# Larger than any case of the study needs (the harshest takes a few times 1e4 steps at rtol 1e-6).
MAX_STEPS = 1_000_000
# The first step. diffrax's own choice (`dt0=None`, Hairer's heuristic) never gets off the ground
# on the λ = 0.2 m roads, where the road's rate at t = 0 (A·2π/λ·V, up to 84 m/s) meets the tyre's
# cubic damper: every trial from its first step on is rejected until `max_steps` runs out.
# A tenth of the thesis' RK4 step starts every case; the controller takes it from there.
FIRST_STEP_S = 1e-5


def _vector_field(t, y, p):
    acc = jnp.stack(_accelerations(t, y, p))
    return jnp.concatenate([y[7:14], acc, acc[4:5] * acc[4:5]])


def _scenario_solver(solver, rtol, atol):
    """A compiled function of (parameters, initial states, end time) for one scenario's positions:
    each position's ∫ a_seat² dt at the end, whether it succeeded, and its steps."""
    term = diffrax.ODETerm(_vector_field)
    controller = diffrax.PIDController(rtol=rtol, atol=atol)

    def one(p, y0, t_end):
        solution = diffrax.diffeqsolve(
            term,
            solver(),
            t0=0.0,
            t1=t_end,
            dt0=FIRST_STEP_S,
            y0=y0,
            args=p,
            stepsize_controller=controller,
            saveat=diffrax.SaveAt(t1=True),
            max_steps=MAX_STEPS,
            throw=False,
        )
        ok = solution.result == diffrax.RESULTS.successful
        return solution.ys[-1, 14], ok, solution.stats["num_steps"]

    return jax.jit(jax.vmap(one, in_axes=(0, 0, None)))


def scenarios(cases):
    """The study's cases grouped by scenario (amplitude, wavelength, speed), in file order, each
    with its battery positions."""
    grouped = {}
    for amplitude, wavelength, speed, battery in cases:
        grouped.setdefault((amplitude, wavelength, speed), []).append(battery)
    return grouped


def diffrax_rms(cases, length_m, solver_name, rtol, atol):
    """Every case's seat-acceleration RMS (NaN where the solve failed), with the wall and CPU
    seconds of the solves and the seconds spent compiling (apart)."""
    grouped = scenarios(cases)
    inputs = []
    for (amplitude, wavelength, speed), batteries in grouped.items():
        ps = np.stack([model.parameters(b, amplitude, wavelength, speed) for b in batteries])
        y0s = np.stack([np.append(model.equilibrium(p), 0.0) for p in ps])
        inputs.append((jnp.asarray(ps), jnp.asarray(y0s), jnp.float64(length_m / ps[0, model.P_SPEED])))
    solve = _scenario_solver(SOLVERS[solver_name], rtol, atol)
    started = time.perf_counter()
    compiled = solve.lower(*inputs[0]).compile()
    ps, y0s, _ = inputs[0]
    jax.block_until_ready(compiled(ps, y0s, jnp.float64(1e-3)))  # the runtime's first call, untimed
    compile_s = time.perf_counter() - started

    rms, steps = [], 0
    wall, cpu = time.perf_counter(), time.process_time()
    for ps, y0s, t_end in inputs:
        integral, ok, n = jax.block_until_ready(compiled(ps, y0s, t_end))
        t = float(t_end)
        rms.extend(math.sqrt(max(float(i), 0.0) / t) if o else math.nan for i, o in zip(integral, ok))
        steps += int(np.sum(n))
    return np.array(rms), time.perf_counter() - wall, time.process_time() - cpu, compile_s, steps
