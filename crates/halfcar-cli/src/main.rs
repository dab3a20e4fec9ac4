//! `halfcar`: sweeps of the nonlinear half-car from a YAML file to CSV.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use clap::{Parser, Subcommand};
use halfcar_cli::equilibrium_report::{equilibrium_report, REPORT_ROWS};
use halfcar_cli::runner::{self, Report};
use halfcar_cli::table;
use halfcar_cli::{write, ConfigError, Study};
use halfcar_core::{Error as CoreError, Method};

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
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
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
    /// Validate a configuration and print how many cases it expands to; run nothing.
    Check {
        /// The YAML configuration to check.
        #[arg(long, short, value_name = "FILE")]
        config: PathBuf,
    },
}

/// Exit statuses of the interface contract.
mod status {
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
        } => run(&config, out, threads.map(usize::from), quiet),
        Command::Equilibrium { config, json } => equilibrium(&config, json),
        Command::Check { config } => check(&config),
    }
}

fn run(
    config: &std::path::Path,
    out: Option<PathBuf>,
    threads: Option<usize>,
    quiet: bool,
) -> Result<u8, Failure> {
    let study = Study::from_file(config)?;
    let (dir, key) = match out {
        Some(dir) => (dir, "--out"),
        None => (study.output.dir.clone(), "output.dir"),
    };
    write::prepare_dir(&dir).map_err(|e| {
        Failure::BadInput(format!(
            "{}: `{key}`: cannot write to the output directory {}: {e}; choose a writable directory",
            study.source_name,
            dir.display()
        ))
    })?;
    let report = runner::run(&study, threads).context("cannot start the worker threads")?;
    runner::write_outputs(&dir, &study, &report)
        .with_context(|| format!("cannot write the results to {}", dir.display()))?;
    if !quiet {
        summarise(&study, &report, &dir);
    }
    Ok(if report.failed() > 0 {
        status::FAILED_CASES
    } else {
        0
    })
}

/// The closing lines: cases, failures (with a fix), wall time, where the files are, and the best
/// battery position of each scenario when the position was swept.
fn summarise(study: &Study, report: &Report, dir: &std::path::Path) {
    let failed = report.failed();
    eprintln!(
        "halfcar: {} case{} ({} failed) in {:.2} s on {} thread{}; results in {}",
        study.cases.len(),
        if study.cases.len() == 1 { "" } else { "s" },
        failed,
        report.wall_time.as_secs_f64(),
        report.threads,
        if report.threads == 1 { "" } else { "s" },
        dir.display()
    );
    if failed > 0 {
        let diverged_rk4 = report
            .outcomes
            .iter()
            .zip(&study.cases)
            .filter(|(o, c)| {
                matches!(o, Err(CoreError::Diverged { .. })) && c.solver.method == Method::Rk4
            })
            .map(|(_, c)| c.solver.step_s)
            .fold(None, |m: Option<f64>, h| Some(m.map_or(h, |m| m.max(h))));
        match diverged_rk4 {
            Some(h) => eprintln!(
                "halfcar: RK4 at step {h:e} s is unstable for some cases; use `solver.method: dopri5` or `solver.step_s` <= {:e} (see run.json)",
                h / 10.0
            ),
            None => eprintln!("halfcar: the failed cases and their reasons are listed in run.json"),
        }
    }
    if let Some(optimum) = table::optimum(study, &table::rms_values(&report.outcomes)) {
        if optimum.rows.len() <= 40 {
            for row in &optimum.rows {
                let n = row.len();
                let offset =
                    usize::from(optimum.columns.last().is_some_and(|c| c == "seat_offset"));
                let scenario: Vec<String> = optimum.columns[..n - 3 - offset]
                    .iter()
                    .zip(row)
                    .map(|(c, v)| format!("{c} = {}", v.to_text()))
                    .collect();
                let best = &row[n - 3 - offset];
                let rms = &row[n - 2 - offset];
                if let (Some(best), Some(rms)) = (best.as_f64(), rms.as_f64()) {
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

fn single_case(study: &Study, command: &str) -> Result<halfcar_core::Case, Failure> {
    if study.cases.len() != 1 {
        let keys: Vec<&str> = study.axes.iter().map(|a| a.key.as_str()).collect();
        return Err(Failure::BadInput(format!(
            "{}: `{command}` needs a single case, but this configuration sweeps {} cases over {}; give single values",
            study.source_name,
            study.cases.len(),
            keys.join(", ")
        )));
    }
    Ok(study.cases[0].clone())
}

fn equilibrium(config: &std::path::Path, as_json: bool) -> Result<u8, Failure> {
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

fn check(config: &std::path::Path) -> Result<u8, Failure> {
    let study = Study::from_file(config)?;
    let shape: Vec<String> = study
        .axes
        .iter()
        .map(|a| format!("{} ({})", a.key, a.values.len()))
        .collect();
    println!(
        "{}: ok, {} case{}{}",
        study.source_name,
        study.cases.len(),
        if study.cases.len() == 1 { "" } else { "s" },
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
    use clap::CommandFactory;

    #[test]
    fn the_command_line_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
