"""The half-car of the model spec (sections 2-6) written the way a performance-minded Python user
would write it: one flat parameter vector, a numba-compiled right-hand side that writes into a
preallocated array, and the same right-hand side in plain numpy for SciPy.

Only what the sinusoid study needs: signed seat offset, no motor unbalance, bilateral tyres.
"""

import math

import numpy as np
from numba import njit

# Spec section 8 (the defaults).
WHEELBASE = 2.7
CHASSIS_MASS, CHASSIS_CG, CHASSIS_INERTIA = 725.0, 1.5, 2200.0
BATTERY_MASS, BATTERY_INERTIA = 192.5, 70.0
SEAT_MASS, SEAT_POSITION = 85.0, 1.45
UNSPRUNG_MASS, MOTOR_MASS, GRAVITY = 45.0, 36.0, 9.81
# (k, k3, c, c3) of each pair.
SEAT = (19000.0, 3800.0, 600.0, 120.0)
SUSPENSION = (61000.0, 12000.0, 3600.0, 720.0)
TIRE = (280000.0, 56000.0, 300.0, 60.0)
ISOLATOR = (27500.0, 5500.0, 1520.0, 304.0)

# Layout of the flat parameter vector.
(
    P_INV_MM, P_INV_MU, P_INV_MS, P_INV_MB, P_INV_IB,
    P_ARM_R, P_ARM_F, P_ARM_S, P_G,
    P_SUS, P_ISO, P_TIRE, P_SEAT,
    P_AMPLITUDE, P_WAVENUMBER, P_SPEED, P_DELAY,
) = (0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 13, 17, 21, 25, 26, 27, 28)
N_PARAMS = 29


def parameters(battery_m, amplitude_m, wavelength_m, speed_kmh):
    """The flat parameter vector of one sinusoid-study case (spec sections 2, 6 and 8)."""
    body_mass = CHASSIS_MASS + BATTERY_MASS
    cg = (CHASSIS_MASS * CHASSIS_CG + BATTERY_MASS * battery_m) / body_mass
    inertia = (
        CHASSIS_INERTIA
        + CHASSIS_MASS * (cg - CHASSIS_CG) ** 2
        + BATTERY_INERTIA
        + BATTERY_MASS * (battery_m - cg) ** 2
    )
    speed = speed_kmh / 3.6
    p = np.zeros(N_PARAMS)
    p[P_INV_MM], p[P_INV_MU], p[P_INV_MS] = 1 / MOTOR_MASS, 1 / UNSPRUNG_MASS, 1 / SEAT_MASS
    p[P_INV_MB], p[P_INV_IB] = 1 / body_mass, 1 / inertia
    p[P_ARM_R], p[P_ARM_F], p[P_ARM_S] = cg, WHEELBASE - cg, SEAT_POSITION - cg
    p[P_G] = GRAVITY
    p[P_SUS : P_SUS + 4] = SUSPENSION
    p[P_ISO : P_ISO + 4] = ISOLATOR
    p[P_TIRE : P_TIRE + 4] = TIRE
    p[P_SEAT : P_SEAT + 4] = SEAT
    p[P_AMPLITUDE] = amplitude_m
    p[P_WAVENUMBER] = 2 * math.pi / wavelength_m
    p[P_SPEED] = speed
    p[P_DELAY] = WHEELBASE / speed
    return p


def _build(compile_, lib=math):
    """The pair force and the right-hand side, compiled by `compile_` (numba's `njit`, JAX's `jit`,
    or nothing for the plain Python version) over the functions of `lib` (`math` or `jax.numpy`):
    one text of the equations for every peer. Returns `accelerations(t, x, p)`, the seven
    accelerations as a tuple (what JAX needs: no array written in place), and `rhs(t, x, p, out)`,
    the whole derivative written into `out` (what numba's loops want)."""

    @compile_
    def pair(p, at, delta, rate):
        # Duffing spring plus cubic damper (spec section 3).
        return delta * (p[at] + p[at + 1] * delta * delta) + rate * (
            p[at + 2] + p[at + 3] * rate * rate
        )

    @compile_
    def accelerations(t, x, p):
        # Road (spec section 6): the rear follows the front by l / V on the same sinusoid.
        a, kw, v = p[P_AMPLITUDE], p[P_WAVENUMBER], p[P_SPEED]
        phase_f = kw * v * t
        phase_r = kw * v * (t - p[P_DELAY])
        u_f, u_r = a * lib.sin(phase_f), a * lib.sin(phase_r)
        du_f, du_r = a * kw * v * lib.cos(phase_f), a * kw * v * lib.cos(phase_r)
        s, c = lib.sin(x[6]), lib.cos(x[6])
        arm_r, arm_f, arm_s = p[P_ARM_R], p[P_ARM_F], p[P_ARM_S]
        pitch_rate = x[13] * c
        # Deflections and their rates (spec section 3), then the pair forces.
        f_sr = pair(p, P_SUS, x[5] + arm_r * s - x[2], x[12] + arm_r * pitch_rate - x[9])
        f_sf = pair(p, P_SUS, x[5] - arm_f * s - x[3], x[12] - arm_f * pitch_rate - x[10])
        f_mr = pair(p, P_ISO, x[0] - x[2], x[7] - x[9])
        f_mf = pair(p, P_ISO, x[1] - x[3], x[8] - x[10])
        f_tr = pair(p, P_TIRE, x[2] - u_r, x[9] - du_r)
        f_tf = pair(p, P_TIRE, x[3] - u_f, x[10] - du_f)
        f_st = pair(p, P_SEAT, x[4] - (x[5] - arm_s * s), x[11] - (x[12] - arm_s * pitch_rate))
        g = p[P_G]
        # Equations of motion (spec section 4).
        return (
            -f_mr * p[P_INV_MM] - g,
            -f_mf * p[P_INV_MM] - g,
            (f_sr + f_mr - f_tr) * p[P_INV_MU] - g,
            (f_sf + f_mf - f_tf) * p[P_INV_MU] - g,
            -f_st * p[P_INV_MS] - g,
            (-f_sr - f_sf + f_st) * p[P_INV_MB] - g,
            (-f_st * arm_s + f_sf * arm_f - f_sr * arm_r) * c * p[P_INV_IB],
        )

    @compile_
    def rhs(t, x, p, out):
        acc = accelerations(t, x, p)
        for i in range(7):
            out[i] = x[7 + i]
            out[7 + i] = acc[i]

    return accelerations, rhs


_, _rhs = _build(lambda f: f)
_, rhs_jit = _build(njit(inline="always"))


def rhs_numpy(t, x, p):
    """The right-hand side for `solve_ivp` in plain Python and numpy."""
    out = np.empty(14)
    _rhs(t, x, p, out)
    return out


@njit
def _rhs_jit_alloc(t, x, p):
    out = np.empty(14)
    rhs_jit(t, x, p, out)
    return out


def rhs_numba_for_scipy(t, x, p):
    """The compiled right-hand side, called from `solve_ivp` (which calls back into Python)."""
    return _rhs_jit_alloc(t, x, p)


def equilibrium(p):
    """Static equilibrium (spec section 5): Newton's method on a central-difference Jacobian of the
    accelerations with the road flat, from all-zero."""
    flat = p.copy()
    flat[P_AMPLITUDE] = 0.0
    q = np.zeros(7)
    x = np.zeros(14)
    out = np.empty(14)

    def accelerations(q):
        x[:7] = q
        x[7:] = 0.0
        _rhs(0.0, x, flat, out)
        return out[7:].copy()

    for _ in range(50):
        r = accelerations(q)
        jac = np.empty((7, 7))
        for j in range(7):
            dq = np.zeros(7)
            dq[j] = 1e-7
            jac[:, j] = (accelerations(q + dq) - accelerations(q - dq)) / 2e-7
        step = np.linalg.solve(jac, -r)
        q = q + step
        if np.max(np.abs(step)) < 1e-13:
            break
    state = np.zeros(14)
    state[:7] = q
    return state


@njit
def rk4_seat_rms(p, y0, t_end, h):
    """Classic RK4 at the fixed step `h` (the last step shortened onto `t_end`), the seat
    acceleration sampled at every grid point, t = 0 included (spec section 7). Returns
    (rms, right-hand-side evaluations); rms is NaN when the state stops being finite."""
    ratio = t_end / h
    n = int(round(ratio)) if abs(ratio - round(ratio)) < 1e-6 else int(math.ceil(ratio))
    y = y0.copy()
    k1, k2, k3, k4, tmp = np.empty(14), np.empty(14), np.empty(14), np.empty(14), np.empty(14)
    rhs_jit(0.0, y, p, k1)
    total = k1[11] * k1[11]
    evals = 1
    for k in range(n):
        t0 = k * h
        t1 = t_end if k + 1 == n else (k + 1) * h
        dt = t1 - t0
        half = 0.5 * dt
        for i in range(14):
            tmp[i] = y[i] + half * k1[i]
        rhs_jit(t0 + half, tmp, p, k2)
        for i in range(14):
            tmp[i] = y[i] + half * k2[i]
        rhs_jit(t0 + half, tmp, p, k3)
        for i in range(14):
            tmp[i] = y[i] + dt * k3[i]
        rhs_jit(t1, tmp, p, k4)
        finite = True
        for i in range(14):
            y[i] += dt / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i])
            finite = finite and math.isfinite(y[i])
        if not finite:
            return math.nan, evals
        rhs_jit(t1, y, p, k1)
        evals += 4
        total += k1[11] * k1[11]
    return math.sqrt(total / (n + 1)), evals
