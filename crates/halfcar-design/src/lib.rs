//! # halfcar-design
//!
//! Design studies: the `design:` group of a configuration names variables (any numeric key, the
//! battery position, a spring's or an isolator's stiffness …) with their bounds, objectives and
//! constraints (`results.csv` columns), and how the study's own sweep — its duty cycle of roads and
//! speeds, weighted by `weights` — aggregates them. [`optimize`] finds the constrained optimum of
//! one objective (Brent's method for one variable, Nelder–Mead for several) or the Pareto front of
//! several (NSGA-II); [`evaluate`](evaluate::evaluate) gives the objectives of designs chosen
//! elsewhere. Every design's duty cycle runs as one batch of halfcar's parallel sweep, and every
//! evaluated design is remembered, so that a resumed search replays the evaluations it already
//! has and continues exactly as an uninterrupted one. [`sensitivity`] estimates which parameters
//! decide the outputs (Sobol' indices, Morris screening) and how far they spread (Monte Carlo),
//! each sample ridden by the same machinery.

mod check;
pub mod evaluate;
pub mod evaluated;
pub mod memo;
pub mod pareto;
mod reading;
pub mod robust;
pub mod search;
pub mod sensitivity;
pub mod settings;
pub mod table;

pub use check::checked;
pub use evaluate::{evaluate, Evaluated};
pub use memo::Memo;
pub use robust::{Robust, Statistic};
pub use search::{optimize, optimize_with, ExternalEvaluator, Optimized};
pub use sensitivity::SensitivitySettings;
pub use settings::{Aggregate, Bound, Constraint, DesignSettings, SearchMethod, Variable};
