//! `battery_fds.csv`, the battery's fatigue damage and extreme response spectra case by case, and
//! the duty cycle's damage against a qualification test in `position_mean.csv`.

use std::sync::Arc;

use halfcar_core::fatigue::{psd_spectrum, FatigueOptions, FatigueSpectrum};

use crate::config::battery_duty::{BatteryDuty, CycleLength, TestProfile};
use crate::config::Study;
use crate::table::position_mean::position_members;
use crate::table::{axis_columns, case_axis_cells, Cell, Table};

/// Standard gravity, m/s²: a test profile's g²/Hz in (m/s²)²/Hz.
const STANDARD_GRAVITY: f64 = 9.806_65;

/// Each case's spectra, `None` where the case failed or has none.
pub type Spectra = [Option<Arc<FatigueSpectrum>>];

/// The columns of `battery_fds.csv`: the swept keys, then `f0_hz`, `fds`, `ers_m_s2`.
pub fn battery_fds_columns(study: &Study) -> Vec<String> {
    let mut columns = axis_columns(study, 0..study.axes().len());
    columns.extend(["f0_hz", "fds", "ers_m_s2"].map(String::from));
    columns
}

/// `battery_fds.csv`: one row per case and natural frequency, a failed case's rows left out.
pub fn battery_fds_table(study: &Study, spectra: &Spectra) -> Table {
    let mut rows = Vec::new();
    for (flat, spectrum) in spectra.iter().enumerate() {
        let Some(spectrum) = spectrum else { continue };
        let keys = case_axis_cells(study, 0..study.axes().len(), flat);
        for p in &spectrum.points {
            let mut row = keys.clone();
            row.extend([p.f0_hz, p.fds, p.ers_m_s2].map(Cell::Number));
            rows.push(row);
        }
    }
    Table {
        columns: battery_fds_columns(study),
        rows,
    }
}

/// The fatigue damage spectrum of `test` over its duration, on the oscillators of `options`
/// (the narrow-band path, as the standards' PSDs are Gaussian).
pub fn test_spectrum(options: &FatigueOptions, test: &TestProfile) -> FatigueSpectrum {
    let band = test.band_hz();
    let knots: Vec<f64> = test.points.iter().map(|p| p.0).collect();
    let g2 = STANDARD_GRAVITY * STANDARD_GRAVITY;
    psd_spectrum(options, band, &knots, &[], test.duration_h * 3600.0, |f| {
        g2 * test.psd_g2_hz(f)
    })
}

/// The life's share of case `flat`, in seconds: its weighted share of the cycle's hours, or of
/// its kilometres at the case's speed.
fn life_seconds(study: &Study, flat: usize, cycle: CycleLength, share: f64) -> f64 {
    match cycle {
        CycleLength::Hours(h) => share * h * 3600.0,
        CycleLength::Kilometres(km) => share * km * 1000.0 / study.case(flat).speed_m_s(),
    }
}

/// The life's fatigue damage spectrum of a duty cycle of `members` (cases with their weights):
/// each case's spectrum scaled from its ride to its share of the life (its weight over the
/// members'). `None` where a member has no spectrum (it failed).
pub fn life_spectrum<'a>(
    study: &Study,
    duty: &BatteryDuty,
    members: &[(usize, f64)],
    spectrum_of: impl Fn(usize) -> Option<&'a FatigueSpectrum>,
) -> Option<Vec<f64>> {
    let total: f64 = members.iter().map(|m| m.1).sum();
    let mut life: Option<Vec<f64>> = None;
    for &(flat, w) in members {
        let spectrum = spectrum_of(flat)?;
        let seconds = life_seconds(study, flat, duty.cycle, w / total);
        let scale = seconds / spectrum.duration_s;
        let life = life.get_or_insert_with(|| vec![0.0; spectrum.points.len()]);
        if life.len() != spectrum.points.len() {
            return None;
        }
        for (d, p) in life.iter_mut().zip(&spectrum.points) {
            *d += scale * p.fds;
        }
    }
    life
}

/// The duty cycle's fatigue damage spectrum of each `position_mean.csv` row. `None` for a row
/// with a failed case.
pub fn cycle_spectra(
    study: &Study,
    duty: &BatteryDuty,
    spectra: &Spectra,
) -> Option<Vec<Option<Vec<f64>>>> {
    let rows = position_members(study)?;
    Some(
        rows.iter()
            .map(|members| {
                life_spectrum(study, duty, members, |flat| spectra.get(flat)?.as_deref())
            })
            .collect(),
    )
}

/// What a life's spectrum comes to against a test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Damage {
    /// The largest of the life's FDS over `f0`.
    pub fds_max: f64,
    /// Against the test, when there is one: the worst ratio of the life's FDS to the test's over
    /// the oscillators within the test's band, where it is (Hz), and whether the test covers the
    /// life at every oscillator, in its band and out. The ratio is `None` where the test's FDS is
    /// nil at the worst oscillator.
    pub against_test: Option<(Option<f64>, f64, bool)>,
}

/// [`Damage`] of `life` (on the oscillators `frequencies`) against `test`, the test profile's
/// spectrum ([`test_spectrum`]) and band.
pub fn damage(
    life: &[f64],
    frequencies: &[f64],
    test: Option<(&FatigueSpectrum, (f64, f64))>,
) -> Damage {
    let fds_max = life.iter().copied().fold(0.0, f64::max);
    let against_test = test.and_then(|(test, (low, high))| {
        let ratio_at = |k: usize| -> f64 {
            let t = test.points[k].fds;
            if t > 0.0 {
                life[k] / t
            } else {
                f64::INFINITY
            }
        };
        let (worst, ratio) = (0..life.len())
            .filter(|&k| (low..=high).contains(&frequencies[k]))
            .map(|k| (k, ratio_at(k)))
            .max_by(|a, b| a.1.total_cmp(&b.1))?;
        let covers = (0..life.len()).all(|k| ratio_at(k) <= 1.0);
        Some((
            ratio.is_finite().then_some(ratio),
            frequencies[worst],
            covers,
        ))
    });
    Damage {
        fds_max,
        against_test,
    }
}

/// The duty-cycle columns a design may minimise or constrain (`halfcar optimize`): the largest
/// life FDS, and with a test the worst ratio to it.
pub const DESIGN_DAMAGE_COLUMNS: [&str; 2] = ["battery_fds_max", "battery_damage_ratio"];

/// Whether `column` is a duty-cycle damage column ([`DESIGN_DAMAGE_COLUMNS`]) and, if so, why
/// `study` cannot compute it (`Some(Some(reason))`) or that it can (`Some(None)`).
pub fn damage_column_refusal(study: &Study, column: &str) -> Option<Option<String>> {
    if !DESIGN_DAMAGE_COLUMNS.contains(&column) {
        return None;
    }
    Some(match &study.battery_duty {
        None => Some(format!(
            "`{column}` is the duty cycle's battery damage, computed with `metrics: {{battery_fds: {{}}}}`; add that to the configuration"
        )),
        Some(duty) if duty.test.is_none() && column == "battery_damage_ratio" => Some(format!(
            "`{column}` compares the duty cycle with a vibration test; name one in `metrics.battery_fds.test: {{file: test.csv, duration_h: 8}}`"
        )),
        Some(_) => None,
    })
}

/// The value of the damage column `column` of a [`Damage`].
pub fn damage_value(column: &str, damage: &Damage) -> Option<f64> {
    match column {
        "battery_fds_max" => Some(damage.fds_max),
        "battery_damage_ratio" => damage.against_test?.0,
        _ => None,
    }
}

/// The columns [`add_damage`] appends to `position_mean.csv`.
pub fn damage_columns(duty: &BatteryDuty) -> Vec<&'static str> {
    let mut columns = vec!["battery_fds_max"];
    if duty.test.is_some() {
        columns.extend([
            "battery_damage_ratio",
            "battery_test_equivalent_h",
            "battery_damage_worst_f0_hz",
            "battery_test_covers",
        ]);
    }
    columns
}

/// Appends the duty cycle's damage to `position_mean.csv` (`table`, as
/// [`crate::table::position_mean`] built it): the largest life FDS over `f0`
/// (`battery_fds_max`) and, with a test, the worst ratio of the life's FDS to the test's over the
/// oscillators within the test's band (`battery_damage_ratio`, at
/// `battery_damage_worst_f0_hz`), the hours the test must run to cover the life there
/// (`battery_test_equivalent_h` = its duration × the ratio) and whether the test covers the
/// life at every oscillator, in its band and out (`battery_test_covers`).
pub fn add_damage(table: &mut Table, study: &Study, spectra: &Spectra) {
    let (Some(duty), Some(options)) = (
        study.battery_duty.as_ref(),
        study.first_case().metrics.battery_fds.as_ref(),
    ) else {
        return;
    };
    let Some(cycles) = cycle_spectra(study, duty, spectra) else {
        return;
    };
    let test = duty.test.as_ref().map(|t| (t, test_spectrum(options, t)));
    table
        .columns
        .extend(damage_columns(duty).into_iter().map(String::from));
    let frequencies = options.frequencies();
    for (row, life) in table.rows.iter_mut().zip(&cycles) {
        let Some(life) = life else {
            row.extend(damage_columns(duty).iter().map(|_| Cell::Empty));
            continue;
        };
        let found = damage(
            life,
            &frequencies,
            test.as_ref().map(|(profile, t)| (t, profile.band_hz())),
        );
        row.push(Cell::Number(found.fds_max));
        if let Some((profile, _)) = &test {
            match found.against_test {
                Some((Some(ratio), worst, covers)) => row.extend([
                    Cell::Number(ratio),
                    Cell::Number(profile.duration_h * ratio),
                    Cell::Number(worst),
                    Cell::Bool(covers),
                ]),
                Some((None, worst, _)) => row.extend([
                    Cell::Empty,
                    Cell::Empty,
                    Cell::Number(worst),
                    Cell::Bool(false),
                ]),
                None => row.extend([Cell::Empty, Cell::Empty, Cell::Empty, Cell::Bool(false)]),
            }
        }
    }
}
