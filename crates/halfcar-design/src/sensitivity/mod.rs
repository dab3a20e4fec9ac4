//! Sensitivity and uncertainty: which of a study's parameters decide its outputs, and how far the
//! outputs spread when the parameters vary as they do in production and use (`sensitivity:`,
//! `halfcar sensitivity`). Each sample is a design of the factors' values ridden over the study's
//! whole sweep (its duty cycle) and aggregated as a design study's objectives are; the samples
//! are laid out as SALib's analyses read them, and analysed by the same estimators.

pub mod analysis;
pub mod factor;
pub mod law;
pub mod morris;
pub mod ride;
pub mod sample;
pub mod settings;
pub mod sobol;
pub mod table;
pub mod uncertainty;

pub use analysis::{analyse, Analysis};
pub use factor::Factor;
pub use law::Law;
pub use ride::{ride, samples, Ridden, Samples};
pub use settings::{Method, SensitivitySettings, SENSITIVITY_KEYS};
