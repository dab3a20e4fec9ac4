//! The battery pack's vibration life: its fatigue damage spectrum (FDS) and extreme response
//! spectrum (ERS) after Lalanne (*Mechanical Vibration and Shock Analysis*, vol. 4 ch. 4 and
//! vol. 5 ch. 2–4).
//!
//! The pack's vertical acceleration `a(t)` is the base excitation of a family of linear
//! single-degree-of-freedom oscillators of natural frequency `f0` and quality factor `Q`; each
//! oscillator's relative displacement `z` stands for the stress in a part of the pack that
//! resonates at `f0` (`σ = K z`). With Basquin's law `N σ^b = C`:
//!
//! - time domain: `z(t)` is rainflow-counted (ASTM E1049-85 §5.4.4) and Miner's sum of its
//!   cycles is `FDS(f0) = K^b/C · Σ nᵢ (Δzᵢ/2)^b` (vol. 4 eq. 4.6, half cycles counted ½); the
//!   ERS is `ω0² max|z|`;
//! - from a spectrum: Rayleigh-distributed peaks of a narrow-band response (vol. 4 eq. 4.41),
//!   `FDS(f0) = K^b/C · n0⁺ T (√2 z_rms)^b Γ(1 + b/2)` with Rice's `n0⁺ = ż_rms / (2π z_rms)`,
//!   and `ERS(f0) = ω0² z_rms √(2 ln(n0⁺ T))` (vol. 3 eq. 7.34).
//!
//! With `K = C = 1` (the defaults) the spectrum is relative: it compares roads, battery
//! positions and test profiles, not lives.

mod narrow_band;
mod options;
mod oscillator;
pub mod rainflow;
mod spectrum;

pub use narrow_band::{narrow_band, psd_spectrum, Moments};
pub use options::{FatigueOptions, MAX_POINTS};
pub use oscillator::BaseExcitedOscillator;
pub use spectrum::{FatiguePoint, FatigueSpectrum, TimeDomainFatigue};
