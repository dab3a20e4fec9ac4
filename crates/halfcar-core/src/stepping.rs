//! The methods that step in time, from a case's `solver.method` to its integrator: the one place
//! where a method's name becomes its tableau — for a single run and for a group of lanes alike —
//! and where each method's order, stages and first-same-as-last property are told.

use nalgebra::SVector;
use serde::Serialize;

use crate::case::{Method, Solver};
use crate::ode::dopri5::Dopri5;
use crate::ode::tsit5::Tsit5;
use crate::ode::vern6::Vern6;
use crate::ode::{embedded, rk4, EmbeddedPair, OdeSystem, Problem, Stats, Stop};
use crate::Error;

/// Work to be done with an embedded pair once a method has named it: `with` is compiled once per
/// pair, so the integrator inside is as fast as a direct call.
pub trait WithPair {
    /// What the work gives.
    type Output;
    /// The work, with the pair `P` of `S` stages.
    fn with<const S: usize, P: EmbeddedPair<S>>(self) -> Self::Output;
}

/// `work` done with the embedded pair of `method`; `None` for a method that is not one (RK4 steps
/// at a fixed size, the spectral method does not step).
pub fn with_pair<W: WithPair>(method: Method, work: W) -> Option<W::Output> {
    match method {
        Method::Dopri5 => Some(work.with::<7, Dopri5>()),
        Method::Tsit5 => Some(work.with::<7, Tsit5>()),
        Method::Vern6 => Some(work.with::<9, Vern6>()),
        Method::Rk4 | Method::Spectral => None,
    }
}

/// What a time-stepping method is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct MethodTraits {
    /// Order of the solution it propagates.
    pub order: u32,
    /// Order of its embedded error estimate; `None` for a method without one (RK4).
    pub error_order: Option<u32>,
    /// Stages of a step, the first-same-as-last stage included.
    pub stages: usize,
    /// Whether the last stage of a step is the next step's first, so that a step costs one
    /// derivative fewer than its stages.
    pub fsal: bool,
}

impl MethodTraits {
    /// Derivatives a step costs once the method runs (after its first step).
    pub fn derivatives_per_step(&self) -> usize {
        self.stages - usize::from(self.fsal)
    }
}

/// The order, stages and FSAL property of `method`; `None` for the spectral method, which takes no
/// step.
pub fn traits(method: Method) -> Option<MethodTraits> {
    struct Traits;
    impl WithPair for Traits {
        type Output = MethodTraits;
        fn with<const S: usize, P: EmbeddedPair<S>>(self) -> MethodTraits {
            MethodTraits {
                order: P::ORDER,
                error_order: Some(P::ERROR_ORDER),
                stages: S,
                fsal: true,
            }
        }
    }
    match method {
        // Kutta's classic method: four stages, the first of the next step evaluated afresh.
        Method::Rk4 => Some(MethodTraits {
            order: 4,
            error_order: None,
            stages: 4,
            fsal: false,
        }),
        other => with_pair(other, Traits),
    }
}

/// Integrates `problem` for `system` with the method and settings of `solver`; ends with
/// [`Error::Stopped`] soon after `stop` is requested. `observe(t, y, f(t, y))` sees every output
/// point (the grid points of RK4, the accepted steps of a pair).
pub fn integrate<const N: usize, Sys: OdeSystem<N>>(
    solver: &Solver,
    system: &Sys,
    problem: &Problem<'_, SVector<f64, N>>,
    stop: Stop<'_>,
    observe: impl FnMut(f64, &SVector<f64, N>, &SVector<f64, N>),
) -> Result<(SVector<f64, N>, Stats), Error> {
    struct Run<'a, 'b, 'c, const N: usize, Sys, F> {
        solver: &'a Solver,
        system: &'a Sys,
        problem: &'a Problem<'b, SVector<f64, N>>,
        stop: Stop<'c>,
        observe: F,
    }
    impl<const N: usize, Sys, F> WithPair for Run<'_, '_, '_, N, Sys, F>
    where
        Sys: OdeSystem<N>,
        F: FnMut(f64, &SVector<f64, N>, &SVector<f64, N>),
    {
        type Output = Result<(SVector<f64, N>, Stats), Error>;
        fn with<const S: usize, P: EmbeddedPair<S>>(self) -> Self::Output {
            let options = self.solver.adaptive_options();
            embedded::integrate::<N, S, P, Sys>(
                self.system,
                self.problem,
                &options,
                self.stop,
                self.observe,
            )
        }
    }
    if solver.method == Method::Rk4 {
        return rk4::integrate(system, problem, solver.step_s, stop, observe);
    }
    let run = Run {
        solver,
        system,
        problem,
        stop,
        observe,
    };
    // Only the spectral method is left without a pair.
    with_pair(solver.method, run).unwrap_or_else(|| {
        Err(Error::InvalidChoice {
            path: "solver.method".into(),
            value: "spectral".into(),
            valid: "rk4, dopri5, tsit5 or vern6 for a ride in time (the spectral method does not step in time)",
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_method_but_the_spectral_one_steps_and_only_the_pairs_are_embedded() {
        for method in Method::ALL {
            let traits = traits(method);
            assert_eq!(traits.is_some(), method != Method::Spectral, "{method:?}");
            assert_eq!(
                with_pair(method, Probe).is_some(),
                method.is_adaptive(),
                "{method:?}"
            );
            if let Some(t) = traits {
                assert_eq!(t.error_order.is_some(), method.is_adaptive());
                assert_eq!(t.fsal, method.is_adaptive());
            }
        }
        let vern6 = traits(Method::Vern6).unwrap();
        assert_eq!((vern6.order, vern6.stages), (6, 9));
        assert_eq!(vern6.derivatives_per_step(), 8);
        assert_eq!(traits(Method::Rk4).unwrap().derivatives_per_step(), 4);
    }

    struct Probe;
    impl WithPair for Probe {
        type Output = &'static str;
        fn with<const S: usize, P: EmbeddedPair<S>>(self) -> &'static str {
            P::NAME
        }
    }

    #[test]
    fn each_pair_is_the_tableau_of_its_name() {
        for method in Method::ADAPTIVE {
            assert_eq!(with_pair(method, Probe), Some(method.as_str()));
        }
    }
}
