//! halfcar's own Brent minimiser (the refinement of every `run` and the one-variable search of
//! `optimize`) against argmin's `BrentOpt`, the same method (Brent 1973, ch. 5) in a maintained
//! library, at the same absolute tolerance: from the same interval they take the same steps and
//! find the same minimum, to the bit. (argmin cannot start from three points already known — the
//! grid's best and its neighbours, which `run`'s refinement reuses — so halfcar keeps its own.)

use std::cell::Cell;

use argmin::core::{CostFunction, Executor};
use argmin::solver::brent::BrentOpt;
use halfcar_core::brent::minimize;

struct Cost<'a> {
    f: &'a dyn Fn(f64) -> f64,
    calls: &'a Cell<usize>,
}

impl CostFunction for Cost<'_> {
    type Param = f64;
    type Output = f64;
    fn cost(&self, x: &f64) -> Result<f64, argmin::core::Error> {
        self.calls.set(self.calls.get() + 1);
        Ok((self.f)(*x))
    }
}

/// A test function: its name, itself, the interval, and where its minimum is (NaN: not known).
type TestFunction<'a> = (&'a str, &'a dyn Fn(f64) -> f64, f64, f64, f64);

#[test]
fn halfcar_and_argmin_take_the_same_steps_to_the_same_minimum() {
    let functions: [TestFunction; 4] = [
        ("parabola", &|x| (x - 1.2).powi(2) + 1.0, -0.4, 3.1, 1.2),
        (
            "quartic",
            &|x| (x - 0.7).powi(4) + 0.1 * (x - 0.7).powi(2),
            -0.4,
            3.1,
            0.7,
        ),
        (
            "cosine",
            &|x: f64| -(x - 1.0).cos() * (-(x - 1.0).powi(2)).exp(),
            -0.4,
            3.1,
            1.0,
        ),
        (
            "asymmetric",
            &|x: f64| (x - 2.0).abs().powf(1.5) + 0.3 * x,
            -0.4,
            3.1,
            f64::NAN,
        ),
    ];
    let tol = 1e-4;
    for (name, f, a, b, exact) in functions {
        let ours = minimize(|x| Some(f(x)), a, b, tol, 200).unwrap();
        let calls = Cell::new(0);
        let theirs = Executor::new(
            Cost { f, calls: &calls },
            BrentOpt::new(a, b).set_tolerance(0.0, tol),
        )
        .configure(|s| s.max_iters(200))
        .run()
        .unwrap();
        let x = theirs.state().best_param.unwrap();
        println!(
            "{name}: halfcar x = {:.9} in {} evaluations; argmin x = {x:.9} in {} evaluations",
            ours.x,
            ours.evaluations,
            calls.get()
        );
        assert_eq!(ours.x, x, "{name}");
        assert_eq!(ours.evaluations, calls.get(), "{name}");
        if exact.is_finite() {
            assert!(
                (ours.x - exact).abs() <= 3.0 * tol,
                "{name}: {} vs {exact}",
                ours.x
            );
        }
    }
}
