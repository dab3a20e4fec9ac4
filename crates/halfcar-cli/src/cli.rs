//! The command line's definition: subcommands, flags and their help text.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use crate::commands::SweepOptions;

/// Ride comfort of an electric vehicle with in-wheel motors, and where its battery should sit.
#[derive(Debug, Parser)]
#[command(name = "halfcar", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    /// What to do.
    pub command: Command,
}

/// The flags of the commands that sweep a configuration's cases: `run`, `optimize` and
/// `sensitivity`.
#[derive(Debug, Args)]
pub struct SweepFlags {
    /// The YAML configuration (for `optimize`, with a `design:` group; for `sensitivity`, with a
    /// `sensitivity:` group).
    #[arg(long, short, value_name = "FILE")]
    pub config: PathBuf,
    /// Output directory (overrides the configuration's output.dir).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Worker threads, 1 to 1024 (default: all cores). Results do not depend on it.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..=1024))]
    pub threads: Option<u16>,
    /// Print nothing but errors (no progress bar, no summary).
    #[arg(long, short)]
    pub quiet: bool,
    /// Continue an interrupted run or search from what its output directory keeps
    /// (results.partial.csv of a run, design.csv of a search, samples.csv of a sensitivity study).
    #[arg(long)]
    pub resume: bool,
}

impl SweepFlags {
    /// The options the command runs with.
    pub fn options(self) -> SweepOptions {
        SweepOptions {
            config: self.config,
            out: self.out,
            threads: self.threads.map(usize::from),
            quiet: self.quiet,
            resume: self.resume,
        }
    }
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run every case of a configuration and write results.csv, optimum.csv, run.json, ...
    Run(SweepFlags),
    /// Search the configuration's `design:` (variables with bounds, objectives, constraints) over
    /// its sweep as a duty cycle: the constrained optimum of one objective, or the Pareto front of
    /// several; writes design.csv, pareto.csv, pareto.svg and run.json.
    Optimize(SweepFlags),
    /// Estimate which of the configuration's `sensitivity:` factors decide its outputs (Sobol'
    /// indices or Morris screening) or how far the outputs spread (Monte Carlo), every sample
    /// ridden over its sweep as a duty cycle; writes samples.csv, sensitivity.csv (or
    /// uncertainty.csv), their figures and run.json.
    Sensitivity(SweepFlags),
    /// The static equilibrium: printed for a single case; a swept configuration writes
    /// equilibrium.csv (one row per distinct vehicle: road and speed change no equilibrium).
    Equilibrium {
        /// The YAML configuration.
        #[arg(long, short, value_name = "FILE")]
        config: PathBuf,
        /// Print JSON instead of a table (single case).
        #[arg(long)]
        json: bool,
        /// Output directory for equilibrium.csv (overrides the configuration's output.dir).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// The LQR design of each distinct vehicle of a configuration with `control.law: lqr`: the
    /// linearised A, B, C, D, the cost's Q, R, N as they enter the Riccati equation, its
    /// solution P, the gain K and the closed-loop poles (all of them with --json).
    Control {
        /// The YAML configuration.
        #[arg(long, short, value_name = "FILE")]
        config: PathBuf,
        /// Print JSON (every matrix) instead of a table of the gain and the poles.
        #[arg(long)]
        json: bool,
    },
    /// Natural frequencies, damping ratios and dominant coordinates of the model linearised at its
    /// static equilibrium; a swept configuration writes modes.csv (one row per distinct vehicle
    /// and mode: road and speed change no mode).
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
    /// Frequency response of the model linearised at its static equilibrium: every ride output's
    /// gain and phase per metre of road (frf: min_hz, max_hz, points, input); writes frf.csv,
    /// frf.svg and run.json.
    Frf {
        /// The YAML configuration.
        #[arg(long, short, value_name = "FILE")]
        config: PathBuf,
        /// Output directory (overrides the configuration's output.dir).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Describe the configured road, or each swept road: length, RMS height, International
    /// Roughness Index (ASTM E1926) and ISO 8608 class of the fitted displacement PSD.
    Road {
        /// The YAML configuration.
        #[arg(long, short, value_name = "FILE")]
        config: PathBuf,
        /// Print JSON (one object, or a list where roads are swept) instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Export the configured vehicle as an FMI 2.0 FMU for x86-64 Linux (co-simulation, model
    /// exchange or both): every vehicle and model key a parameter, the history's columns outputs,
    /// the corner forces (and, with `road.kind: external`, the road) inputs.
    Fmu {
        /// The YAML configuration: one vehicle (no swept key).
        #[arg(long, short, value_name = "FILE")]
        config: PathBuf,
        /// The FMU to write.
        #[arg(long, value_name = "FILE", default_value = "halfcar.fmu")]
        out: PathBuf,
        /// The interfaces it offers.
        #[arg(long, value_name = "KIND", default_value = "both",
              value_parser = clap::builder::PossibleValuesParser::new(halfcar_fmi::FmuKind::NAMES))]
        kind: String,
    },
    /// Print every configuration key: unit, default, allowed values and what it sets (the
    /// guide's table in docs/configuration.md).
    Keys {
        /// Print JSON (a list of keys) instead of a Markdown table.
        #[arg(long)]
        json: bool,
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

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    use super::Cli;

    #[test]
    fn the_command_line_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
