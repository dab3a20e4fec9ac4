//! Frequency-domain ride analysis on the model linearised at its static equilibrium: the
//! transmissibility of every ride output from the road (`halfcar frf`).
//!
//! The standard method of the vehicle-dynamics texts: `ẋ = A x + B u` with `A` the tangent state
//! matrix of [`crate::modes`] (cubic springs by their tangent stiffness at the static
//! deflections, cubic dampers by their linear term) and `B` the four road inputs; the steady
//! response to `u = U e^{jωt}` is `X = (jωI − A)⁻¹ B U`. The motors' unbalance is a separate,
//! deterministic excitation and is not part of a response to the road.

mod hessenberg;
pub mod linearised;
pub(crate) mod quadrature;
pub mod response;
pub mod spectral;

use serde::{Deserialize, Serialize};

pub use linearised::Linearised;
pub use response::{gains, log_spaced, FrfInput, Gains, Track, FRF_OUTPUTS, OUTPUT_COUNT};

use crate::comfort::WkFilter;
use crate::validate::within;
use crate::{Case, Error};

/// The most frequencies one response may have.
pub const MAX_POINTS: usize = 100_000;

/// The lowest and highest frequency `frf` may evaluate, Hz: far around ride dynamics (0.5–80 Hz),
/// and where the log-spaced grid and every gain stay finite.
pub const FREQUENCY_RANGE_HZ: (f64, f64) = (1e-3, 1e4);

/// Where and how densely a frequency response is evaluated (`frf:` in a configuration).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FrfSettings {
    /// Lowest frequency, Hz; > 0.
    pub min_hz: f64,
    /// Highest frequency, Hz; > `min_hz`.
    pub max_hz: f64,
    /// Number of frequencies, spaced evenly in log; 1 … 100000.
    pub points: usize,
    /// Where the road excites the car.
    pub input: FrfInput,
}

impl Default for FrfSettings {
    fn default() -> Self {
        Self {
            min_hz: 0.1,
            max_hz: 100.0,
            points: 400,
            input: FrfInput::Wheelbase,
        }
    }
}

impl FrfSettings {
    /// Checks the settings; errors name the key under `frf`.
    pub fn validate(&self) -> Result<(), Error> {
        let (low, high) = FREQUENCY_RANGE_HZ;
        let why = "a vehicle's response is studied from a thousandth of a hertz to ten kilohertz";
        within("frf.min_hz", self.min_hz, low, high, why)?;
        within("frf.max_hz", self.max_hz, low, high, why)?;
        if self.max_hz <= self.min_hz {
            return Err(Error::InvalidParameter {
                path: "frf.max_hz".into(),
                value: self.max_hz,
                expected: "a frequency in Hz above frf.min_hz",
            });
        }
        if self.points == 0 || self.points > MAX_POINTS {
            return Err(Error::InvalidParameter {
                path: "frf.points".into(),
                value: self.points as f64,
                expected: "a whole number from 1 to 100000",
            });
        }
        Ok(())
    }

    /// The frequencies, Hz.
    pub fn frequencies(&self) -> Vec<f64> {
        log_spaced(self.min_hz, self.max_hz, self.points)
    }
}

/// One case's frequency response: the gains at each of `frequencies` (Hz), or
/// [`Error::EquilibriumNotConverged`] when the case has no static equilibrium. A frequency that
/// hits an undamped resonance exactly gives non-finite gains there.
pub fn frequency_response(
    case: &Case,
    input: FrfInput,
    frequencies: &[f64],
) -> Result<Vec<Gains>, Error> {
    let car = case.controlled_model()?;
    let model = Linearised::of(&car)?;
    let wk = WkFilter::new();
    let track = case.track();
    Ok(frequencies
        .iter()
        .map(|&f| {
            gains(&model, &wk, f, input, &track)
                .unwrap_or([nalgebra::Complex::new(f64::NAN, f64::NAN); OUTPUT_COUNT])
        })
        .collect())
}
