//! Adaptive Gauss–Kronrod (7, 15) quadrature of a vector of integrands that share their
//! evaluation: each node of a ride spectrum is one linear solve that gives every output at once,
//! which scalar quadrature libraries would repeat per output.
//!
//! Nodes and weights: Kronrod's 15-point extension of the 7-point Gauss rule (Piessens et al.,
//! QUADPACK, 1983, routine QK15). The Kronrod estimate is exact for polynomials of degree 22, the
//! embedded Gauss one for degree 13; their difference bounds the error of the Gauss estimate, and
//! so, very conservatively, that of the Kronrod estimate that is kept.

/// Abscissae of the 15-point Kronrod rule on [−1, 1], non-negative half: the odd entries (1, 3, 5,
/// 7) are the 7-point Gauss rule's.
#[allow(clippy::excessive_precision)] // the published 33 digits, as QUADPACK gives them
const XGK: [f64; 8] = [
    0.991_455_371_120_812_639_206_854_697_526_329,
    0.949_107_912_342_758_524_526_189_684_047_851,
    0.864_864_423_359_769_072_789_712_788_640_926,
    0.741_531_185_599_394_439_863_864_773_280_788,
    0.586_087_235_467_691_130_294_144_845_693_013,
    0.405_845_151_377_397_166_906_606_412_076_961,
    0.207_784_955_007_898_467_600_689_403_773_245,
    0.0,
];
/// Weights of the 15-point Kronrod rule.
#[allow(clippy::excessive_precision)] // the published 33 digits, as QUADPACK gives them
const WGK: [f64; 8] = [
    0.022_935_322_010_529_224_963_732_008_058_970,
    0.063_092_092_629_978_553_290_700_663_189_204,
    0.104_790_010_322_250_183_839_876_322_541_518,
    0.140_653_259_715_525_918_745_189_590_510_238,
    0.169_004_726_639_267_902_826_583_426_598_550,
    0.190_350_578_064_785_409_913_256_402_421_014,
    0.204_432_940_075_298_892_414_161_999_234_649,
    0.209_482_141_084_727_828_012_999_174_891_714,
];
/// Weights of the 7-point Gauss rule, at `XGK[1]`, `XGK[3]`, `XGK[5]`, `XGK[7]`.
#[allow(clippy::excessive_precision)] // the published 33 digits, as QUADPACK gives them
const WG: [f64; 4] = [
    0.129_484_966_168_869_693_270_611_432_679_082,
    0.279_705_391_489_276_667_901_467_771_423_780,
    0.381_830_050_505_118_944_950_369_775_488_975,
    0.417_959_183_673_469_387_755_102_040_816_327,
];

/// One interval's estimates.
#[derive(Clone, Copy, Debug)]
struct Piece<const N: usize> {
    a: f64,
    b: f64,
    value: [f64; N],
    error: [f64; N],
}

/// What an adaptive integration did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Integral<const N: usize> {
    /// The integrals.
    pub value: [f64; N],
    /// Their error estimates (`|Kronrod − Gauss|` summed over the intervals).
    pub error: [f64; N],
    /// Integrand evaluations.
    pub evaluations: usize,
    /// Intervals of the final partition.
    pub intervals: usize,
}

fn piece<const N: usize>(f: &mut impl FnMut(f64) -> [f64; N], a: f64, b: f64) -> Piece<N> {
    let (centre, half) = (0.5 * (a + b), 0.5 * (b - a));
    let mut kronrod = [0.0; N];
    let mut gauss = [0.0; N];
    for (i, (&x, &w)) in XGK.iter().zip(&WGK).enumerate() {
        let nodes: &[f64] = if x == 0.0 {
            &[centre]
        } else {
            &[centre - half * x, centre + half * x]
        };
        for &node in nodes {
            let y = f(node);
            for k in 0..N {
                kronrod[k] += w * y[k];
                if i % 2 == 1 {
                    gauss[k] += WG[i / 2] * y[k];
                }
            }
        }
    }
    let mut value = [0.0; N];
    let mut error = [0.0; N];
    for k in 0..N {
        value[k] = kronrod[k] * half;
        error[k] = ((kronrod[k] - gauss[k]) * half).abs();
    }
    Piece { a, b, value, error }
}

/// `∫ f` over the partition `breaks` (increasing, at least two points), bisecting the interval
/// with the largest relative error until every component's error estimate is at most `rtol` of
/// its integral (or of `floor[k]`, for components that may be zero) or `max_intervals` is
/// reached.
pub fn integrate<const N: usize>(
    mut f: impl FnMut(f64) -> [f64; N],
    breaks: &[f64],
    rtol: f64,
    floor: [f64; N],
    max_intervals: usize,
) -> Integral<N> {
    let mut pieces: Vec<Piece<N>> = breaks
        .windows(2)
        .filter(|w| w[1] > w[0])
        .map(|w| piece(&mut f, w[0], w[1]))
        .collect();
    let mut evaluations = 15 * pieces.len();
    loop {
        let mut value = [0.0; N];
        let mut error = [0.0; N];
        for p in &pieces {
            for k in 0..N {
                value[k] += p.value[k];
                error[k] += p.error[k];
            }
        }
        let scale: [f64; N] = std::array::from_fn(|k| value[k].abs().max(floor[k]));
        let converged = (0..N).all(|k| error[k] <= rtol * scale[k]);
        if converged || pieces.len() >= max_intervals {
            return Integral {
                value,
                error,
                evaluations,
                intervals: pieces.len(),
            };
        }
        let relative = |p: &Piece<N>| {
            (0..N)
                .map(|k| p.error[k] / scale[k].max(f64::MIN_POSITIVE))
                .fold(0.0, f64::max)
        };
        let worst = (0..pieces.len())
            .max_by(|&i, &j| relative(&pieces[i]).total_cmp(&relative(&pieces[j])))
            .unwrap_or(0);
        let Piece { a, b, .. } = pieces.swap_remove(worst);
        let middle = 0.5 * (a + b);
        pieces.push(piece(&mut f, a, middle));
        pieces.push(piece(&mut f, middle, b));
        evaluations += 30;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kronrod_is_exact_to_degree_22_and_gauss_to_degree_13() {
        for degree in 0..=24 {
            let p = piece(&mut |x: f64| [x.powi(degree)], 0.0, 1.0);
            let exact = 1.0 / f64::from(degree + 1);
            let kronrod_error = (p.value[0] - exact).abs();
            if degree <= 22 {
                assert!(kronrod_error < 1e-15, "degree {degree}: {kronrod_error}");
            } else {
                assert!(kronrod_error > 1e-17, "degree {degree} cannot be exact");
            }
            // The Gauss estimate is the Kronrod one minus the error term.
            if degree <= 13 {
                assert!(p.error[0] < 1e-15, "degree {degree}: {}", p.error[0]);
            } else if degree >= 15 {
                assert!(p.error[0] > 1e-12, "degree {degree}: {}", p.error[0]);
            }
        }
    }

    #[test]
    fn a_sharp_resonance_is_integrated_to_the_tolerance() {
        // ∫ ε / (x² + ε²) over [−1, 2] = atan(2/ε) + atan(1/ε): a Lorentzian a thousandth wide.
        let eps: f64 = 1e-3;
        let exact = (2.0 / eps).atan() + (1.0 / eps).atan();
        let result = integrate(
            |x| [eps / (x * x + eps * eps), 1.0],
            &[-1.0, 2.0],
            1e-10,
            [0.0; 2],
            10_000,
        );
        assert!((result.value[0] - exact).abs() < 1e-9 * exact, "{result:?}");
        assert!((result.value[1] - 3.0).abs() < 1e-14);
        assert!(result.error[0] <= 1e-10 * result.value[0]);
    }
}
