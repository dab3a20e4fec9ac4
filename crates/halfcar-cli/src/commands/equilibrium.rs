//! `halfcar equilibrium`: the static equilibrium of a single case, or `equilibrium.csv` of a
//! sweep (one row per distinct vehicle), as `halfcar modes` treats them.

use std::path::{Path, PathBuf};

use anyhow::Context;
use halfcar_study::equilibrium::EquilibriumReport;
use halfcar_study::{table, Study};

use crate::commands::{exit, output_dir, CommandError};
use crate::output::write;

/// Prints the equilibrium of the single case of `config` (as JSON or a table), or writes
/// `equilibrium.csv` of a sweep into `out` (or the configuration's `output.dir`).
pub fn equilibrium(config: &Path, as_json: bool, out: Option<PathBuf>) -> Result<u8, CommandError> {
    let study = halfcar_design::checked(Study::from_file(config)?)?;
    if study.case_count() == 1 {
        let case = study.first_case();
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
        return Ok(exit::OK);
    }
    let taken = output_dir(&study, out.as_deref(), &[])?;
    let dir = taken.path.clone();
    let table = table::equilibria(&study);
    let path = dir.join("equilibrium.csv");
    write::csv(&path, &table).with_context(|| format!("cannot write {}", path.display()))?;
    eprintln!(
        "halfcar: static equilibrium of {} vehicle{} ({} cases) in {}",
        table.rows.len(),
        if table.rows.len() == 1 { "" } else { "s" },
        study.case_count(),
        path.display()
    );
    Ok(exit::OK)
}
