//! The battery's fatigue spectra from Python: a study's `battery_fds.csv` and `position_mean.csv`
//! with the duty cycle's damage, and the spectra of any acceleration, sampled or as a PSD.

use halfcar_core::fatigue::{psd_spectrum, FatigueOptions, FatigueSpectrum, TimeDomainFatigue};
use halfcar_core::sweep::Control;
use halfcar_study::summary::Summary;
use halfcar_study::sweep::{sweep, watched, Finished, Watch};
use halfcar_study::table::battery_fds::{add_damage, battery_fds_table};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::columns;
use crate::errors::Error;

/// `(f0_hz, fds, ers_m_s2, duration_s)` as arrays and a number.
type SpectrumArrays<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    f64,
);

/// `(f_min_hz, f_max_hz, points, q, b, k, c)`, as `metrics.battery_fds` names them.
type Settings = (f64, f64, usize, f64, f64, f64, f64);

fn options(settings: Settings) -> Result<FatigueOptions, Error> {
    let (f_min_hz, f_max_hz, points, q, b, k, c) = settings;
    let options = FatigueOptions {
        f_min_hz,
        f_max_hz,
        points,
        q,
        b,
        k,
        c,
    };
    options
        .validate("")
        .map_err(|e| Error::Argument(e.to_string()))?;
    Ok(options)
}

fn arrays(py: Python<'_>, spectrum: FatigueSpectrum) -> SpectrumArrays<'_> {
    let column = |pick: fn(&halfcar_core::fatigue::FatiguePoint) -> f64| {
        PyArray1::from_vec(py, spectrum.points.iter().map(pick).collect())
    };
    (
        column(|p| p.f0_hz),
        column(|p| p.fds),
        column(|p| p.ers_m_s2),
        spectrum.duration_s,
    )
}

/// The spectra of the acceleration `a` (m/s²) sampled at times `t` (s, increasing), linear
/// between samples (GIL released), for the oscillators and law of `settings`.
#[pyfunction]
pub fn fatigue_of_history<'py>(
    py: Python<'py>,
    t: PyReadonlyArray1<'py, f64>,
    a: PyReadonlyArray1<'py, f64>,
    settings: Settings,
) -> Result<SpectrumArrays<'py>, Error> {
    let options = options(settings)?;
    let (t, a) = (t.as_array().to_vec(), a.as_array().to_vec());
    if t.len() != a.len() {
        return Err(Error::Argument(format!(
            "t and a must be as long as each other, not {} and {}",
            t.len(),
            a.len()
        )));
    }
    if t.iter().chain(&a).any(|x| !x.is_finite()) || t.windows(2).any(|w| w[1] <= w[0]) {
        return Err(Error::Argument(
            "t must increase and every value of t and a be finite".into(),
        ));
    }
    let spectrum = py.detach(|| {
        let mut fatigue = TimeDomainFatigue::new(&options);
        for (&t, &a) in t.iter().zip(&a) {
            fatigue.add(t, a);
        }
        fatigue.finish()
    });
    Ok(arrays(py, spectrum))
}

/// The spectra of a Gaussian acceleration of one-sided PSD `psd` ((m/s²)²/Hz) at `frequency`
/// (Hz, increasing; straight lines between the points in log-log, 0 outside them) lasting
/// `duration_s` (the narrow-band path), for the oscillators and law of `settings`.
#[pyfunction]
pub fn fatigue_of_psd<'py>(
    py: Python<'py>,
    frequency: PyReadonlyArray1<'py, f64>,
    psd: PyReadonlyArray1<'py, f64>,
    duration_s: f64,
    settings: Settings,
) -> Result<SpectrumArrays<'py>, Error> {
    let options = options(settings)?;
    let (f, g) = (frequency.as_array().to_vec(), psd.as_array().to_vec());
    if f.len() != g.len() || f.len() < 2 {
        return Err(Error::Argument(
            "frequency and psd must be as long as each other, with at least two points".into(),
        ));
    }
    if f.iter().chain(&g).any(|x| !(x.is_finite() && *x > 0.0))
        || f.windows(2).any(|w| w[1] <= w[0])
        || !(duration_s.is_finite() && duration_s > 0.0)
    {
        return Err(Error::Argument(
            "frequency must increase, every frequency and PSD value be above 0, and duration_s be above 0".into(),
        ));
    }
    let profile = halfcar_study::config::battery_duty::TestProfile {
        file: String::new(),
        points: f.iter().copied().zip(g.iter().copied()).collect(),
        duration_h: duration_s / 3600.0,
    };
    let spectrum = py.detach(|| {
        psd_spectrum(&options, profile.band_hz(), &f, &[], duration_s, |x| {
            profile.psd_g2_hz(x)
        })
    });
    Ok(arrays(py, spectrum))
}

/// `battery_fds.csv`, `position_mean.csv` with the damage, and the failed cases.
pub(crate) type BatteryTables<'py> = (
    Bound<'py, PyDict>,
    Option<Bound<'py, PyDict>>,
    Vec<(usize, String, String)>,
);

/// `Study.battery_fds`: every case of `study` ridden with the battery's fatigue spectra, GIL
/// released; `check_signals` is called between cases (Ctrl-C raises KeyboardInterrupt).
pub(crate) fn battery_tables<'py>(
    py: Python<'py>,
    study: &halfcar_study::Study,
    check_signals: &(dyn Fn() -> Result<(), Error> + Sync),
    threads: Option<usize>,
) -> Result<BatteryTables<'py>, Error> {
    {
        if study.battery_duty.is_none() {
            return Err(Error::Unsuitable(format!(
                "{}: the battery's fatigue spectrum is not asked for; add `metrics: {{battery_fds: {{}}}}` to the configuration",
                study.source_name
            )));
        }
        let n = study.case_count();
        let mut spectra = vec![None; n];
        let mut rms = vec![None; n];
        let objective = halfcar_study::objective::objective_index(study);
        let mut failures = Vec::new();
        let control = Control::new();
        py.detach(|| -> Result<(), Error> {
            let mut sink = |finished: Finished| -> Result<(), Error> {
                rms[finished.case] = objective.and_then(|j| finished.row.get(j)?.as_f64());
                spectra[finished.case] = finished.fatigue;
                failures.extend(finished.failure);
                Ok(())
            };
            let mut poll = |_: usize, _: usize| check_signals();
            sweep(
                study,
                0..n,
                threads,
                &control,
                Watch {
                    poll: &mut poll,
                    sink: &mut sink,
                },
            )?;
            Ok(())
        })?;
        let (table, mean) = py.detach(|| -> Result<_, Error> {
            let mut mean = watched(
                |stop| Summary::of(study, &rms, threads, stop).position_mean,
                &mut || check_signals(),
            )?;
            if let Some(mean) = mean.as_mut() {
                add_damage(mean, study, &spectra);
            }
            Ok((battery_fds_table(study, &spectra), mean))
        })?;
        let failures = failures
            .into_iter()
            .map(|f| (f.case, f.status.as_str().to_owned(), f.reason))
            .collect();
        Ok((
            columns(py, &table)?,
            mean.as_ref().map(|m| columns(py, m)).transpose()?,
            failures,
        ))
    }
}
