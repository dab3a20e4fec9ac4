//! `halfcar`: sweeps of the nonlinear half-car from a YAML file to CSV.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Duration;

use anyhow::Context;
use clap::{CommandFactory, Parser, Subcommand};
use halfcar_cli::equilibrium_report::{equilibrium_report, REPORT_ROWS};
use halfcar_cli::partial::{self, Partial};
use halfcar_cli::runner::{self, Report, Watch};
use halfcar_cli::table;
use halfcar_cli::{write, ConfigError, Study};
use halfcar_core::sweep::Control;
use halfcar_core::Method;
use indicatif::{ProgressBar, ProgressStyle};

/// Ride comfort of an electric vehicle with in-wheel motors, and where its battery should sit.
#[derive(Debug, Parser)]
#[command(name = "halfcar", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run every case of a configuration and write results.csv, optimum.csv, run.json, ...
    Run {
        /// The YAML configuration to run.
        #[arg(long, short, value_name = "FILE")]
        config: PathBuf,
        /// Output directory (overrides the configuration's output.dir).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Worker threads (default: all cores). Results do not depend on it.
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
        threads: Option<u16>,
        /// Print nothing but errors (no progress bar, no summary).
        #[arg(long, short)]
        quiet: bool,
        /// Continue an interrupted run from the output directory's results.partial.csv.
        #[arg(long)]
        resume: bool,
    },
    /// Print the static equilibrium of a single-case configuration.
    Equilibrium {
        /// The YAML configuration (one case).
        #[arg(long, short, value_name = "FILE")]
        config: PathBuf,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Natural frequencies, damping ratios and dominant coordinates of the model linearised at its
    /// static equilibrium; a swept configuration writes modes.csv (one row per case and mode).
    Modes {
        /// The YAML configuration.
        #[arg(long, short, value_name = "FILE")]
        config: PathBuf,
        /// Print JSON instead of a table (single case).
        #[arg(long)]
        json: bool,
        /// Output directory for modes.csv (overrides the configuration's output.dir).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Validate a configuration and print how many cases it expands to; run nothing.
    Check {
        /// The YAML configuration to check.
        #[arg(long, short, value_name = "FILE")]
        config: PathBuf,
    },
    /// Print a shell completion script (e.g. `halfcar completions bash > ~/.local/share/bash-completion/completions/halfcar`).
    Completions {
        /// The shell to complete for.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
}

/// Exit statuses of the interface contract.
mod status {
    pub const INTERRUPTED: u8 = 130;
    pub const FAILED_CASES: u8 = 3;
    pub const BAD_INPUT: u8 = 2;
    pub const OTHER: u8 = 1;
}

enum Failure {
    BadInput(String),
    Other(anyhow::Error),
}

impl From<ConfigError> for Failure {
    fn from(e: ConfigError) -> Self {
        Failure::BadInput(e.to_string())
    }
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Failure::Other(e)
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { status::BAD_INPUT } else { 0 });
        }
    };
    match dispatch(cli.command) {
        Ok(code) => ExitCode::from(code),
        Err(Failure::BadInput(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(status::BAD_INPUT)
        }
        Err(Failure::Other(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(status::OTHER)
        }
    }
}

fn dispatch(command: Command) -> Result<u8, Failure> {
    match command {
        Command::Run {
            config,
            out,
            threads,
            quiet,
            resume,
        } => run(&config, out, threads.map(usize::from), quiet, resume),
        Command::Equilibrium { config, json } => equilibrium(&config, json),
        Command::Check { config } => check(&config),
        Command::Modes { config, json, out } => modes(&config, json, out),
        Command::Completions { shell } => {
            clap_complete::generate(
                shell,
                &mut Cli::command(),
                "halfcar",
                &mut std::io::stdout(),
            );
            Ok(0)
        }
    }
}

fn run(
    config: &Path,
    out: Option<PathBuf>,
    threads: Option<usize>,
    quiet: bool,
    resume: bool,
) -> Result<u8, Failure> {
    let study = Study::from_file(config)?;
    let (dir, key) = match out {
        Some(dir) => (dir, "--out"),
        None => (study.output.dir.clone(), "output.dir"),
    };
    let previous = if resume {
        partial::load(&dir, &study).map_err(|e| Failure::BadInput(e.to_string()))?
    } else {
        Partial::default()
    };
    write::prepare_dir(&dir).map_err(|e| {
        Failure::BadInput(format!(
            "{}: `{key}`: cannot write to the output directory {}: {e}; choose a writable directory",
            study.source_name,
            dir.display()
        ))
    })?;

    // Ctrl-C (or SIGTERM) starts no further case; a second one stops at once.
    let control = Arc::new(Control::new());
    let handler = Arc::clone(&control);
    let _ = ctrlc::set_handler(move || {
        if handler.is_cancelled() {
            std::process::exit(i32::from(status::INTERRUPTED));
        }
        handler.cancel();
    });
    let bar = (!quiet && std::io::stderr().is_terminal() && study.case_count() > 1).then(|| {
        let bar = ProgressBar::new(study.case_count() as u64);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} cases  {per_sec}  ETA {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar
    });
    let mut progress = |done: usize, _total: usize| {
        if let Some(bar) = &bar {
            bar.set_position(done as u64);
        }
    };
    let watch = Watch {
        progress: &mut progress,
        dir: dir.clone(),
        checkpoint_every: Duration::from_secs(10),
    };
    let report = runner::run(&study, threads, &control, previous, watch).with_context(|| {
        format!(
            "cannot run the study and keep its rows in {}",
            dir.join(partial::RESULTS).display()
        )
    })?;
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    if !report.is_complete(&study) {
        eprintln!(
            "halfcar: interrupted after {} of {} cases; they are kept in {}. Continue with: halfcar run --config {}{} --resume",
            report.done(),
            study.case_count(),
            dir.join(partial::RESULTS).display(),
            config.display(),
            if key == "--out" { format!(" --out {}", dir.display()) } else { String::new() }
        );
        return Ok(status::INTERRUPTED);
    }
    let outputs = runner::write_outputs(&dir, &study, &report)
        .with_context(|| format!("cannot write the results to {}", dir.display()))?;
    partial::discard(&dir);
    if !quiet {
        summarise(&study, &report, &outputs.rms, &dir);
    }
    Ok(if report.failed() > 0 {
        status::FAILED_CASES
    } else {
        0
    })
}

/// The closing lines: cases, failures (with a fix), wall time, where the files are, and the best
/// battery position of each scenario when the position was swept.
fn summarise(study: &Study, report: &Report, rms: &[Option<f64>], dir: &Path) {
    let failed = report.failed();
    eprintln!(
        "halfcar: {} case{} ({} failed{}) in {:.2} s on {} thread{}; results in {}",
        study.case_count(),
        if study.case_count() == 1 { "" } else { "s" },
        failed,
        if report.resumed > 0 {
            format!(", {} resumed", report.resumed)
        } else {
            String::new()
        },
        report.wall_time.as_secs_f64(),
        report.threads,
        if report.threads == 1 { "" } else { "s" },
        dir.display()
    );
    if failed > 0 {
        eprintln!("halfcar: {}", failure_advice(study, report));
    }
    if let Some(optimum) = table::optimum(study, rms, None) {
        if optimum.rows.len() <= 40 {
            let at = optimum
                .columns
                .iter()
                .position(|c| c == "battery_opt_m")
                .unwrap_or(0);
            for row in &optimum.rows {
                let scenario: Vec<String> = optimum.columns[..at]
                    .iter()
                    .zip(row)
                    .map(|(c, v)| format!("{c} = {}", v.to_text()))
                    .collect();
                if let (Some(best), Some(rms)) = (row[at].as_f64(), row[at + 1].as_f64()) {
                    eprintln!(
                        "  best battery position {best} m (RMS {rms:.4} m/s^2){}{}",
                        if scenario.is_empty() { "" } else { " for " },
                        scenario.join(", ")
                    );
                }
            }
        }
    }
}

/// What to do about the failed cases, in a vehicle engineer's words.
fn failure_advice(study: &Study, report: &Report) -> String {
    let count = |status: &str| {
        report
            .failures
            .iter()
            .filter(|f| f.status == status)
            .count()
    };
    let mut advice = Vec::new();
    let diverged_rk4: Vec<f64> = report
        .failures
        .iter()
        .map(|f| (f, study.case(f.case).solver))
        .filter(|(f, solver)| f.status == "diverged" && solver.method == Method::Rk4)
        .map(|(_, solver)| solver.step_s)
        .collect();
    if let Some(h) = diverged_rk4.iter().copied().reduce(f64::max) {
        advice.push(format!(
            "{} case(s) diverged: RK4 step {h:e} s is unstable here; use `solver.method: dopri5` or `solver.step_s` <= {:e}",
            diverged_rk4.len(),
            h / 10.0
        ));
    }
    let other_diverged = count("diverged") - diverged_rk4.len();
    if other_diverged > 0 {
        advice.push(format!(
            "{other_diverged} case(s) diverged with Dormand-Prince: the motion grows without bound; check the parameters"
        ));
    }
    if count("max_steps") > 0 {
        advice.push(format!(
            "{} case(s) ran out of steps: raise `solver.max_steps` or loosen `solver.rtol`",
            count("max_steps")
        ));
    }
    if count("step_underflow") > 0 {
        advice.push(format!(
            "{} case(s) needed a vanishing step: loosen `solver.rtol` and `solver.atol`",
            count("step_underflow")
        ));
    }
    if count("no_equilibrium") > 0 {
        advice.push(format!(
            "{} case(s) have no static equilibrium: is a spring too soft for its load?",
            count("no_equilibrium")
        ));
    }
    format!(
        "{}; every failure and its reason is in run.json",
        advice.join("; ")
    )
}

fn single_case(study: &Study, command: &str) -> Result<halfcar_core::Case, Failure> {
    if study.case_count() != 1 {
        let keys: Vec<&str> = study.axes.iter().map(|a| a.key.as_str()).collect();
        return Err(Failure::BadInput(format!(
            "{}: `{command}` needs a single case, but this configuration sweeps {} cases over {}; give single values",
            study.source_name,
            study.case_count(),
            keys.join(", ")
        )));
    }
    Ok(study.first_case().clone())
}

fn equilibrium(config: &Path, as_json: bool) -> Result<u8, Failure> {
    let study = Study::from_file(config)?;
    let case = single_case(&study, "halfcar equilibrium")?;
    let report = equilibrium_report(&case).map_err(|e| Failure::Other(anyhow::anyhow!("{e}")))?;
    if as_json {
        println!(
            "{}",
            serde_json::to_string_pretty(&report).map_err(anyhow::Error::from)?
        );
    } else {
        println!(
            "static equilibrium (seat_offset: {})",
            case.model.seat_offset.as_str()
        );
        for (key, unit) in REPORT_ROWS {
            let value = report[key].as_f64().unwrap_or(f64::NAN);
            println!("  {key:<22} {value:>12.6} {unit}");
        }
    }
    Ok(0)
}

fn modes(config: &Path, as_json: bool, out: Option<PathBuf>) -> Result<u8, Failure> {
    let study = Study::from_file(config)?;
    if study.case_count() == 1 {
        let modes = halfcar_core::modes::modes(&study.first_case().model())
            .map_err(|e| Failure::Other(anyhow::anyhow!("{e}")))?;
        if as_json {
            let json = serde_json::json!({ "modes": modes });
            println!(
                "{}",
                serde_json::to_string_pretty(&json).map_err(anyhow::Error::from)?
            );
        } else {
            println!(
                "{:>4} {:>14} {:>14}  dominant",
                "mode", "frequency (Hz)", "damping ratio"
            );
            for (i, m) in modes.iter().enumerate() {
                println!(
                    "{:>4} {:>14.4} {:>14.4}  {}",
                    i + 1,
                    m.frequency_hz,
                    m.damping_ratio,
                    m.dominant
                );
            }
        }
        return Ok(0);
    }
    let dir = out.unwrap_or_else(|| study.output.dir.clone());
    write::prepare_dir(&dir).map_err(|e| {
        Failure::BadInput(format!(
            "cannot write to the output directory {}: {e}; choose a writable directory",
            dir.display()
        ))
    })?;
    let table = halfcar_cli::table::modes(&study);
    let path = dir.join("modes.csv");
    write::csv(&path, &table).with_context(|| format!("cannot write {}", path.display()))?;
    eprintln!(
        "halfcar: modes of {} cases in {}",
        study.case_count(),
        path.display()
    );
    Ok(0)
}

fn check(config: &Path) -> Result<u8, Failure> {
    let study = Study::from_file(config)?;
    let shape: Vec<String> = study
        .axes
        .iter()
        .map(|a| format!("{} ({})", a.key, a.values.len()))
        .collect();
    println!(
        "{}: ok, {} case{}{}",
        study.source_name,
        study.case_count(),
        if study.case_count() == 1 { "" } else { "s" },
        if shape.is_empty() {
            String::new()
        } else {
            format!(": {}", shape.join(" × "))
        }
    );
    Ok(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_line_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
