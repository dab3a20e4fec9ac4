//! The reference of every configuration key (`halfcar keys`): its dotted name, unit, default,
//! allowed values and meaning. The keys and defaults come from the very structures the loader
//! fills (each serialised at its default), so the list cannot drift from what is read; the
//! units and words come from the table below, and a test holds the two together.

use halfcar_core::control::Control;
use halfcar_core::fatigue::FatigueOptions;
use halfcar_core::frequency::FrfSettings;
use halfcar_core::{Case, CrgRoad, Iso8608Road, ProfileRoad, Road, SineRoad, SineSquaredRoad};
use serde::Serialize;
use serde_json::Value;

use crate::config::road::ROAD_KINDS;
use crate::config::Output;

/// One configuration key.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct KeyReference {
    /// The dotted key, as in a configuration (`vehicle.battery.position_m`).
    pub key: String,
    /// The road kind it belongs to (`road.kind`), for the road's keys.
    pub road_kind: Option<&'static str>,
    /// Its unit (`m`, `N/m³`, …); empty for a number without one, a name or a switch.
    pub unit: &'static str,
    /// Its default value; `null` when it has none (an optional key).
    pub default: Value,
    /// The values it may take, in words.
    pub allowed: &'static str,
    /// What it sets.
    pub description: String,
}

/// A key's unit, allowed values and meaning.
pub struct Words {
    /// Its unit; empty for none.
    pub unit: &'static str,
    /// The values it may take, in words.
    pub allowed: &'static str,
    /// What it sets.
    pub description: &'static str,
}

const fn words(unit: &'static str, allowed: &'static str, description: &'static str) -> Words {
    Words {
        unit,
        allowed,
        description,
    }
}

/// The words of every key but the springs' and dampers' terms (composed below), by dotted key;
/// `AXLE` stands for `front` and `rear`. Road keys are `road.<kind>.<key>` here.
const TABLE: &[(&str, Words)] = &[
    ("vehicle.wheelbase_m", words("m", "> 0", "wheelbase `l`; every position is measured from the rear axle, forward positive")),
    ("vehicle.gravity_m_s2", words("m/s²", "≥ 0", "gravitational acceleration")),
    ("vehicle.chassis.mass_kg", words("kg", "0.001 … 1000000", "chassis mass (the body without the battery)")),
    ("vehicle.chassis.cg_m", words("m", "finite", "chassis centre of gravity, from the rear axle")),
    ("vehicle.chassis.pitch_inertia_kg_m2", words("kg·m²", "> 0", "chassis pitch inertia about its own centre of gravity")),
    ("vehicle.battery.mass_kg", words("kg", "0.001 … 1000000", "battery pack mass")),
    ("vehicle.battery.position_m", words("m", "within a wheelbase of the axles", "battery centre of gravity from the rear axle: the design variable, usually swept (it may lie outside the wheelbase)")),
    ("vehicle.battery.pitch_inertia_kg_m2", words("kg·m²", "≥ 0", "battery pitch inertia about its own centre of gravity")),
    ("vehicle.seat.mass_kg", words("kg", "0.001 … 1000000", "driver and seat mass")),
    ("vehicle.seat.position_m", words("m", "within a wheelbase of the axles", "seat position from the rear axle")),
    ("vehicle.AXLE.unsprung_mass_kg", words("kg", "0.001 … 1000000", "AXLE unsprung mass (axle, wheel)")),
    ("vehicle.AXLE.tire.diameter_m", words("m", "> 0", "AXLE tyre rolling diameter: the wheel's, and the motor's unbalance, rotation speed")),
    ("vehicle.AXLE.suspension.bump_stop.clearance_m", words("m", "0 … 1, required with the group", "AXLE bump stop (off unless given): free compression from the static position before it is met")),
    ("vehicle.AXLE.suspension.bump_stop.stiffness_n_m", words("N/mⁿ", "> 0, required with the group", "AXLE bump stop: k of its force k (compression − clearance)ⁿ (N/m for exponent 1)")),
    ("vehicle.AXLE.suspension.bump_stop.exponent", words("", "1 … 4", "AXLE bump stop: n of its force, 1 for a linear stop")),
    ("vehicle.AXLE.suspension.rebound_stop.clearance_m", words("m", "0 … 1, required with the group", "AXLE rebound stop (off unless given): free extension from the static position before it is met")),
    ("vehicle.AXLE.suspension.rebound_stop.stiffness_n_m", words("N/mⁿ", "> 0, required with the group", "AXLE rebound stop: k of its force k (extension − clearance)ⁿ (N/m for exponent 1)")),
    ("vehicle.AXLE.suspension.rebound_stop.exponent", words("", "1 … 4", "AXLE rebound stop: n of its force, 1 for a linear stop")),
    ("vehicle.AXLE.tire.footprint_m", words("m", "0 … 1", "AXLE tyre contact patch length L along the road: the tyre feels the road's mean over it (gain sinc(L/λ)); 0 is the thesis' point contact")),
    ("vehicle.AXLE.tire.enveloping", words("", "`average`", "how the AXLE tyre's patch feels the road: `average`, the profile's mean over the patch")),
    ("vehicle.AXLE.motor.mass_kg", words("kg", "0.001 … 1000000", "AXLE in-wheel motor mass, on its isolator")),
    ("vehicle.AXLE.motor.unbalance_mass_kg", words("kg", "≥ 0", "AXLE motor's unbalanced rotating mass")),
    ("vehicle.AXLE.motor.eccentricity_m", words("m", "≥ 0", "AXLE motor's unbalance eccentricity")),
    ("model.seat_offset", words("", "`signed`, `thesis`", "the seat's lever arm about the body CG: `signed` x_seat − l_CG (physical), `thesis` its absolute value (reproduces the published tables)")),
    ("model.motor_unbalance", words("", "`true`, `false`", "whether the motors' rotating unbalance excites them")),
    ("model.tire_contact", words("", "`bilateral`, `unilateral`", "`unilateral`: a tyre can leave the road (no tension)")),
    ("model.nonlinear", words("", "`true`, `false`", "`false`: the linear half-car (no cubic terms, sin θ ≈ θ)")),
    ("model.allow_softening", words("", "`true`, `false`", "accept a negative cubic term that softens a spring to zero stiffness within the study's reach")),
    ("road.kind", words("", "`sine_squared`, `sine`, `iso8608`, `profile`, `crg`; `external` for an FMU", "the road; the keys below belong to one kind each (`external`, which `halfcar fmu` alone takes, has none: the FMU's inputs give the road)")),
    ("road.name", words("", "text", "label of the road in the results; required for each road of a road list")),
    ("road.sine_squared.height_m", words("m", "finite", "obstacle height h")),
    ("road.sine_squared.count", words("", "whole number ≥ 1", "number N of back-to-back sin² obstacles")),
    ("road.sine_squared.obstacle_length_m", words("m", "> 0", "length of the section with obstacles (each is L_o / N long)")),
    ("road.sine_squared.length_m", words("m", "0.01 … 10000000", "road length, flat after the obstacles; the case lasts length / speed")),
    ("road.sine.amplitude_m", words("m", "finite", "sinusoid amplitude A")),
    ("road.sine.wavelength_m", words("m", "> 0", "sinusoid wavelength λ")),
    ("road.sine.length_m", words("m", "0.01 … 10000000", "road length; the case lasts length / speed")),
    ("road.iso8608.class", words("", "A … H", "ISO 8608 class; the displacement PSD is the class's geometric mean at 0.1 cycles/m, slope −2")),
    ("road.iso8608.seed", words("", "whole number ≥ 0", "seed of the random phases: the same road on every machine")),
    ("road.iso8608.length_m", words("m", "> 0, ≤ 100000", "road length")),
    ("road.iso8608.band_min_cycles_per_m", words("cycles/m", "> 0", "lowest spatial frequency of the road")),
    ("road.iso8608.band_max_cycles_per_m", words("cycles/m", "> band_min, < 50", "highest spatial frequency of the road")),
    ("road.iso8608.fade_in_m", words("m", "≥ 0", "distance over which the profile is faded in from level")),
    ("road.profile.file", words("", "a CSV path", "measured profile, header `x_m,height_m`; relative to the configuration's folder")),
    ("road.profile.length_m", words("m", "0.01 … 10000000", "how much of the profile to drive (all of it when left out)")),
    ("road.crg.file", words("", "a .crg path", "ASAM OpenCRG surface (LRFI, LDFI, KRBI or KDBI); relative to the configuration's folder")),
    ("road.crg.v_m", words("m", "within the surface's long sections", "lateral offset of the cut from the reference line, positive to the left")),
    ("road.crg.length_m", words("m", "0.01 … 10000000", "how much of the cut to drive (all of it when left out)")),
    ("speed_kmh", words("km/h", "> 0, ≤ 400", "forward speed V")),
    ("solver.method", words("", "`rk4`, `dopri5`, `tsit5`, `vern6`, `spectral`", "`rk4` fixed step (the thesis'), adaptive `dopri5` Dormand–Prince 5(4), `tsit5` Tsitouras 5(4), `vern6` Verner 6(5) (the default when only `rtol` or `atol` is given), `spectral` the RMS from an ISO 8608 road's spectrum on the linearised model")),
    ("solver.step_s", words("s", "> 0", "RK4 step")),
    ("solver.rtol", words("", "> 0", "relative tolerance of the adaptive methods")),
    ("solver.atol", words("", "> 0", "absolute tolerance of the adaptive methods (in each state's unit)")),
    ("solver.max_steps", words("", "whole number ≥ 1", "step budget of the adaptive methods, accepted and rejected steps (RK4's steps are known before it runs: at most ten billion)")),
    ("control.law", words("", "`passive`, `skyhook`, `groundhook`, `hybrid`, `add`, `sh_add`, `active_skyhook`, `lqr`", "the suspensions' control: `passive` the vehicle's own dampers; semi-active (each suspension damper replaced by one whose coefficient the law sets within c_min … c_max) `skyhook`, `groundhook`, `hybrid`, `add` (acceleration-driven), `sh_add` (skyhook below the crossover, ADD above); active (an actuator per axle in parallel with the passive suspension) `active_skyhook` F = −c_sky v_corner, `lqr` full-state feedback")),
    ("control.c_min", words("N·s/m", "0 … 1000000, ≤ c_max", "a semi-active damper's least coefficient")),
    ("control.c_max", words("N·s/m", "0 … 1000000, ≥ c_min", "a semi-active damper's greatest coefficient")),
    ("control.c_sky", words("N·s/m", "0 … 1000000", "the skyhook gain: the damper hooked from the body corner to the sky (semi-active `skyhook`, `hybrid`, and `active_skyhook`)")),
    ("control.c_ground", words("N·s/m", "0 … 1000000", "the groundhook gain: the damper hooked from the wheel to the ground (`groundhook`, `hybrid`)")),
    ("control.alpha", words("", "0 … 1", "the hybrid law's share of skyhook (1 − alpha of groundhook)")),
    ("control.crossover_hz", words("Hz", "> 0", "SH-ADD's crossover α/2π: skyhook where the corner moves slower, ADD where faster")),
    ("control.switching", words("", "`continuous`, `on_off`", "how a skyhook, groundhook or hybrid damper follows its law: the coefficient giving the asked-for force, clipped, or two states c_max/c_min (ADD and SH-ADD are two-state)")),
    ("control.force_max_n", words("N", "> 0; absent: unlimited", "the active actuators' force limit (a saturating law is not linear: no frf, no spectral method)")),
    ("control.lqr.weights.seat_acc", words("1/(m/s²)²", "0 … 1e12", "the LQR's weight on the seat's acceleration squared")),
    ("control.lqr.weights.body_acc", words("1/(m/s²)²", "0 … 1e12", "the LQR's weight on the body's heave acceleration squared")),
    ("control.lqr.weights.body_pitch_acc", words("1/(rad/s²)²", "0 … 1e12", "the LQR's weight on the body's pitch acceleration squared")),
    ("control.lqr.weights.suspension_travel", words("1/m²", "0 … 1e12", "the LQR's weight on each suspension's travel from static, squared")),
    ("control.lqr.weights.tire_deflection", words("1/m²", "0 … 1e12", "the LQR's weight on each tyre's deflection from static, squared")),
    ("control.lqr.force_weight", words("1/N²", "1e-15 … 1e6", "ρ: the LQR's weight on each actuator force squared")),
    ("metrics.iso2631", words("", "`true`, `false`", "add the ISO 2631-1 columns: Wk-weighted RMS, VDV, MTVV, crest factor, comfort label")),
    ("metrics.battery_fds.f_min_hz", words("Hz", "> 0", "lowest natural frequency of the battery's fatigue damage spectrum (`battery_fds.csv`; `metrics.battery_fds: {}` asks for it with every default)")),
    ("metrics.battery_fds.f_max_hz", words("Hz", "≥ f_min_hz, ≤ 100000", "highest natural frequency of the spectrum")),
    ("metrics.battery_fds.points", words("", "1 … 2000", "oscillators, evenly spaced in log")),
    ("metrics.battery_fds.q", words("", "> 0.5, ≤ 10000", "the oscillators' quality factor Q = 1/(2ξ)")),
    ("metrics.battery_fds.b", words("", "> 0, ≤ 100", "Basquin exponent b of the pack's material (N σ^b = C)")),
    ("metrics.battery_fds.k", words("stress per m", "> 0", "K: the stress per metre of the oscillator's relative displacement (σ = K z); 1 for a relative spectrum")),
    ("metrics.battery_fds.c", words("", "> 0", "Basquin constant C; 1 for a relative spectrum")),
    ("output.dir", words("", "a folder", "where the command line writes (`--out` overrides it); relative to the working directory")),
    ("output.time_history", words("", "`true`, `false`", "also write the time history: history.csv and history.svg for a single case; for a sweep history/case-0001.csv, … (numbered as the rows of results.csv) and history/index.csv")),
    ("output.history_every_s", words("s", "≥ 0", "least time between two rows of a history, thinning it (0: every output point)")),
    ("output.objective", words("", "a ride column of results.csv (the ISO 2631-1 ones with metrics.iso2631)", "the column optimum.csv, the refinement, position_mean.csv and the figures minimise: `seat_acc_rms_m_s2` (the thesis'), `seat_acc_wk_rms_m_s2`, `body_pitch_acc_rms_rad_s2`, a suspension travel or a tyre load ratio, …")),
    ("output.figures", words("", "`true`, `false`", "draw the SVG figures next to the CSV files")),
    ("output.refine_optimum", words("", "`true`, `false`", "refine each optimum between grid points to a millimetre, trial positions four at a time (`battery_opt_refined_m`)")),
    ("frf.min_hz", words("Hz", "0.001 … 10000", "lowest frequency of `halfcar frf`")),
    ("frf.max_hz", words("Hz", "> min_hz, ≤ 10000", "highest frequency of `halfcar frf`")),
    ("frf.points", words("", "1 … 100000", "number of frequencies, evenly spaced in log")),
    ("frf.input", words("", "`wheelbase`, `front`, `rear`", "`wheelbase`: both axles over one track, the rear l / V later; `front` or `rear`: that axle alone")),
];

/// The spring–damper pairs whose linear and cubic terms are keys, by the path before the term.
const ELEMENTS: &[(&str, &str)] = &[
    ("vehicle.seat", "seat"),
    ("vehicle.AXLE.suspension", "AXLE suspension"),
    ("vehicle.AXLE.tire", "AXLE tyre"),
    ("vehicle.AXLE.motor.isolator", "AXLE motor isolator"),
];

/// The terms of a Duffing spring and a cubic damper (spec §3: `f = k δ + k₃ δ³`, `g = c v + c₃ v³`),
/// with the unit and range the vehicle's validation holds each to.
const TERMS: &[(&str, &str, &str, &str)] = &[
    ("spring.linear", "N/m", "> 0", "spring, linear stiffness k"),
    (
        "spring.cubic",
        "N/m³",
        "finite (a softening one is checked against the study's reach)",
        "spring, cubic stiffness k₃",
    ),
    (
        "damper.linear",
        "N·s/m",
        "≥ 0",
        "damper, linear coefficient c",
    ),
    (
        "damper.cubic",
        "N·s³/m³",
        "≥ 0",
        "damper, cubic coefficient c₃",
    ),
];

/// The road kinds' defaults, in [`ROAD_KINDS`] order.
fn default_roads() -> [Road; 5] {
    [
        Road::SineSquared(SineSquaredRoad::default()),
        Road::Sine(SineRoad::default()),
        Road::Iso8608(Iso8608Road::default()),
        Road::Profile(ProfileRoad::default()),
        Road::Crg(CrgRoad::default()),
    ]
}

/// The keys of the groups that shape a study rather than a case — `weights`, `zip` and the
/// `design:` search and the `sensitivity:` study (read by halfcar-design, whose tests hold this list to its own) — with their
/// defaults as JSON (empty: no default). `<key>` and `<column>` stand for a configuration key or
/// a `results.csv` column.
pub const STUDY_KEYS: &[(&str, &str, Words)] = &[
    ("weights.<key>", "", words("", "a list of numbers ≥ 0, one per swept value", "weight of each value of the swept `<key>` in the means over the sweep (`position_mean.csv`, a design's aggregate); keys without weights count alike")),
    ("metrics.battery_fds.duration_h", "1", words("h", "> 0", "hours of driving the battery's life holds, each road (or speed) its share by `weights`; scales each case's fatigue spectrum from its ride to its share (or give `distance_km`)")),
    ("metrics.battery_fds.distance_km", "", words("km", "> 0", "… or the life as kilometres, each road its share of the distance at its speed")),
    ("metrics.battery_fds.test.file", "", words("", "a CSV of `frequency_hz,psd_g2_hz` rows, log-log between them", "the vibration test the pack is qualified by; adds `battery_damage_ratio`, `battery_test_equivalent_h`, `battery_damage_worst_f0_hz` and `battery_test_covers` to position_mean.csv")),
    ("metrics.battery_fds.test.duration_h", "", words("h", "> 0", "how long the test runs (per axis; the vertical one is compared)")),
    ("zip", "", words("", "a list of lists of swept keys", "keys swept together, value by value, instead of every combination")),
    ("design.variables.<key>.min", "", words("the key's", "a number below `max`, valid for the key", "least value of the design variable `<key>`: any numeric key that is not swept")),
    ("design.variables.<key>.max", "", words("the key's", "a number above `min`, valid for the key", "greatest value of the design variable `<key>`")),
    ("design.objectives", "", words("", "a list of ride columns of `results.csv`", "what the search minimises: one gives a constrained optimum, several a Pareto front")),
    ("design.constraints.<column>.max", "", words("the column's", "a number", "the `results.csv` column `<column>`, aggregated as the objectives are, must stay at most this")),
    ("design.constraints.<column>.min", "", words("the column's", "a number", "… or at least this")),
    ("design.aggregate", "\"mean\"", words("", "`mean`, `max`", "how a design's cases are combined: the weighted mean or the worst case")),
    ("design.method", "\"auto\"", words("", "`auto`, `brent`, `nelder-mead`, `nsga2`", "the search; `auto`: Brent for one objective of one variable, Nelder–Mead for one of several, NSGA-II for several objectives")),
    ("design.seed", "1", words("", "0 … 4294967295", "seed of NSGA-II's random numbers")),
    ("design.population", "40", words("", "even, 4 … 2000", "NSGA-II's population")),
    ("design.generations", "25", words("", "1 … 100000, with population × (generations + 1) ≤ 100000", "NSGA-II's generations")),
    ("design.scan_points", "17", words("", "3 … 100000", "evenly spaced designs a one-variable search scans before Brent's method refines the best")),
    ("design.iterations", "150", words("", "1 … 100000", "Nelder–Mead's iterations")),
    ("design.uncertain.<key>", "", words("the key's", "a factor as `sensitivity.factors` takes it: `min` and `max`, or a distribution", "a key that varies as production and use make it vary: every design rides the same uncertain samples of it (a robust design)")),
    ("design.robust.samples", "32", words("", "2 … 1024, with population × samples ≤ 100000", "uncertain samples each design rides (the first points of a scrambled Sobol' sequence seeded by `design.seed`)")),
    ("design.robust.statistic", "\"mean\"", words("", "`mean`, `p90`, `p95`", "what is minimised of each objective over the uncertain samples; a constraint holds for the same statistic of its worst case (its lower tail, p10 or p5, under a `min`)")),
    ("sensitivity.method", "\"sobol\"", words("", "`sobol`, `morris`, `monte_carlo`", "what `halfcar sensitivity` estimates: Sobol indices (Saltelli's sampling), Morris screening, or the outputs' spread")),
    ("sensitivity.factors.<key>.min", "", words("the key's", "a number below `max`, valid for the key", "least value of the factor `<key>` (uniform between `min` and `max`; Morris needs these bounds)")),
    ("sensitivity.factors.<key>.max", "", words("the key's", "a number above `min`, valid for the key", "greatest value of the factor `<key>`")),
    ("sensitivity.factors.<key>.distribution", "\"uniform\"", words("", "`uniform` (`min`, `max`), `normal` (`mean`, `sd`), `lognormal` (`mu`, `sigma`)", "how the factor `<key>` varies (Sobol and Monte Carlo)")),
    ("sensitivity.factors.<key>.mean", "", words("the key's", "a number", "mean of a `normal` factor")),
    ("sensitivity.factors.<key>.sd", "", words("the key's", "a number > 0", "standard deviation of a `normal` factor")),
    ("sensitivity.factors.<key>.mu", "", words("", "a number", "mean of the logarithm of a `lognormal` factor (its median is e^mu)")),
    ("sensitivity.factors.<key>.sigma", "", words("", "a number > 0", "standard deviation of the logarithm of a `lognormal` factor")),
    ("sensitivity.factors.road.seed.realisations", "", words("", "2 … 100000", "the ISO 8608 road's seed as a factor: realisations 0 … n−1, equally likely")),
    ("sensitivity.samples", "1024", words("", "1 … 65536; a power of 2 for Sobol", "base samples N: Sobol rides N·(D+2) designs (N·(2D+2) with `second_order`), Monte Carlo N")),
    ("sensitivity.second_order", "false", words("", "true or false", "also estimate the second-order Sobol indices (`sensitivity_s2.csv`)")),
    ("sensitivity.levels", "4", words("", "even, 2 … 100", "levels of the Morris grid")),
    ("sensitivity.trajectories", "20", words("", "2 … 100000", "Morris trajectories: (D+1) designs each")),
    ("sensitivity.seed", "1", words("", "0 … 4294967295", "seed of the scrambled Sobol' points, the Morris trajectories and the bootstrap")),
    ("sensitivity.bootstrap", "100", words("", "0 … 100000", "bootstrap resamples of the confidence intervals (0: none)")),
    ("sensitivity.confidence", "0.95", words("", "above 0, below 1", "level of the confidence intervals")),
    ("sensitivity.outputs", "", words("", "a list of ride columns of `results.csv`", "the outputs whose sensitivity is estimated")),
    ("sensitivity.aggregate", "\"mean\"", words("", "`mean`, `max`", "how a sample's cases (the sweep's duty cycle) are combined, as `design.aggregate`")),
];

/// Keys that a road kind reads but leaves out of its defaults (optional, or no longer set).
const OPTIONAL_ROAD_KEYS: &[(&str, &str)] = &[("profile", "length_m"), ("crg", "length_m")];

/// Every configuration key, in the order of a configuration: vehicle, model, road (each kind's
/// keys after `road.kind` and `road.name`), speed, solver, metrics, output, frf, then the study's
/// own groups ([`STUDY_KEYS`]).
pub fn key_reference() -> Vec<KeyReference> {
    let mut keys = Vec::new();
    let case = serde_json::to_value(Case::default()).unwrap_or_default();
    let settings = [
        (
            "output",
            serde_json::to_value(Output::default()).unwrap_or_default(),
        ),
        (
            "frf",
            serde_json::to_value(FrfSettings::default()).unwrap_or_default(),
        ),
    ];
    let mut leaves = Vec::new();
    if let Value::Object(map) = &case {
        for (key, value) in map {
            if key == "road" {
                leaves.push(("road.kind".to_owned(), None, Value::from("sine_squared")));
                leaves.push(("road.name".to_owned(), None, Value::Null));
                for (kind, road) in ROAD_KINDS.iter().zip(default_roads()) {
                    let mut road_leaves = Vec::new();
                    flatten(
                        "road",
                        &serde_json::to_value(road).unwrap_or_default(),
                        &mut road_leaves,
                    );
                    for (k, v) in road_leaves {
                        if k != "road.kind" && k != "road.name" {
                            leaves.push((k, Some(*kind), v));
                        }
                    }
                    for (_, key) in OPTIONAL_ROAD_KEYS.iter().filter(|(k, _)| k == kind) {
                        leaves.push((format!("road.{key}"), Some(*kind), Value::Null));
                    }
                }
            } else {
                let mut flat = Vec::new();
                flatten(key, value, &mut flat);
                for (k, v) in flat {
                    if k.ends_with(".suspension.bump_stop")
                        || k.ends_with(".suspension.rebound_stop")
                    {
                        // Off by default; given, a stop needs its clearance and stiffness.
                        for (key, default) in [
                            ("clearance_m", Value::Null),
                            ("stiffness_n_m", Value::Null),
                            ("exponent", Value::from(1.0)),
                        ] {
                            leaves.push((format!("{k}.{key}"), None, default));
                        }
                    } else if k == "metrics.battery_fds" {
                        // Off by default; its keys at the defaults `metrics.battery_fds: {}` takes.
                        let mut fds = Vec::new();
                        flatten(
                            &k,
                            &serde_json::to_value(FatigueOptions::default()).unwrap_or_default(),
                            &mut fds,
                        );
                        leaves.extend(fds.into_iter().map(|(k, v)| (k, None, v)));
                    } else {
                        leaves.push((k, None, v));
                    }
                }
            }
        }
    }
    // The passive car leaves `control` out of its serialised form: its keys at their defaults.
    let mut control = Vec::new();
    flatten(
        "control",
        &serde_json::to_value(Control::default()).unwrap_or_default(),
        &mut control,
    );
    leaves.extend(control.into_iter().map(|(k, v)| (k, None, v)));
    leaves.push(("control.force_max_n".to_owned(), None, Value::Null));
    for (name, value) in &settings {
        let mut flat = Vec::new();
        flatten(name, value, &mut flat);
        leaves.extend(flat.into_iter().map(|(k, v)| (k, None, v)));
    }
    for (key, road_kind, default) in leaves {
        let (unit, allowed, description) = words_of(&key, road_kind);
        keys.push(KeyReference {
            key,
            road_kind,
            unit,
            default,
            allowed,
            description,
        });
    }
    for (key, default, words) in STUDY_KEYS {
        keys.push(KeyReference {
            key: (*key).to_owned(),
            road_kind: None,
            unit: words.unit,
            default: serde_json::from_str(default).unwrap_or(Value::Null),
            allowed: words.allowed,
            description: words.description.to_owned(),
        });
    }
    keys
}

/// The unit of the configuration key `key` (dotted, as swept: `road.amplitude_m`), empty for a
/// key without one or not known.
pub fn unit_of(key: &str) -> &'static str {
    let (unit, _, _) = words_of(key, None);
    if !unit.is_empty() || !key.starts_with("road.") {
        return unit;
    }
    ROAD_KINDS
        .iter()
        .map(|kind| words_of(key, Some(kind)).0)
        .find(|u| !u.is_empty())
        .unwrap_or("")
}

/// The leaves of `value` under `prefix`, as dotted keys.
fn flatten(prefix: &str, value: &Value, out: &mut Vec<(String, Value)>) {
    match value {
        Value::Object(map) => {
            for (k, v) in map {
                flatten(&format!("{prefix}.{k}"), v, out);
            }
        }
        leaf => out.push((prefix.to_owned(), leaf.clone())),
    }
}

/// The unit, allowed values and description of `key`; empty words for a key the table lacks
/// (which the tests refuse).
fn words_of(key: &str, road_kind: Option<&str>) -> (&'static str, &'static str, String) {
    let (pattern, axle) = match key.split('.').nth(1) {
        Some(axle @ ("front" | "rear")) if key.starts_with("vehicle.") => {
            (key.replacen(&format!(".{axle}."), ".AXLE.", 1), axle)
        }
        _ => (key.to_owned(), ""),
    };
    let pattern = match road_kind {
        Some(kind) => pattern.replacen("road.", &format!("road.{kind}."), 1),
        None => pattern,
    };
    for &(element, name) in ELEMENTS {
        for &(term, unit, allowed, what) in TERMS {
            if pattern == format!("{element}.{term}") {
                return (
                    unit,
                    allowed,
                    format!("{} {what}", name.replace("AXLE", axle)),
                );
            }
        }
    }
    TABLE
        .iter()
        .find(|(k, _)| *k == pattern)
        .map(|(_, w)| (w.unit, w.allowed, w.description.replace("AXLE", axle)))
        .or_else(|| {
            STUDY_KEYS
                .iter()
                .find(|(k, _, _)| *k == pattern)
                .map(|(_, _, w)| (w.unit, w.allowed, w.description.to_owned()))
        })
        .unwrap_or(("", "", String::new()))
}

/// The reference as a Markdown table (what `halfcar keys` prints and the guide's docs/configuration.md holds).
pub fn markdown(keys: &[KeyReference]) -> String {
    let mut text =
        String::from("| key | unit | default | allowed | what it sets |\n|---|---|---|---|---|\n");
    for k in keys {
        let key = match k.road_kind {
            Some(kind) => format!("`{}` (`kind: {kind}`)", k.key),
            None => format!("`{}`", k.key),
        };
        let default = match &k.default {
            Value::Null => "—".to_owned(),
            Value::String(s) if s.is_empty() => "—".to_owned(),
            Value::String(s) => format!("`{s}`"),
            other => format!("`{other}`"),
        };
        text.push_str(&format!(
            "| {key} | {} | {default} | {} | {} |\n",
            k.unit, k.allowed, k.description
        ));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Study;

    #[test]
    fn a_swept_key_has_the_unit_of_its_reference() {
        assert_eq!(unit_of("speed_kmh"), "km/h");
        assert_eq!(unit_of("road.amplitude_m"), "m");
        assert_eq!(unit_of("road.class"), "");
        assert_eq!(unit_of("vehicle.rear.suspension.spring.linear"), "N/m");
        assert_eq!(
            unit_of("vehicle.front.motor.isolator.damper.cubic"),
            "N·s³/m³"
        );
        assert_eq!(unit_of("no.such.key"), "");
        for k in key_reference() {
            assert_eq!(unit_of(&k.key), k.unit, "{}", k.key);
        }
    }

    #[test]
    fn every_key_has_a_unit_or_allowed_values_and_a_description() {
        let keys = key_reference();
        assert!(keys.len() > 80, "{}", keys.len());
        for k in &keys {
            assert!(!k.description.is_empty(), "`{}` has no description", k.key);
            assert!(
                !k.allowed.is_empty(),
                "`{}` says nothing of its values",
                k.key
            );
        }
    }

    #[test]
    fn every_entry_of_the_table_is_a_key_the_loader_has() {
        let keys = key_reference();
        let listed: Vec<String> = keys
            .iter()
            .map(|k| match k.road_kind {
                Some(kind) => k.key.replacen("road.", &format!("road.{kind}."), 1),
                None => k.key.clone(),
            })
            .collect();
        for (entry, _) in TABLE {
            let found = ["front", "rear"]
                .iter()
                .any(|axle| listed.contains(&entry.replace("AXLE", axle)));
            assert!(
                found,
                "the table describes `{entry}`, which no configuration has"
            );
        }
    }

    #[test]
    fn the_loader_accepts_every_key_at_its_default() {
        let dir = std::env::temp_dir().join(format!("halfcar-keys-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let profile = dir.join("profile.csv");
        std::fs::write(&profile, "x_m,height_m\n0,0\n10,0.01\n").unwrap();
        let crg = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../tests/data/crg/sine-LRFI.crg");
        // Each key set on its own (with its road kind, and the file that kind needs), at its
        // default or, for an optional key, at a valid value.
        // The study's own groups are not a case's keys: halfcar-design's tests load those.
        let case_keys = key_reference()
            .into_iter()
            .filter(|k| !STUDY_KEYS.iter().any(|(key, _, _)| *key == k.key));
        for k in case_keys {
            let value = match (k.key.as_str(), &k.default) {
                ("road.name", _) => Value::from("a road"),
                ("road.length_m", Value::Null) => Value::from(5.0),
                ("road.file", _) => Value::Null,
                (key, Value::Null) if key.ends_with("stop.clearance_m") => Value::from(0.07),
                (key, Value::Null) if key.ends_with("stop.stiffness_n_m") => Value::from(1e5),
                ("control.force_max_n", Value::Null) => Value::from(2000.0),
                (_, Value::Null) => panic!("`{}` has no default and no value to try", k.key),
                (_, v) => v.clone(),
            };
            let mut path: Vec<&str> = k.key.split('.').collect();
            let leaf = path.pop().unwrap();
            let mut node = serde_json::json!({ leaf: value });
            match k.road_kind {
                Some("profile") => node["file"] = Value::from(profile.display().to_string()),
                Some("crg") => node["file"] = Value::from(crg.display().to_string()),
                _ => {}
            }
            // A stop is given with its clearance and stiffness, which it has no default for.
            if path.last().is_some_and(|p| p.ends_with("_stop")) {
                for (required, value) in [("clearance_m", 0.07), ("stiffness_n_m", 1e5)] {
                    if node.get(required).is_none() {
                        node[required] = Value::from(value);
                    }
                }
            }
            if let Some(kind) = k.road_kind {
                node["kind"] = Value::from(kind);
            }
            for part in path.iter().rev() {
                node = serde_json::json!({ *part: node });
            }
            let text = serde_json::to_string(&node).unwrap();
            if let Err(e) = Study::from_yaml(&text, "<key>") {
                panic!("`{}` in {text}: {e}", k.key);
            }
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}
