//! The single-degree-of-freedom oscillator of a fatigue spectrum, driven at its base: the
//! relative displacement `z` of a mass on a spring and damper whose base accelerates as `a(t)`,
//! `z̈ + 2ξω0 ż + ω0² z = −a(t)` (Lalanne vol. 5 eq. 1.1), stepped exactly for an input that is
//! linear between samples.

/// One step's exact transition for an input linear over the step (a first-order hold):
/// `x₁ = Φ x₀ + g₀ a₀ + g₁ a₁` with `x = (z, ż)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Transition {
    step_s: f64,
    phi: [[f64; 2]; 2],
    now: [f64; 2],
    next: [f64; 2],
}

impl Transition {
    /// The transition over `h` of `ẋ = A x + B a`, `A = [[0, 1], [−ω², −2ξω]]`, `B = (0, −1)`,
    /// `a` linear from `a₀` to `a₁`: with `J₀ = A⁻¹(Φ − I)B` (a constant input's response) and
    /// `J₁ = A⁻¹J₀ − h A⁻¹B` (a unit ramp's), `g₁ = J₁/h` and `g₀ = J₀ − g₁`. `Φ − I` is formed
    /// from `expm1` and `cos − 1 = −2 sin²(·/2)`, so short steps keep their digits.
    fn new(omega: f64, zeta: f64, h: f64) -> Self {
        let sigma = zeta * omega;
        let omega_d = omega * (1.0 - zeta * zeta).sqrt();
        let decay = (-sigma * h).exp();
        let decay_m1 = (-sigma * h).exp_m1();
        let sin = (omega_d * h).sin();
        let half = (0.5 * omega_d * h).sin();
        let cos_m1 = -2.0 * half * half;
        let ratio = sigma / omega_d;
        // Φ − I, element by element.
        let p11 = decay * cos_m1 + decay_m1 + decay * ratio * sin;
        let p12 = decay * sin / omega_d;
        let p21 = -decay * omega * omega * sin / omega_d;
        let p22 = decay * cos_m1 + decay_m1 - decay * ratio * sin;
        let w2 = omega * omega;
        // A⁻¹ = (1/ω²) [[−2ξω, −1], [ω², 0]].
        let inverse = |v: [f64; 2]| [(-2.0 * zeta * omega * v[0] - v[1]) / w2, v[0]];
        // J₀ = A⁻¹ (Φ − I) B, B = (0, −1): minus A⁻¹ times the second column of Φ − I.
        let j0 = inverse([-p12, -p22]);
        // J₁ = A⁻¹ J₀ − h A⁻¹ B, A⁻¹ B = (1/ω², 0).
        let a_j0 = inverse(j0);
        let j1 = [a_j0[0] - h / w2, a_j0[1]];
        let next = [j1[0] / h, j1[1] / h];
        Self {
            step_s: h,
            phi: [[1.0 + p11, p12], [p21, 1.0 + p22]],
            now: [j0[0] - next[0], j0[1] - next[1]],
            next,
        }
    }
}

/// A base-excited oscillator of natural frequency `f0` and damping ratio `ξ`, starting at
/// rest, stepped from sample to sample of its base acceleration.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseExcitedOscillator {
    omega: f64,
    zeta: f64,
    state: [f64; 2],
    /// The last step's transition, kept while the steps repeat (RK4's always do).
    transition: Option<Transition>,
}

impl BaseExcitedOscillator {
    /// An oscillator of natural frequency `f0_hz` and damping ratio `zeta` (< 1), at rest.
    pub fn new(f0_hz: f64, zeta: f64) -> Self {
        Self {
            omega: 2.0 * std::f64::consts::PI * f0_hz,
            zeta,
            state: [0.0; 2],
            transition: None,
        }
    }

    /// Advances by `h` seconds over a base acceleration linear from `a_now` to `a_next`;
    /// returns the relative displacement `z` at the step's end, m.
    #[inline]
    pub fn advance(&mut self, h: f64, a_now: f64, a_next: f64) -> f64 {
        let t = match self.transition {
            Some(t) if t.step_s == h => t,
            _ => {
                let t = Transition::new(self.omega, self.zeta, h);
                self.transition = Some(t);
                t
            }
        };
        let [z, v] = self.state;
        self.state = [
            t.phi[0][0] * z + t.phi[0][1] * v + t.now[0] * a_now + t.next[0] * a_next,
            t.phi[1][0] * z + t.phi[1][1] * v + t.now[1] * a_now + t.next[1] * a_next,
        ];
        self.state[0]
    }

    /// The relative displacement `z` now, m.
    pub fn displacement(&self) -> f64 {
        self.state[0]
    }

    /// The relative velocity `ż` now, m/s.
    pub fn velocity(&self) -> f64 {
        self.state[1]
    }

    /// `ω0`, rad/s.
    pub fn omega(&self) -> f64 {
        self.omega
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// `z(t)` under a unit step of base acceleration from rest: `−(1/ω²)(1 − e^{−σt}(cos ω_d t
    /// + (σ/ω_d) sin ω_d t))`.
    fn step_response(omega: f64, zeta: f64, t: f64) -> f64 {
        let sigma = zeta * omega;
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        -(1.0 - (-sigma * t).exp() * ((wd * t).cos() + sigma / wd * (wd * t).sin()))
            / (omega * omega)
    }

    #[test]
    fn a_held_step_is_followed_exactly_at_any_step_length() {
        for (f0, zeta, h) in [(1.0, 0.05, 1e-4), (10.0, 0.05, 1e-3), (80.0, 0.3, 3e-3)] {
            let mut o = BaseExcitedOscillator::new(f0, zeta);
            let omega = 2.0 * PI * f0;
            for n in 1..=2000 {
                let z = o.advance(h, 1.0, 1.0);
                let exact = step_response(omega, zeta, n as f64 * h);
                assert!(
                    (z - exact).abs() <= 1e-11 / (omega * omega),
                    "f0 {f0} step {n}: {z} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn a_ramp_is_followed_exactly_in_uneven_steps() {
        // a(t) = t from rest: the particular solution plus the free response that starts it at
        // rest.
        let (f0, zeta) = (5.0, 0.1);
        let omega = 2.0 * PI * f0;
        let sigma = zeta * omega;
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        // Particular: z_p = −t/ω² + 2ξ/ω³; homogeneous fitted to z(0) = ż(0) = 0.
        let c1 = -2.0 * zeta / omega.powi(3);
        let c2 = (1.0 / (omega * omega) + sigma * c1) / wd;
        let exact = |t: f64| {
            -t / (omega * omega)
                + 2.0 * zeta / omega.powi(3)
                + (-sigma * t).exp() * (c1 * (wd * t).cos() + c2 * (wd * t).sin())
        };
        let mut o = BaseExcitedOscillator::new(f0, zeta);
        let mut t = 0.0;
        for n in 0..500 {
            let h = if n % 3 == 0 { 2e-3 } else { 7e-4 };
            let z = o.advance(h, t, t + h);
            t += h;
            assert!((z - exact(t)).abs() < 1e-14, "{t}: {z} vs {}", exact(t));
        }
    }

    #[test]
    fn a_slow_sine_gives_the_steady_amplitude_of_the_transmissibility() {
        // Steady |z| = A / sqrt((ω0² − ω²)² + (2ξω0ω)²).
        let (f0, zeta, f) = (10.0, 0.05, 4.0);
        let (omega0, omega) = (2.0 * PI * f0, 2.0 * PI * f);
        let mut o = BaseExcitedOscillator::new(f0, zeta);
        let h = 1e-4;
        let mut peak: f64 = 0.0;
        for n in 0..200_000 {
            let (t0, t1) = (n as f64 * h, (n + 1) as f64 * h);
            let z = o.advance(h, (omega * t0).sin(), (omega * t1).sin());
            if t1 > 15.0 {
                peak = peak.max(z.abs());
            }
        }
        let expected = 1.0
            / ((omega0 * omega0 - omega * omega).powi(2) + (2.0 * zeta * omega0 * omega).powi(2))
                .sqrt();
        assert!((peak / expected - 1.0).abs() < 1e-6, "{peak} vs {expected}");
    }
}
