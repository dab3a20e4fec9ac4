//! `halfcar optimize`: the configuration's design searched over its sweep as a duty cycle, every
//! design evaluated kept in `design.csv` as the search goes (the checkpoint `--resume` replays),
//! then the result in `pareto.csv`, `pareto.svg` and `run.json`.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use anyhow::Context;
use halfcar_design::table::design_table;
use halfcar_design::{
    evaluate, optimize as search, DesignSettings, Evaluated, Memo, Optimized, SearchMethod,
};
use halfcar_study::sweep::pool;
use halfcar_study::Study;

use crate::commands::{
    exit, output_dir, resumed_designs, stop_on_signal, CommandError, SweepOptions,
};
use crate::output::design_memo::{Checkpoint, Checkpointing};
use crate::output::directory::DESIGN_MEMO;
use crate::output::{figures, progress, run_json, write};

/// Every evaluated design, rewritten atomically after each step of the search.
pub const DESIGNS: &str = "design.csv";
/// The result: the Pareto front, or the single optimum.
pub const PARETO: &str = "pareto.csv";

/// Searches the design of `options.config`; returns the exit status.
pub fn optimize(options: SweepOptions) -> Result<u8, CommandError> {
    let study = Study::from_file(&options.config)?;
    let settings = DesignSettings::of(&study)?;
    let keep: &[&str] = if options.resume {
        &[DESIGNS, DESIGN_MEMO]
    } else {
        &[]
    };
    let taken = output_dir(&study, options.out.as_deref(), keep)?;
    let (dir, key) = (taken.path.clone(), taken.key);
    let fingerprint = halfcar_design::memo::fingerprint(&study, &settings);
    let (memo, resumed_hash) = if options.resume {
        previous_designs(&dir, &study, &settings, &fingerprint)?
    } else {
        (Memo::new(), None)
    };
    let saving = Checkpointing::new(
        Checkpoint::new(fingerprint, resumed_hash),
        dir.join(DESIGNS),
    );
    let resumed = memo.len();

    let control = stop_on_signal();
    let start = Instant::now();
    let workers = pool(options.threads).map_err(|e| CommandError::Other(e.into()))?;
    let threads = workers.current_num_threads();
    let bar = progress::bar(expected_cases(&study, &settings), options.quiet);
    let ridden = AtomicUsize::new(0);
    let on_case = || {
        let n = ridden.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(bar) = &bar {
            bar.set_position(n as u64);
        }
    };
    let on_step = |memo: &Memo| saving.keep(&design_table(&settings, memo.designs()));
    let (found, baseline) = workers.install(|| {
        let found = search(&study, &settings, memo, &control, &on_case, &on_step);
        let baseline = baseline_values(&study, &settings).and_then(|values| {
            evaluate(&study, &settings, &[values], 0, &control, &|| {})
                .pop()
                .flatten()
        });
        (found, baseline)
    });
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let designs_path = saving.path().to_path_buf();
    saving.finish(&design_table(&settings, found.memo.designs()))?;
    if found.stopped {
        eprintln!(
            "halfcar: interrupted after {} designs; they are kept in {}. Continue with: halfcar optimize --config {}{} --resume",
            found.memo.len(),
            designs_path.display(),
            options.config.display(),
            if key == "--out" { format!(" --out {}", dir.display()) } else { String::new() }
        );
        return Ok(exit::INTERRUPTED);
    }
    write_outputs(
        &dir,
        &study,
        &settings,
        &found,
        baseline.as_ref(),
        threads,
        resumed,
        start,
    )
    .with_context(|| format!("cannot write the search's results to {}", dir.display()))?;
    if let Some(why) = no_design_rode(&found) {
        eprintln!("halfcar: {why}");
        return Ok(exit::FAILED_CASES);
    }
    if !options.quiet {
        print_summary(&settings, &found, &dir);
    }
    Ok(exit::OK)
}

/// The designs of an interrupted search in `dir`, to replay, with the hash of their file.
fn previous_designs(
    dir: &Path,
    study: &Study,
    settings: &DesignSettings,
    fingerprint: &str,
) -> Result<(Memo, Option<String>), CommandError> {
    let (designs, hash) = resumed_designs(
        dir,
        DESIGNS,
        study,
        settings,
        fingerprint,
        "other variables, objectives or constraints",
    )?;
    Ok((Memo::from_designs(designs), Some(hash)))
}

/// About how many cases the search rides, for the progress bar.
fn expected_cases(study: &Study, settings: &DesignSettings) -> usize {
    let designs = match halfcar_design::search::method(settings) {
        SearchMethod::Brent => settings.scan_points + 20,
        SearchMethod::NelderMead => 2 * settings.iterations + settings.variables.len() + 1,
        SearchMethod::Nsga2 => settings.population * (settings.generations + 1),
    };
    designs * study.case_count()
}

/// The configuration's own values of the variables (its vehicle before any search), where every
/// variable's key holds a number.
fn baseline_values(study: &Study, settings: &DesignSettings) -> Option<Vec<f64>> {
    let resolved = study.resolved();
    settings
        .variables
        .iter()
        .map(|v| {
            v.path
                .iter()
                .try_fold(&resolved, |node, k| node.get(k))?
                .as_f64()
        })
        .collect()
}

#[allow(clippy::too_many_arguments)]
fn write_outputs(
    dir: &Path,
    study: &Study,
    settings: &DesignSettings,
    found: &Optimized,
    baseline: Option<&Evaluated>,
    threads: usize,
    resumed: usize,
    start: Instant,
) -> std::io::Result<()> {
    let best: Vec<&Evaluated> = found
        .best
        .iter()
        .map(|&i| &found.memo.designs()[i])
        .collect();
    write::csv(
        &dir.join(PARETO),
        &design_table(settings, best.iter().copied()),
    )?;
    if study.output.figures {
        figures::pareto::pareto(&dir.join("pareto.svg"), settings, found, baseline)?;
    }
    let mut description = run_json::describe_optimize(
        study,
        settings,
        found,
        baseline,
        threads,
        resumed,
        start.elapsed(),
    );
    if let (Some(why), serde_json::Value::Object(map)) = (no_design_rode(found), &mut description) {
        map.insert("failure".into(), why.into());
    }
    write::json(&dir.join("run.json"), &description)
}

/// Why the search has no answer, where no design rode its whole duty cycle: the first design's
/// first failure, in words.
fn no_design_rode(found: &Optimized) -> Option<String> {
    let designs = found.memo.designs();
    if designs.is_empty() || designs.iter().any(Evaluated::rode) {
        return None;
    }
    let reason = designs
        .iter()
        .find_map(|d| d.first_failure.clone())
        .unwrap_or_else(|| "its cases failed when the search first ran".into());
    Some(format!(
        "no design of the {} evaluated rode its whole duty cycle; the first failed in {reason}",
        designs.len()
    ))
}

fn print_summary(settings: &DesignSettings, found: &Optimized, dir: &Path) {
    let feasible = found.memo.designs().iter().filter(|d| d.feasible).count();
    println!(
        "{} designs evaluated by {} ({feasible} feasible); {} written to {}",
        found.memo.len(),
        found.method.as_str(),
        if settings.objectives.len() == 1 {
            "the optimum".to_string()
        } else {
            format!("a front of {} designs", found.best.len())
        },
        dir.display()
    );
    if settings.objectives.len() == 1 {
        match found.best.first() {
            Some(&i) => {
                let d = &found.memo.designs()[i];
                let values: Vec<String> = settings
                    .variables
                    .iter()
                    .zip(&d.values)
                    .map(|(v, x)| format!("{} = {x:.6}", v.key))
                    .collect();
                println!(
                    "best: {} ({} = {:.6})",
                    values.join(", "),
                    settings.objectives[0],
                    d.objectives[0].unwrap_or(f64::NAN)
                );
            }
            None => println!("no design met every constraint"),
        }
    }
}
