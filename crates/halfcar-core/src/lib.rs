//! # halfcar-core
//!
//! The 7-degree-of-freedom nonlinear half-car of an electric vehicle with in-wheel motors: body heave
//! and pitch, front and rear unsprung masses, front and rear motors on vibration isolators, and the
//! driver's seat. Every spring is a Duffing spring (`k δ + k₃ δ³`), every damper a cubic damper
//! (`c v + c₃ v³`). The crate computes the static equilibrium, integrates the ride over a road with
//! RK4 or an adaptive pair (Dormand–Prince 5(4), Tsitouras 5(4), Verner 6(5)), and reports the RMS
//! of the seat's vertical acceleration — the figure by which the battery's position along the
//! wheelbase is chosen.
//!
//! It is pure numerics: no files, no configuration format, no Python. The equations are those of
//! halfcar's model specification; comments cite its sections (`spec §4`).
//!
//! ```
//! use halfcar_core::{simulate, Case, Method, Road, SineRoad};
//!
//! let mut case = Case::default();            // the thesis' vehicle over speed humps at 60 km/h
//! case.vehicle.battery.position_m = 1.1;     // battery 1.1 m ahead of the rear axle
//! case.speed_kmh = 50.0;
//! case.road = Road::Sine(SineRoad { amplitude_m: 0.02, wavelength_m: 10.0, ..SineRoad::default() });
//! case.solver.method = Method::Dopri5;
//! case.validate()?;
//! let outcome = simulate(&case)?;
//! println!("seat acceleration RMS: {:.4} m/s²", outcome.metrics.seat_acc_rms_m_s2);
//! # assert!(outcome.metrics.seat_acc_rms_m_s2 > 0.0);
//! # Ok::<(), halfcar_core::Error>(())
//! ```

pub mod batch_minimum;
pub mod body;
pub mod brent;
mod case;
pub mod comfort;
pub mod control;
pub mod driven;
pub mod element;
pub mod end_stop;
pub mod equilibrium;
mod error;
pub mod fatigue;
pub mod frequency;
pub mod grid;
pub mod lanes;
pub mod metrics;
pub mod model;
pub mod modes;
pub mod ode;
pub mod params;
pub mod road;
pub mod simulate;
mod status;
pub mod stepping;
pub mod sweep;
mod validate;

pub use body::BodyProperties;
pub use element::{Damper, Spring, SpringDamper};
pub use equilibrium::Equilibrium;
pub use error::Error;
pub use metrics::Metrics;
pub use model::{HalfCar, ModelOptions, SeatOffset, State, TireContact};
pub use ode::{OdeSystem, Stats, Stop};
pub use params::Vehicle;
pub use road::{
    CrgRoad, Iso8608Road, ProfileRoad, Road, RoadInput, RoadSignal, SineRoad, SineSquaredRoad,
};
pub use simulate::{
    simulate, simulate_with_history, Case, History, Method, MetricOptions, Outcome, Solver,
};
pub use status::Status;
