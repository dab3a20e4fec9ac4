//! `halfcar`: sweeps of the nonlinear half-car from a YAML file to CSV.

mod cli;
mod commands;
mod output;

use std::process::ExitCode;

use clap::{CommandFactory, Parser};

use crate::cli::{Cli, Command};
use crate::commands::{
    check, control, equilibrium, exit, fmu, frf, keys, modes, optimize, road, run, sensitivity,
    CommandError,
};

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() {
                exit::BAD_INPUT
            } else {
                exit::OK
            });
        }
    };
    match dispatch(cli.command) {
        Ok(code) => ExitCode::from(code),
        Err(CommandError::BadInput(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(exit::BAD_INPUT)
        }
        Err(CommandError::Other(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(exit::OTHER)
        }
    }
}

fn dispatch(command: Command) -> Result<u8, CommandError> {
    match command {
        Command::Run(flags) => run::run(flags.options()),
        Command::Optimize(flags) => optimize::optimize(flags.options()),
        Command::Sensitivity(flags) => sensitivity::sensitivity(flags.options()),
        Command::Equilibrium { config, json, out } => equilibrium::equilibrium(&config, json, out),
        Command::Check { config } => check::check(&config),
        Command::Control { config, json } => control::control(&config, json),
        Command::Frf { config, out, quiet } => frf::frf(&config, out, quiet),
        Command::Modes { config, json, out } => modes::modes(&config, json, out),
        Command::Road { config, json } => road::road(&config, json),
        Command::Keys { json } => keys::keys(json),
        Command::Fmu { config, out, kind } => fmu::fmu(&config, &out, &kind),
        Command::Completions { shell } => {
            let mut command = Cli::command();
            clap_complete::generate(shell, &mut command, "halfcar", &mut std::io::stdout());
            Ok(exit::OK)
        }
    }
}
