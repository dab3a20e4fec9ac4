//! `halfcar sensitivity`: the configuration's `sensitivity:` factors sampled, every sample ridden
//! over its sweep as a duty cycle and kept in `samples.csv` as the study goes (the checkpoint
//! `--resume` continues from), then the indices or spreads in `sensitivity.csv`,
//! `sensitivity_s2.csv` or `uncertainty.csv`, their figures and `run.json`.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use anyhow::Context;
use halfcar_design::sensitivity::analysis::failed_samples;
use halfcar_design::sensitivity::ride::resumable;
use halfcar_design::sensitivity::table::{
    samples_table, second_order_table, sensitivity_table, uncertainty_table,
};
use halfcar_design::sensitivity::{analyse, ride, samples, Analysis, Samples};
use halfcar_design::{Evaluated, SensitivitySettings};
use halfcar_study::sweep::pool;
use halfcar_study::Study;

use crate::commands::{
    cannot_resume, exit, output_dir, resumed_designs, stop_on_signal, CommandError, SweepOptions,
};
use crate::output::design_memo::{Checkpoint, Checkpointing};
use crate::output::directory::SAMPLES_MEMO;
use crate::output::{figures, progress, run_json, write};

/// Every sample ridden, rewritten atomically after each batch.
pub const SAMPLES: &str = "samples.csv";

/// Runs the sensitivity study of `options.config`; returns the exit status.
pub fn sensitivity(options: SweepOptions) -> Result<u8, CommandError> {
    let study = halfcar_design::checked(Study::from_file(&options.config)?)?;
    let settings = SensitivitySettings::of(&study)?;
    let keep: &[&str] = if options.resume {
        &[SAMPLES, SAMPLES_MEMO]
    } else {
        &[]
    };
    let taken = output_dir(&study, options.out.as_deref(), keep)?;
    let (dir, key) = (taken.path.clone(), taken.key);
    let fingerprint = halfcar_design::sensitivity::ride::fingerprint(&study, &settings);
    let drawn = samples(&settings);
    let (previous, resumed_hash) = if options.resume {
        previous_samples(&dir, &study, &settings, &drawn, &fingerprint)?
    } else {
        (Vec::new(), None)
    };
    let resumed = previous.len();
    let saving = Checkpointing::new(
        Checkpoint::new(fingerprint, resumed_hash),
        dir.join(SAMPLES),
    );

    let control = stop_on_signal();
    let start = Instant::now();
    let workers = pool(options.threads).map_err(|e| CommandError::Other(e.into()))?;
    let threads = workers.current_num_threads();
    let remaining = drawn.values.len() - resumed;
    let bar = progress::bar(remaining * study.case_count(), options.quiet);
    let ridden = AtomicUsize::new(0);
    let on_case = || {
        let n = ridden.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(bar) = &bar {
            bar.set_position(n as u64);
        }
    };
    let on_batch = |evaluated: &[Evaluated]| saving.keep(&samples_table(&settings, evaluated));
    let done = workers.install(|| {
        ride(
            &study, &settings, &drawn, previous, &control, &on_case, &on_batch,
        )
    });
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let samples_path = saving.path().to_path_buf();
    saving.finish(&samples_table(&settings, &done.evaluated))?;
    if done.stopped {
        eprintln!(
            "halfcar: interrupted after {} of {} samples; they are kept in {}. Continue with: halfcar sensitivity --config {}{} --resume",
            done.evaluated.len(),
            drawn.values.len(),
            samples_path.display(),
            options.config.display(),
            if key == "--out" { format!(" --out {}", dir.display()) } else { String::new() }
        );
        return Ok(exit::INTERRUPTED);
    }
    let analysis = analyse(&settings, &drawn, &done.evaluated);
    let failed = failed_samples(&done.evaluated);
    write_outputs(
        &dir,
        &study,
        &settings,
        &drawn,
        &done.evaluated,
        &analysis,
        threads,
        resumed,
        start,
    )
    .with_context(|| format!("cannot write the study's results to {}", dir.display()))?;
    if failed > 0 {
        let first = done
            .evaluated
            .iter()
            .find_map(|e| e.first_failure.clone())
            .unwrap_or_else(|| "a case that failed when the study first ran".into());
        eprintln!(
            "halfcar: {failed} of {} samples did not ride their whole duty cycle (the first failed in {first}); {}",
            done.evaluated.len(),
            if matches!(analysis, Analysis::MonteCarlo { .. }) {
                "the spreads are over the samples that rode"
            } else {
                "the indices of an output with a failed sample are left empty"
            }
        );
        return Ok(exit::FAILED_CASES);
    }
    if !options.quiet {
        print_summary(&settings, &analysis, drawn.values.len(), &dir);
    }
    Ok(exit::OK)
}

/// The samples of an interrupted study in `dir` that are this study's first ones, with the hash
/// of their file; refused when written for another configuration or edited since.
fn previous_samples(
    dir: &Path,
    study: &Study,
    settings: &SensitivitySettings,
    drawn: &Samples,
    fingerprint: &str,
) -> Result<(Vec<Evaluated>, Option<String>), CommandError> {
    let (read, hash) = resumed_designs(
        dir,
        SAMPLES,
        study,
        &settings.as_design(),
        fingerprint,
        "other factors or outputs",
    )?;
    let kept = resumable(drawn, &read);
    if kept < read.len() {
        return Err(cannot_resume(
            study,
            &dir.join(SAMPLES),
            &format!("its sample {} is not the study's own", kept + 1),
        ));
    }
    Ok((read, Some(hash)))
}

#[allow(clippy::too_many_arguments)]
fn write_outputs(
    dir: &Path,
    study: &Study,
    settings: &SensitivitySettings,
    drawn: &Samples,
    evaluated: &[Evaluated],
    analysis: &Analysis,
    threads: usize,
    resumed: usize,
    start: Instant,
) -> std::io::Result<()> {
    if let Some(table) = sensitivity_table(settings, analysis) {
        write::csv(&dir.join("sensitivity.csv"), &table)?;
        if study.output.figures {
            figures::sensitivity::bars(&dir.join("sensitivity.svg"), settings, analysis)?;
        }
    }
    if let Some(table) = second_order_table(settings, analysis) {
        write::csv(&dir.join("sensitivity_s2.csv"), &table)?;
    }
    if let Some(table) = uncertainty_table(settings, analysis) {
        write::csv(&dir.join("uncertainty.csv"), &table)?;
        if study.output.figures {
            figures::sensitivity::histograms(&dir.join("uncertainty.svg"), settings, evaluated)?;
        }
    }
    let description = run_json::describe_sensitivity(
        study,
        settings,
        drawn.values.len(),
        failed_samples(evaluated),
        threads,
        resumed,
        start.elapsed(),
    );
    write::json(&dir.join("run.json"), &description)
}

fn print_summary(settings: &SensitivitySettings, analysis: &Analysis, samples: usize, dir: &Path) {
    println!(
        "{samples} samples of {} factors ridden ({}); results written to {}",
        settings.factors.len(),
        settings.method.as_str(),
        dir.display()
    );
    let rank = |output: &str, values: &[f64], name: &str| {
        let mut order: Vec<usize> = (0..values.len()).collect();
        order.sort_by(|&a, &b| values[b].total_cmp(&values[a]));
        let top: Vec<String> = order
            .iter()
            .take(3)
            .map(|&j| format!("{} ({name} {:.3})", settings.factors[j].key, values[j]))
            .collect();
        println!("{output}: {}", top.join(", "));
    };
    match analysis {
        Analysis::Sobol(per_output) => {
            for (output, s) in settings.outputs.iter().zip(per_output) {
                if let Some(s) = s {
                    rank(output, &s.st, "ST");
                }
            }
        }
        Analysis::Morris(per_output) => {
            for (output, m) in settings.outputs.iter().zip(per_output) {
                if let Some(m) = m {
                    rank(output, &m.mu_star, "μ*");
                }
            }
        }
        Analysis::MonteCarlo { outputs, .. } => {
            for (output, s) in settings.outputs.iter().zip(outputs) {
                if let Some(s) = s {
                    println!(
                        "{output}: mean {:.6}, sd {:.6}, 5–95 % {:.6} … {:.6}",
                        s.mean, s.sd, s.p5, s.p95
                    );
                }
            }
        }
    }
}
