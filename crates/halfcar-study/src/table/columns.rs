//! The one list of `results.csv`'s result columns: each column's name, unit, words for figures,
//! kind, when it is present and how it is read off a ride. `results.csv`, `output.objective`, the
//! design study's objectives and constraints, the figures' labels and Python's
//! `simulate().metrics` all read this list; adding a metric is adding one entry.
//!
//! This file names nothing else of the crate, so that every module may read it.

use halfcar_core::comfort::ComfortMetrics;
use halfcar_core::control::{ActuatorMetrics, DamperMetrics};
use halfcar_core::metrics::StopContact;
use halfcar_core::Outcome;

/// What a column holds, and so what it may be used for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColumnKind {
    /// A value of the ride, lower better: what a study may rank battery positions by, and a
    /// design may minimise or constrain.
    Ride,
    /// The ISO 2631-1 comfort reaction in words ("not uncomfortable" … "extremely uncomfortable").
    ComfortLabel,
    /// The case's lumped geometry (CG, inertia, seat arm): an input, not a result of the ride.
    Geometry,
    /// A count of the integrator's work.
    SolverCount,
}

/// When a column is in `results.csv`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Presence {
    /// In every study.
    Always,
    /// When any case computes the ISO 2631-1 metrics (`metrics.iso2631: true`).
    Iso2631,
    /// When any case's suspension has a bump or rebound stop.
    EndStops,
    /// When any case's suspension is controlled (`control.law` other than `passive`).
    Control,
    /// When any case's law drives actuators (`active_skyhook`, `lqr`).
    Actuators,
}

/// Which optional groups of columns a study has.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ColumnGroups {
    /// The ISO 2631-1 metrics ([`Presence::Iso2631`]).
    pub iso2631: bool,
    /// The suspensions' stops ([`Presence::EndStops`]).
    pub end_stops: bool,
    /// The dampers of a controlled suspension ([`Presence::Control`]).
    pub control: bool,
    /// The actuators of an active one ([`Presence::Actuators`]).
    pub actuators: bool,
}

/// A value of one result column, as a ride gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ColumnValue {
    /// A real number; NaN where the case's method cannot compute it (an empty cell).
    Number(f64),
    /// A whole number.
    Count(u64),
    /// Words.
    Words(&'static str),
    /// Not computed for this ride (an ISO 2631-1 column of a case without `metrics.iso2631`).
    Absent,
}

/// One result column of `results.csv`.
#[derive(Clone, Copy, Debug)]
pub struct ResultColumn {
    /// The column's name, as `results.csv` heads it and `output.objective` names it.
    pub name: &'static str,
    /// Its unit, "" for a ratio or words.
    pub unit: &'static str,
    /// What it is, in the words a figure's axis uses ("seat acceleration RMS").
    pub words: &'static str,
    /// What it holds.
    pub kind: ColumnKind,
    /// When it is present.
    pub presence: Presence,
    /// Whether a spectral ride (`solver.method: spectral`) computes it: peaks, maxima, doses and
    /// lift-off times need a time history.
    pub spectral: bool,
    /// How it is read off a ride.
    pub value: fn(&Outcome) -> ColumnValue,
}

impl ResultColumn {
    /// Whether a study may rank battery positions by this column, or a design minimise or
    /// constrain it.
    pub fn is_rankable(&self) -> bool {
        self.kind == ColumnKind::Ride
    }
}

const fn column(
    name: &'static str,
    unit: &'static str,
    words: &'static str,
    kind: ColumnKind,
    presence: Presence,
    spectral: bool,
    value: fn(&Outcome) -> ColumnValue,
) -> ResultColumn {
    ResultColumn {
        name,
        unit,
        words,
        kind,
        presence,
        spectral,
        value,
    }
}

const fn ride(
    name: &'static str,
    unit: &'static str,
    words: &'static str,
    spectral: bool,
    value: fn(&Outcome) -> ColumnValue,
) -> ResultColumn {
    column(
        name,
        unit,
        words,
        ColumnKind::Ride,
        Presence::Always,
        spectral,
        value,
    )
}

/// A column of a suspension stop: a time-domain figure of the ride, present when a stop is.
const fn end_stop(
    name: &'static str,
    unit: &'static str,
    words: &'static str,
    value: fn(&Outcome) -> ColumnValue,
) -> ResultColumn {
    column(
        name,
        unit,
        words,
        ColumnKind::Ride,
        Presence::EndStops,
        false,
        value,
    )
}

const fn iso2631(
    name: &'static str,
    unit: &'static str,
    words: &'static str,
    kind: ColumnKind,
    spectral: bool,
    value: fn(&Outcome) -> ColumnValue,
) -> ResultColumn {
    column(name, unit, words, kind, Presence::Iso2631, spectral, value)
}

/// A column of a controlled suspension's dampers: a time-domain figure of the ride.
const fn damper(
    name: &'static str,
    unit: &'static str,
    words: &'static str,
    value: fn(&Outcome) -> ColumnValue,
) -> ResultColumn {
    column(
        name,
        unit,
        words,
        ColumnKind::Ride,
        Presence::Control,
        false,
        value,
    )
}

/// A column of an active suspension's actuators: a time-domain figure of the ride.
const fn actuator(
    name: &'static str,
    unit: &'static str,
    words: &'static str,
    value: fn(&Outcome) -> ColumnValue,
) -> ResultColumn {
    column(
        name,
        unit,
        words,
        ColumnKind::Ride,
        Presence::Actuators,
        false,
        value,
    )
}

/// A figure of one axle's damper.
fn damper_figure(metrics: &DamperMetrics, f: fn(&DamperMetrics) -> f64) -> ColumnValue {
    number(f(metrics))
}

/// A figure of one axle's actuator; empty for a law without one.
fn actuator_figure(
    metrics: Option<ActuatorMetrics>,
    f: fn(&ActuatorMetrics) -> f64,
) -> ColumnValue {
    metrics.map_or(ColumnValue::Number(f64::NAN), |m| number(f(&m)))
}

fn number(x: f64) -> ColumnValue {
    ColumnValue::Number(x)
}

/// A figure of a suspension stop; empty where the suspension has none.
fn stop(contact: Option<StopContact>, f: fn(&StopContact) -> f64) -> ColumnValue {
    contact.map_or(ColumnValue::Number(f64::NAN), |c| number(f(&c)))
}

/// An ISO 2631-1 metric of the ride, absent where the case did not compute them.
fn comfort(outcome: &Outcome, pick: fn(&ComfortMetrics) -> f64) -> ColumnValue {
    outcome
        .metrics
        .comfort
        .map_or(ColumnValue::Absent, |c| number(pick(&c)))
}

/// Every result column of `results.csv`, in the order it writes them after `status`.
pub const RESULT_COLUMNS: [ResultColumn; 41] = [
    ride(
        "seat_acc_rms_m_s2",
        "m/s²",
        "seat acceleration RMS",
        true,
        |o| number(o.metrics.seat_acc_rms_m_s2),
    ),
    ride(
        "seat_acc_peak_m_s2",
        "m/s²",
        "seat acceleration peak",
        false,
        |o| number(o.metrics.seat_acc_peak_m_s2),
    ),
    ride(
        "body_pitch_acc_rms_rad_s2",
        "rad/s²",
        "body pitch acceleration RMS",
        true,
        |o| number(o.metrics.chassis.body_pitch_acc_rms_rad_s2),
    ),
    ride(
        "front_suspension_travel_max_m",
        "m",
        "front suspension travel, largest",
        false,
        |o| number(o.metrics.chassis.front_suspension_travel_max_m),
    ),
    ride(
        "rear_suspension_travel_max_m",
        "m",
        "rear suspension travel, largest",
        false,
        |o| number(o.metrics.chassis.rear_suspension_travel_max_m),
    ),
    ride(
        "front_suspension_travel_rms_m",
        "m",
        "front suspension travel RMS",
        true,
        |o| number(o.metrics.chassis.front_suspension_travel_rms_m),
    ),
    ride(
        "rear_suspension_travel_rms_m",
        "m",
        "rear suspension travel RMS",
        true,
        |o| number(o.metrics.chassis.rear_suspension_travel_rms_m),
    ),
    ride(
        "front_tire_load_rms_ratio",
        "",
        "front dynamic tyre load RMS over static",
        true,
        |o| number(o.metrics.chassis.front_tire_load_rms_ratio),
    ),
    ride(
        "rear_tire_load_rms_ratio",
        "",
        "rear dynamic tyre load RMS over static",
        true,
        |o| number(o.metrics.chassis.rear_tire_load_rms_ratio),
    ),
    ride(
        "front_tire_lift_off_s",
        "s",
        "front tyre lift-off time",
        false,
        |o| number(o.metrics.chassis.front_tire_lift_off_s),
    ),
    ride(
        "rear_tire_lift_off_s",
        "s",
        "rear tyre lift-off time",
        false,
        |o| number(o.metrics.chassis.rear_tire_lift_off_s),
    ),
    ride(
        "battery_acc_rms_m_s2",
        "m/s²",
        "battery acceleration RMS",
        true,
        |o| number(o.metrics.chassis.battery_acc_rms_m_s2),
    ),
    ride(
        "battery_acc_peak_m_s2",
        "m/s²",
        "battery acceleration peak",
        false,
        |o| number(o.metrics.chassis.battery_acc_peak_m_s2),
    ),
    end_stop(
        "front_bump_stop_contact_s",
        "s",
        "time on the front bump stop",
        |o| stop(o.metrics.chassis.front_bump_stop, |s| s.contact_s),
    ),
    end_stop(
        "front_bump_stop_force_max_n",
        "N",
        "front bump stop force peak",
        |o| stop(o.metrics.chassis.front_bump_stop, |s| s.force_max_n),
    ),
    end_stop(
        "rear_bump_stop_contact_s",
        "s",
        "time on the rear bump stop",
        |o| stop(o.metrics.chassis.rear_bump_stop, |s| s.contact_s),
    ),
    end_stop(
        "rear_bump_stop_force_max_n",
        "N",
        "rear bump stop force peak",
        |o| stop(o.metrics.chassis.rear_bump_stop, |s| s.force_max_n),
    ),
    end_stop(
        "front_rebound_stop_contact_s",
        "s",
        "time on the front rebound stop",
        |o| stop(o.metrics.chassis.front_rebound_stop, |s| s.contact_s),
    ),
    end_stop(
        "front_rebound_stop_force_max_n",
        "N",
        "front rebound stop force peak",
        |o| stop(o.metrics.chassis.front_rebound_stop, |s| s.force_max_n),
    ),
    end_stop(
        "rear_rebound_stop_contact_s",
        "s",
        "time on the rear rebound stop",
        |o| stop(o.metrics.chassis.rear_rebound_stop, |s| s.contact_s),
    ),
    end_stop(
        "rear_rebound_stop_force_max_n",
        "N",
        "rear rebound stop force peak",
        |o| stop(o.metrics.chassis.rear_rebound_stop, |s| s.force_max_n),
    ),
    damper(
        "front_damper_force_rms_n",
        "N",
        "front damper force RMS",
        |o| damper_figure(&o.metrics.control.front_damper, |d| d.force_rms_n),
    ),
    damper(
        "front_damper_power_mean_w",
        "W",
        "front damper mean dissipated power",
        |o| damper_figure(&o.metrics.control.front_damper, |d| d.power_mean_w),
    ),
    damper(
        "rear_damper_force_rms_n",
        "N",
        "rear damper force RMS",
        |o| damper_figure(&o.metrics.control.rear_damper, |d| d.force_rms_n),
    ),
    damper(
        "rear_damper_power_mean_w",
        "W",
        "rear damper mean dissipated power",
        |o| damper_figure(&o.metrics.control.rear_damper, |d| d.power_mean_w),
    ),
    actuator(
        "front_actuator_force_max_n",
        "N",
        "front actuator force, largest",
        |o| actuator_figure(o.metrics.control.front_actuator, |a| a.force_max_n),
    ),
    actuator(
        "front_actuator_power_mean_w",
        "W",
        "front actuator mean power |F·v|",
        |o| actuator_figure(o.metrics.control.front_actuator, |a| a.power_mean_w),
    ),
    actuator(
        "front_actuator_power_peak_w",
        "W",
        "front actuator power peak",
        |o| actuator_figure(o.metrics.control.front_actuator, |a| a.power_peak_w),
    ),
    actuator(
        "rear_actuator_force_max_n",
        "N",
        "rear actuator force, largest",
        |o| actuator_figure(o.metrics.control.rear_actuator, |a| a.force_max_n),
    ),
    actuator(
        "rear_actuator_power_mean_w",
        "W",
        "rear actuator mean power |F·v|",
        |o| actuator_figure(o.metrics.control.rear_actuator, |a| a.power_mean_w),
    ),
    actuator(
        "rear_actuator_power_peak_w",
        "W",
        "rear actuator power peak",
        |o| actuator_figure(o.metrics.control.rear_actuator, |a| a.power_peak_w),
    ),
    column(
        "l_cg_m",
        "m",
        "body CG from the rear axle",
        ColumnKind::Geometry,
        Presence::Always,
        true,
        |o| number(o.body.cg_m),
    ),
    column(
        "pitch_inertia_kg_m2",
        "kg·m²",
        "body pitch inertia",
        ColumnKind::Geometry,
        Presence::Always,
        true,
        |o| number(o.body.pitch_inertia_kg_m2),
    ),
    column(
        "seat_arm_m",
        "m",
        "seat arm about the body CG",
        ColumnKind::Geometry,
        Presence::Always,
        true,
        |o| number(o.seat_arm_m),
    ),
    column(
        "solver_steps",
        "",
        "solver steps",
        ColumnKind::SolverCount,
        Presence::Always,
        true,
        |o| ColumnValue::Count(o.stats.steps),
    ),
    column(
        "rhs_evals",
        "",
        "right-hand-side evaluations",
        ColumnKind::SolverCount,
        Presence::Always,
        true,
        |o| ColumnValue::Count(o.stats.rhs_evals),
    ),
    iso2631(
        "seat_acc_wk_rms_m_s2",
        "m/s²",
        "Wk-weighted seat acceleration RMS",
        ColumnKind::Ride,
        true,
        |o| comfort(o, |c| c.wk_rms_m_s2),
    ),
    iso2631(
        "seat_vdv_m_s1_75",
        "m/s^1.75",
        "seat vibration dose value",
        ColumnKind::Ride,
        false,
        |o| comfort(o, |c| c.vdv_m_s1_75),
    ),
    iso2631(
        "seat_mtvv_m_s2",
        "m/s²",
        "seat MTVV",
        ColumnKind::Ride,
        false,
        |o| comfort(o, |c| c.mtvv_m_s2),
    ),
    iso2631(
        "seat_crest_factor",
        "",
        "seat crest factor",
        ColumnKind::Ride,
        false,
        |o| comfort(o, |c| c.crest_factor),
    ),
    iso2631(
        "comfort",
        "",
        "ISO 2631-1 comfort reaction",
        ColumnKind::ComfortLabel,
        true,
        |o| {
            o.metrics
                .comfort
                .map_or(ColumnValue::Absent, |c| ColumnValue::Words(c.comfort()))
        },
    ),
];

/// The column named `name`, if it is a result column.
pub fn result_column(name: &str) -> Option<&'static ResultColumn> {
    RESULT_COLUMNS.iter().find(|c| c.name == name)
}

/// The result columns present in a study with the optional `groups`.
pub fn present_columns(groups: ColumnGroups) -> impl Iterator<Item = &'static ResultColumn> {
    RESULT_COLUMNS.iter().filter(move |c| match c.presence {
        Presence::Always => true,
        Presence::Iso2631 => groups.iso2631,
        Presence::EndStops => groups.end_stops,
        Presence::Control => groups.control,
        Presence::Actuators => groups.actuators,
    })
}

/// The names of the result columns that are always present (`results.csv` without ISO 2631-1).
pub fn always_present_names() -> Vec<&'static str> {
    names_with(Presence::Always)
}

/// The names of the columns present as `presence` says.
pub fn names_with(presence: Presence) -> Vec<&'static str> {
    RESULT_COLUMNS
        .iter()
        .filter(|c| c.presence == presence)
        .map(|c| c.name)
        .collect()
}

/// The names of the columns of the suspensions' stops.
pub fn end_stop_names() -> Vec<&'static str> {
    names_with(Presence::EndStops)
}

/// The names of the ISO 2631-1 columns.
pub fn iso2631_names() -> Vec<&'static str> {
    names_with(Presence::Iso2631)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    #[test]
    fn every_column_has_one_entry_a_name_and_words() {
        let names: BTreeSet<_> = RESULT_COLUMNS.iter().map(|c| c.name).collect();
        assert_eq!(names.len(), RESULT_COLUMNS.len(), "a name is repeated");
        for c in &RESULT_COLUMNS {
            assert!(!c.words.is_empty(), "{} has no words", c.name);
            assert!(
                c.name
                    .chars()
                    .all(|ch| ch.is_ascii_lowercase() || ch.is_ascii_digit() || ch == '_'),
                "{} is not a plain column name",
                c.name
            );
        }
    }

    #[test]
    fn the_iso2631_columns_follow_the_ones_every_study_has() {
        let first_iso = RESULT_COLUMNS
            .iter()
            .position(|c| c.presence == Presence::Iso2631)
            .unwrap();
        assert!(RESULT_COLUMNS[first_iso..]
            .iter()
            .all(|c| c.presence == Presence::Iso2631));
    }
}
