//! `halfcar frf`: the frequency response of every case, linearised at its static equilibrium —
//! `frf.csv`, `frf.svg` and `run.json`.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use anyhow::Context;
use halfcar_core::sweep::Control;
use halfcar_study::table::{frf_blocks, frf_columns, frf_refusal, Cell};
use halfcar_study::{CaseFailure, Study};

use crate::commands::{exit, output_dir, CommandError};
use crate::output::figures::frf as frf_figure;
use crate::output::{progress, run_json, write};

/// The most `frf.csv` rows computed together between two looks at Ctrl-C: a few hundred
/// milliseconds of work, and the bound of what the command holds in memory (about 30 MB of
/// cells) whatever the cases and points.
const CHUNK_ROWS: usize = 65_536;

/// Writes the frequency response of every case of `config` into `out` (or `output.dir`).
pub fn frf(config: &Path, out: Option<PathBuf>, quiet: bool) -> Result<u8, CommandError> {
    let start = Instant::now();
    let study = halfcar_design::checked(Study::from_file(config)?)?;
    frf_refusal(&study)?;
    let taken = output_dir(&study, out.as_deref(), &[])?;
    let dir = taken.path.clone();
    let control = Arc::new(Control::new());
    let handler = Arc::clone(&control);
    let _ = ctrlc::set_handler(move || handler.cancel());

    let path = dir.join("frf.csv");
    let mut staged =
        write::Staged::new(&path).with_context(|| format!("cannot write {}", path.display()))?;
    let mut failures: Vec<CaseFailure> = Vec::new();
    let mut figure = frf_figure::Curves::new(&study);
    let bar = progress::bar(study.case_count(), quiet);
    {
        let mut csv = ::csv::Writer::from_writer(staged.writer());
        csv.write_record(frf_columns(&study))
            .context("cannot write frf.csv")?;
        let mut from = 0;
        while from < study.case_count() {
            if control.is_cancelled() {
                // Nothing half-done is left: the staged file is removed when dropped.
                eprintln!("halfcar: interrupted; frf.csv was not written");
                return Ok(exit::INTERRUPTED);
            }
            let cases_per_chunk = (CHUNK_ROWS / study.frf.points.max(1)).max(1);
            let to = (from + cases_per_chunk).min(study.case_count());
            for (flat, block) in (from..to).zip(frf_blocks(&study, from..to)) {
                match block {
                    Ok(rows) => {
                        figure.add(flat, &rows);
                        for row in &rows {
                            csv.write_record(row.iter().map(Cell::to_text))
                                .context("cannot write frf.csv")?;
                        }
                    }
                    Err(failure) => failures.push(failure),
                }
            }
            if let Some(bar) = &bar {
                bar.set_position(to as u64);
            }
            from = to;
        }
        csv.flush().context("cannot write frf.csv")?;
    }
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    staged
        .commit()
        .with_context(|| format!("cannot write {}", path.display()))?;
    let mut written = vec![path];
    if study.output.figures {
        let svg = dir.join("frf.svg");
        if figure
            .draw(&svg)
            .with_context(|| format!("cannot write {}", svg.display()))?
        {
            written.push(svg);
        }
    }
    let json = dir.join("run.json");
    let description = run_json::describe_frf(&study, &failures, start.elapsed());
    write::json(&json, &description).with_context(|| format!("cannot write {}", json.display()))?;
    written.push(json);
    for f in &failures {
        eprintln!(
            "halfcar: case {} ({}) has no frequency response: {}",
            f.case,
            study
                .keyed_labels(f.case)
                .iter()
                .map(|(key, label)| format!("{key} = {label}"))
                .collect::<Vec<_>>()
                .join(", "),
            f.reason
        );
    }
    if !quiet {
        let names: Vec<String> = written.iter().map(|p| p.display().to_string()).collect();
        eprintln!(
            "halfcar: frequency response of {} cases at {} frequencies ({:.3}–{} Hz): {}",
            study.case_count() - failures.len(),
            study.frf.points,
            study.frf.min_hz,
            study.frf.max_hz,
            names.join(", ")
        );
    }
    Ok(if failures.is_empty() {
        exit::OK
    } else {
        exit::FAILED_CASES
    })
}
