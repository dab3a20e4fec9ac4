//! Dormand–Prince against a published reference run: the Arenstorf orbit (Hairer, Nørsett & Wanner,
//! *Solving ODEs I*, §II.0), rtol = atol = 1e-7, first step 1e-4, as run by russell_ode's DoPri5
//! (`russell_ode/tests/test_dopri5_arenstorf.rs`), which implements Hairer's DOPRI5 controller.

// The orbit's constants are quoted to the digits the literature gives them.
#![allow(clippy::excessive_precision)]

use halfcar_core::ode::dopri5::Dopri5;
use halfcar_core::ode::embedded::{integrate, AdaptiveOptions};
use halfcar_core::ode::Problem;
use halfcar_core::{OdeSystem, Stop};
use nalgebra::SVector;

struct Arenstorf;

const MU: f64 = 0.012277471;

impl OdeSystem<4> for Arenstorf {
    fn rhs(&self, _t: f64, y: &SVector<f64, 4>) -> SVector<f64, 4> {
        let mu_p = 1.0 - MU;
        let d1 = ((y[0] + MU).powi(2) + y[1] * y[1]).powf(1.5);
        let d2 = ((y[0] - mu_p).powi(2) + y[1] * y[1]).powf(1.5);
        SVector::<f64, 4>::from([
            y[2],
            y[3],
            y[0] + 2.0 * y[3] - mu_p * (y[0] + MU) / d1 - MU * (y[0] - mu_p) / d2,
            y[1] - 2.0 * y[2] - mu_p * y[1] / d1 - MU * y[1] / d2,
        ])
    }
}

#[test]
fn dopri5_reproduces_the_published_arenstorf_run_with_its_step_counts() {
    let y0 = SVector::<f64, 4>::from([0.994, 0.0, 0.0, -2.00158510637908252240537862224]);
    let t_end = 17.0652165601579625588917206249;
    let options = AdaptiveOptions {
        rtol: 1e-7,
        atol: 1e-7,
        max_steps: 100_000,
        initial_step: Some(1e-4),
    };
    let problem = Problem::new(y0, t_end);
    let (y, stats) =
        integrate::<4, 7, Dopri5, _>(&Arenstorf, &problem, &options, Stop::NEVER, |_, _, _| {})
            .unwrap();
    let reference = [
        0.9940021704037415,
        9.040893396741956e-06,
        0.0014597586885445324,
        -2.0012455157289244,
    ];
    for i in 0..4 {
        assert!(
            (y[i] - reference[i]).abs() < 1e-9,
            "y[{i}] = {} vs {}",
            y[i],
            reference[i]
        );
    }
    assert_eq!(
        (stats.steps, stats.accepted, stats.rejected, stats.rhs_evals),
        (238, 217, 21, 1429),
        "{stats:?}"
    );
}
