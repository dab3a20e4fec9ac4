//! Modelling choices that are not vehicle parameters: the seat's lever arm, the tyre contact.

use serde::{Deserialize, Serialize};

/// How the seat's lever arm about the body CG is taken (spec §9).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SeatOffset {
    /// `d_S = x_seat − l_CG`: the seat stays where it is bolted (physical; the default).
    #[default]
    Signed,
    /// `d_S = |x_seat − l_CG|`: the published tables' convention, which mirrors the seat ahead of the
    /// CG whenever the CG lies ahead of it. For reproducing the thesis only.
    Thesis,
}

impl SeatOffset {
    /// Every mode.
    pub const ALL: [SeatOffset; 2] = [SeatOffset::Signed, SeatOffset::Thesis];

    /// The name used in configuration files and outputs.
    pub fn as_str(self) -> &'static str {
        match self {
            SeatOffset::Signed => "signed",
            SeatOffset::Thesis => "thesis",
        }
    }
}

/// How a tyre meets the road.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TireContact {
    /// The tyre spring and damper act in tension too (the thesis' model).
    #[default]
    Bilateral,
    /// A tyre can leave the road: its total force never becomes tensile.
    Unilateral,
}

impl TireContact {
    /// Every contact model.
    pub const ALL: [TireContact; 2] = [TireContact::Bilateral, TireContact::Unilateral];
}

/// Modelling choices that are not vehicle parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModelOptions {
    /// Seat lever-arm convention (spec §9).
    pub seat_offset: SeatOffset,
    /// Whether the in-wheel motors' rotating unbalance excites the motors (spec §4).
    pub motor_unbalance: bool,
    /// Whether a tyre may leave the road.
    pub tire_contact: TireContact,
    /// `false` drops every cubic spring and damper term and takes `sin θ ≈ θ`, `cos θ ≈ 1`: the
    /// linear half-car of the earlier literature. Sweeping `[true, false]` shows what the
    /// nonlinearity changes.
    pub nonlinear: bool,
    /// Accept springs whose negative cubic term softens them to zero stiffness within the study's
    /// reach (off by default: such a spring snaps through, which is rarely what was meant).
    pub allow_softening: bool,
}

impl Default for ModelOptions {
    fn default() -> Self {
        Self {
            seat_offset: SeatOffset::Signed,
            motor_unbalance: true,
            tire_contact: TireContact::Bilateral,
            nonlinear: true,
            allow_softening: false,
        }
    }
}
