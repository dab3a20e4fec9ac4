//! The `control` group of a case: which law drives the suspensions' dampers or actuators, and its
//! gains.

use serde::{Deserialize, Serialize};

use crate::validate::{join, positive, within};
use crate::Error;

/// The suspension's control law.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Law {
    /// The passive suspension of spec §3: the vehicle's own dampers, nothing controlled.
    #[default]
    Passive,
    /// Semi-active skyhook (Karnopp, Crosby and Harwood 1974): the damper follows a damper
    /// hooked to the sky, `c_sky · v_corner`, where it can.
    Skyhook,
    /// Semi-active groundhook (Valášek et al. 1997): the damper follows a damper hooked from the
    /// wheel to the ground, `−c_ground · v_wheel`, where it can.
    Groundhook,
    /// Semi-active hybrid (Ahmadian 2004): `alpha` of skyhook, `1 − alpha` of groundhook.
    Hybrid,
    /// Semi-active acceleration-driven damper (Savaresi, Silani and Bittanti 2005): hard while
    /// the body corner's acceleration and the suspension's extension rate share a sign.
    Add,
    /// Mixed skyhook–ADD (Savaresi and Spelta 2007): skyhook below the crossover frequency, ADD
    /// above it, chosen at each instant from the corner's acceleration and velocity.
    ShAdd,
    /// An active actuator per axle in parallel with the passive suspension,
    /// `F = −c_sky · v_corner`.
    ActiveSkyhook,
    /// An active actuator per axle, full-state feedback `u = −K (x − x₀)` from the Riccati
    /// equation of the model linearised at its static equilibrium.
    Lqr,
}

impl Law {
    /// Every law, in the order of the guide.
    pub const ALL: [Law; 8] = [
        Law::Passive,
        Law::Skyhook,
        Law::Groundhook,
        Law::Hybrid,
        Law::Add,
        Law::ShAdd,
        Law::ActiveSkyhook,
        Law::Lqr,
    ];

    /// The name used in configuration files and outputs.
    pub fn as_str(self) -> &'static str {
        match self {
            Law::Passive => "passive",
            Law::Skyhook => "skyhook",
            Law::Groundhook => "groundhook",
            Law::Hybrid => "hybrid",
            Law::Add => "add",
            Law::ShAdd => "sh_add",
            Law::ActiveSkyhook => "active_skyhook",
            Law::Lqr => "lqr",
        }
    }

    /// Whether the law sets a damper's coefficient between `c_min` and `c_max`.
    pub fn is_semi_active(self) -> bool {
        matches!(
            self,
            Law::Skyhook | Law::Groundhook | Law::Hybrid | Law::Add | Law::ShAdd
        )
    }

    /// Whether the law drives a force actuator.
    pub fn is_active(self) -> bool {
        matches!(self, Law::ActiveSkyhook | Law::Lqr)
    }
}

/// How a semi-active damper follows the force its law asks for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Switching {
    /// The coefficient that gives the asked-for force, clipped to `c_min … c_max`.
    #[default]
    Continuous,
    /// Two states: `c_max` while the law asks for a force the damper can give, `c_min` otherwise.
    OnOff,
}

/// The weights of the LQR's cost `∫ yᵀ W y + ρ uᵀ u dt`, each on the square of its output in SI
/// units (an absent weight is zero).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LqrWeights {
    /// On the seat's acceleration, per (m/s²)².
    pub seat_acc: f64,
    /// On the body's heave acceleration, per (m/s²)².
    pub body_acc: f64,
    /// On the body's pitch acceleration, per (rad/s²)².
    pub body_pitch_acc: f64,
    /// On each suspension's travel from static, per m².
    pub suspension_travel: f64,
    /// On each tyre's deflection from static, per m².
    pub tire_deflection: f64,
}

/// The LQR's cost.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LqrSettings {
    /// The outputs' weights `W`.
    pub weights: LqrWeights,
    /// `ρ`, the weight on each actuator force squared, per N²; > 0.
    pub force_weight: f64,
}

impl Default for LqrSettings {
    fn default() -> Self {
        Self {
            weights: LqrWeights::default(),
            force_weight: 1e-6,
        }
    }
}

/// The `control` group: the law and its gains. The default is the passive car.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Control {
    /// The law.
    pub law: Law,
    /// A semi-active damper's least coefficient, N·s/m; ≥ 0.
    pub c_min: f64,
    /// A semi-active damper's greatest coefficient, N·s/m; ≥ `c_min`.
    pub c_max: f64,
    /// The skyhook gain, N·s/m; ≥ 0.
    pub c_sky: f64,
    /// The groundhook gain, N·s/m; ≥ 0.
    pub c_ground: f64,
    /// The hybrid law's share of skyhook, 0 … 1.
    pub alpha: f64,
    /// SH-ADD's crossover `α / 2π`: skyhook where the corner's motion is slower, ADD where it is
    /// faster, Hz; > 0.
    pub crossover_hz: f64,
    /// How a semi-active damper follows its law (skyhook, groundhook and hybrid; ADD and SH-ADD
    /// are two-state by definition).
    pub switching: Switching,
    /// The active actuators' force limit, N; > 0 (absent: unlimited).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub force_max_n: Option<f64>,
    /// The LQR's cost.
    pub lqr: LqrSettings,
}

impl Default for Control {
    fn default() -> Self {
        Self {
            law: Law::Passive,
            c_min: 300.0,
            c_max: 4000.0,
            c_sky: 2500.0,
            c_ground: 1500.0,
            alpha: 0.5,
            crossover_hz: 2.0,
            switching: Switching::Continuous,
            force_max_n: None,
            lqr: LqrSettings::default(),
        }
    }
}

/// The greatest damper coefficient or gain halfcar accepts, N·s/m: a hundred times the stiffest
/// road car's damper.
pub const MAX_COEFFICIENT_N_S_M: f64 = 1e6;

/// Why a switching law is not linear, in words.
pub(crate) const SWITCHES: &str = "it switches its damper's coefficient with the motion";
/// Why a saturating actuator is not linear, in words.
pub(crate) const SATURATES: &str = "its actuators saturate at control.force_max_n";

impl Control {
    /// Why the closed loop is not linear where the model is (the frequency domain's condition),
    /// or `None` where it is.
    pub fn nonlinearity(&self) -> Option<&'static str> {
        if self.law.is_semi_active() {
            Some(SWITCHES)
        } else if self.law.is_active() && self.force_max_n.is_some() {
            Some(SATURATES)
        } else {
            None
        }
    }

    /// [`Error::NotLinear`] where the closed loop is not linear.
    pub fn check_linear(&self) -> Result<(), Error> {
        match self.nonlinearity() {
            Some(why) => Err(Error::NotLinear {
                law: self.law.as_str(),
                why,
            }),
            None => Ok(()),
        }
    }

    /// Whether this is the passive car at every default: a case that says nothing of control.
    pub fn is_default(&self) -> bool {
        *self == Control::default()
    }

    /// Checks every key; errors name the offending key by its dotted path under `prefix`.
    pub fn validate(&self, prefix: &str) -> Result<(), Error> {
        let coefficient = |key: &str, value: f64| {
            within(
                &join(prefix, key),
                value,
                0.0,
                MAX_COEFFICIENT_N_S_M,
                "a damper coefficient or gain from 0 to 1000000 N·s/m",
            )
        };
        coefficient("c_min", self.c_min)?;
        coefficient("c_max", self.c_max)?;
        coefficient("c_sky", self.c_sky)?;
        coefficient("c_ground", self.c_ground)?;
        if self.c_max < self.c_min {
            return Err(Error::InvalidParameter {
                path: join(prefix, "c_max"),
                value: self.c_max,
                expected: "a coefficient at least control.c_min",
            });
        }
        within(
            &join(prefix, "alpha"),
            self.alpha,
            0.0,
            1.0,
            "the share of skyhook in the hybrid law, from 0 (groundhook) to 1 (skyhook)",
        )?;
        positive(&join(prefix, "crossover_hz"), self.crossover_hz)?;
        if let Some(limit) = self.force_max_n {
            positive(&join(prefix, "force_max_n"), limit)?;
        }
        let lqr = join(prefix, "lqr");
        let weights = join(&lqr, "weights");
        let w = &self.lqr.weights;
        for (key, value) in [
            ("seat_acc", w.seat_acc),
            ("body_acc", w.body_acc),
            ("body_pitch_acc", w.body_pitch_acc),
            ("suspension_travel", w.suspension_travel),
            ("tire_deflection", w.tire_deflection),
        ] {
            within(
                &join(&weights, key),
                value,
                0.0,
                1e12,
                "a weight from 0 to 1e12",
            )?;
        }
        within(
            &join(&lqr, "force_weight"),
            self.lqr.force_weight,
            1e-15,
            1e6,
            "a weight on the force squared from 1e-15 to 1e6 per N²",
        )?;
        Ok(())
    }
}
