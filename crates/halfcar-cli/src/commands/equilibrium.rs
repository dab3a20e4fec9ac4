//! `halfcar equilibrium`: the static equilibrium of a single case.

use std::path::Path;

use halfcar_study::equilibrium::EquilibriumReport;
use halfcar_study::Study;

use crate::commands::{exit, single_case, CommandError};

/// Prints the equilibrium of the single case of `config`, as JSON or as a table.
pub fn equilibrium(config: &Path, as_json: bool) -> Result<u8, CommandError> {
    let study = Study::from_file(config)?;
    let case = single_case(&study, "halfcar equilibrium")?;
    let report = EquilibriumReport::of(case)?;
    if as_json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!(
            "static equilibrium (seat_offset: {})",
            case.model.seat_offset.as_str()
        );
        for (key, value, unit) in report.rows() {
            println!("  {key:<22} {value:>12.6} {unit}");
        }
    }
    Ok(exit::OK)
}
