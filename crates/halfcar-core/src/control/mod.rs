//! Controlled suspensions: semi-active dampers (skyhook, groundhook, hybrid, ADD, SH-ADD) and
//! active actuators (skyhook, LQR) in the equations of motion, the LQR's design and what the
//! control costs.
//!
//! Measurement is ideal: every law reads the states (and ADD the accelerations) exactly.

pub mod actuator;
mod controller;
pub mod lqr;
pub mod riccati;
mod settings;
mod work;

pub(crate) use controller::Corner;
pub use controller::{Controller, SemiActive, StateFeedback, SuspensionForces};
pub use settings::{Control, Law, LqrSettings, LqrWeights, Switching, MAX_COEFFICIENT_N_S_M};
pub use work::{ActuatorMetrics, ControlMetrics, DamperMetrics, WorkRecorder};
