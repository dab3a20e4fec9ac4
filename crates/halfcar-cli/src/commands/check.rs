//! `halfcar check`: validate a configuration and say how many cases it expands to.

use std::path::Path;

use halfcar_study::Study;

use crate::commands::{exit, CommandError};

/// Checks the configuration at `config`; prints its case count and the sweep's shape.
pub fn check(config: &Path) -> Result<u8, CommandError> {
    let study = Study::from_file(config)?;
    // A design study's settings are checked too, so that `halfcar optimize` finds them valid.
    let design = if study.design().is_some() {
        let settings = halfcar_design::DesignSettings::of(&study)?;
        format!(
            "; design: {} variable{}, {} by {}",
            settings.variables.len(),
            if settings.variables.len() == 1 {
                ""
            } else {
                "s"
            },
            settings.objectives.join(", "),
            halfcar_design::search::method(&settings).as_str()
        )
    } else {
        String::new()
    };
    // And a sensitivity study's, so that `halfcar sensitivity` finds them valid.
    let sensitivity = match study.sensitivity() {
        Some(_) => {
            let settings = halfcar_design::SensitivitySettings::of(&study)?;
            format!(
                "; sensitivity: {} of {} factor{} ({} samples)",
                settings.method.as_str(),
                settings.factors.len(),
                if settings.factors.len() == 1 { "" } else { "s" },
                settings.sample_count()
            )
        }
        None => String::new(),
    };
    let shape: Vec<String> = study
        .axes()
        .iter()
        .map(|a| {
            let keys: Vec<&str> = a.members().map(|m| m.key.as_str()).collect();
            format!("{} ({})", keys.join(" + "), a.values.len())
        })
        .collect();
    println!(
        "{}: ok, {} case{}{}{design}{sensitivity}",
        study.source_name,
        study.case_count(),
        if study.case_count() == 1 { "" } else { "s" },
        if shape.is_empty() {
            String::new()
        } else {
            format!(": {}", shape.join(" × "))
        }
    );
    Ok(exit::OK)
}
