//! `halfcar modes`: the modes of the model linearised at its static equilibrium, of a single case
//! or of every distinct vehicle of a sweep (`modes.csv`).

use std::path::{Path, PathBuf};

use anyhow::Context;
use halfcar_study::sub_sweep::{is_vehicle_key, SubSweep};
use halfcar_study::{table, Study};

use crate::commands::{exit, output_dir, CommandError};
use crate::output::write;

/// Prints the modes of a single case (as JSON or a table), or writes `modes.csv` of a sweep into
/// `out` (or the configuration's `output.dir`).
pub fn modes(config: &Path, as_json: bool, out: Option<PathBuf>) -> Result<u8, CommandError> {
    let study = halfcar_design::checked(Study::from_file(config)?)?;
    if study.case_count() == 1 {
        let modes = halfcar_core::modes::modes(&study.first_case().model())?;
        if as_json {
            let json = serde_json::json!({ "modes": modes });
            println!("{}", serde_json::to_string_pretty(&json)?);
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
        return Ok(exit::OK);
    }
    let taken = output_dir(&study, out.as_deref(), &[])?;
    let dir = taken.path.clone();
    let table = table::modes(&study);
    let path = dir.join("modes.csv");
    write::csv(&path, &table).with_context(|| format!("cannot write {}", path.display()))?;
    let vehicles = SubSweep::of(&study, is_vehicle_key).len();
    eprintln!(
        "halfcar: modes of {vehicles} vehicle{} ({} cases) in {}",
        if vehicles == 1 { "" } else { "s" },
        study.case_count(),
        path.display()
    );
    Ok(exit::OK)
}
