//! Frequency response functions of the linearised half-car: each ride output's complex gain per
//! metre of road height, with the rear axle seeing the front's track `τ = l / V` later.

use nalgebra::{Complex, SVector};
use serde::{Deserialize, Serialize};

use crate::comfort::WkFilter;
use crate::frequency::linearised::{input, pair, Linearised};
use crate::model::dof;
use crate::road::{sinc, Footprints};

/// How one road reaches both tyres at one speed: the rear axle's lag `τ = l / V` and each tyre's
/// contact patch, whose mean over the road passes a frequency `f` with gain `sinc(f T)`
/// (`T = L / V`: the rectangular footprint's transfer function, `sinc(L/λ)`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Track {
    /// The rear axle's lag `τ`, s.
    pub delay_s: f64,
    /// Each tyre's patch, s of travel.
    pub footprints: Footprints,
}

/// Where the road excites the car.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrfInput {
    /// Both axles over one track: the rear sees the front's road `τ = l / V` later
    /// (`z_R = z_F e^{−jωτ}`); gains per metre at the front tyre.
    #[default]
    Wheelbase,
    /// The front tyre alone (the rear road flat); no speed enters but through the tyre's
    /// contact patch, whose gain is `sinc(f L / V)`.
    Front,
    /// The rear tyre alone (the front road flat); gains per metre at the rear tyre.
    Rear,
}

impl FrfInput {
    /// Every input.
    pub const ALL: [FrfInput; 3] = [FrfInput::Wheelbase, FrfInput::Front, FrfInput::Rear];

    /// The name used in configuration files.
    pub fn as_str(self) -> &'static str {
        match self {
            FrfInput::Wheelbase => "wheelbase",
            FrfInput::Front => "front",
            FrfInput::Rear => "rear",
        }
    }

    /// The road input amplitude `u = (z_R, z_F, ż_R, ż_F)` under the tyres for a unit road
    /// height at angular frequency `omega`: the rear's lag `τ` of `track` (used by
    /// [`FrfInput::Wheelbase`]) and each patch's gain `sinc(f T)` (exactly 1 for a point).
    pub fn amplitude(self, omega: f64, track: &Track) -> SVector<Complex<f64>, 4> {
        let f = omega / (2.0 * std::f64::consts::PI);
        let Footprints { front_s, rear_s } = track.footprints;
        let (rear_gain, front_gain) = (sinc(f * rear_s), sinc(f * front_s));
        let (rear, front) = match self {
            FrfInput::Wheelbase => (
                Complex::from_polar(rear_gain, -omega * track.delay_s),
                Complex::new(front_gain, 0.0),
            ),
            FrfInput::Front => (Complex::new(0.0, 0.0), Complex::new(front_gain, 0.0)),
            FrfInput::Rear => (Complex::new(rear_gain, 0.0), Complex::new(0.0, 0.0)),
        };
        let jw = Complex::new(0.0, omega);
        let mut u = SVector::<Complex<f64>, 4>::zeros();
        u[input::REAR_HEIGHT] = rear;
        u[input::FRONT_HEIGHT] = front;
        u[input::REAR_RATE] = jw * rear;
        u[input::FRONT_RATE] = jw * front;
        u
    }
}

/// The ride outputs of a frequency response, in the order of [`FRF_OUTPUTS`].
pub const OUTPUT_COUNT: usize = 9;

/// Each output's name (the `frf.csv` column stem) and the unit of its gain per metre of road.
pub const FRF_OUTPUTS: [(&str, &str); OUTPUT_COUNT] = [
    ("seat_acc", "1/s²"),
    ("seat_acc_wk", "1/s²"),
    ("body_acc", "1/s²"),
    ("body_pitch_acc", "rad/(s²·m)"),
    ("front_suspension_travel", "m/m"),
    ("rear_suspension_travel", "m/m"),
    ("front_tire_load", "N/m"),
    ("rear_tire_load", "N/m"),
    ("battery_acc", "1/s²"),
];

/// The complex gains of every output at one frequency.
pub type Gains = [Complex<f64>; OUTPUT_COUNT];

/// The steady response of every ride output to a unit road height at frequency `f_hz`:
/// - `seat_acc`, `body_acc`, `body_pitch_acc`: `jω` times the velocity's amplitude;
/// - `seat_acc_wk`: `seat_acc` through the ISO 2631-1 Wk weighting;
/// - suspension travel: the deflection `δ_S − δ_S0` (spec §3, positive in extension);
/// - tyre load: the dynamic load on the road `−(f_T − f_T0)` (positive pressing the road);
/// - `battery_acc`: the body's acceleration at the battery, `body_acc − (l_Bat − l_CG) cos θ₀ ·
///   body_pitch_acc`.
///
/// `None` where `jω` is an eigenvalue of the model (an undamped resonance).
pub fn gains(
    model: &Linearised,
    wk: &WkFilter,
    f_hz: f64,
    source: FrfInput,
    track: &Track,
) -> Option<Gains> {
    let omega = 2.0 * std::f64::consts::PI * f_hz;
    let u = source.amplitude(omega, track);
    let x = model.response(omega, &u)?;
    Some(outputs(model, wk, f_hz, &x, &u))
}

/// The ride outputs of [`gains`] for the state amplitude `x` under road input `u` at `f_hz`.
pub fn outputs(
    model: &Linearised,
    wk: &WkFilter,
    f_hz: f64,
    x: &SVector<Complex<f64>, 14>,
    u: &SVector<Complex<f64>, 4>,
) -> Gains {
    let jw = Complex::new(0.0, 2.0 * std::f64::consts::PI * f_hz);
    let acceleration = |coordinate: usize| jw * x[dof::VELOCITY + coordinate];
    let deflection = |row: usize| {
        (0..7).fold(Complex::new(0.0, 0.0), |sum, j| {
            sum + x[j] * model.deflection_gradient[(row, j)]
        })
    };
    let tire_load = |axle: usize, row: usize, unsprung: usize, height: usize, rate: usize| {
        let delta = deflection(row) - u[height];
        let delta_rate = x[dof::VELOCITY + unsprung] - u[rate];
        -(delta * model.tire_stiffness[axle] + delta_rate * model.tire_damping[axle])
    };
    let seat = acceleration(dof::SEAT);
    let body = acceleration(dof::BODY);
    let pitch = acceleration(dof::PITCH);
    [
        seat,
        seat * wk.response(f_hz),
        body,
        pitch,
        deflection(pair::FRONT_SUSPENSION),
        deflection(pair::REAR_SUSPENSION),
        tire_load(
            1,
            pair::FRONT_TIRE,
            dof::FRONT_UNSPRUNG,
            input::FRONT_HEIGHT,
            input::FRONT_RATE,
        ),
        tire_load(
            0,
            pair::REAR_TIRE,
            dof::REAR_UNSPRUNG,
            input::REAR_HEIGHT,
            input::REAR_RATE,
        ),
        body - pitch * model.battery_arm,
    ]
}

/// `points` frequencies spaced evenly in log from `min_hz` to `max_hz` (both included; one
/// point is `min_hz`).
pub fn log_spaced(min_hz: f64, max_hz: f64, points: usize) -> Vec<f64> {
    if points <= 1 {
        return vec![min_hz];
    }
    let ratio = (max_hz / min_hz).ln() / (points - 1) as f64;
    (0..points)
        .map(|i| {
            if i + 1 == points {
                max_hz
            } else {
                min_hz * (ratio * i as f64).exp()
            }
        })
        .collect()
}
