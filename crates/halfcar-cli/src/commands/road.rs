//! `halfcar road`: the configured road (or each swept road) described — length, RMS height,
//! International Roughness Index and ISO 8608 class of the fitted displacement PSD.

use std::path::Path;

use halfcar_study::roads::roads_json;
use halfcar_study::Study;

use crate::commands::{exit, CommandError};

/// The description's fields, in the order the table shows them.
const FIELDS: [&str; 5] = [
    "length_m",
    "rms_height_m",
    "iri_m_km",
    "iso8608_class",
    "psd_gd0_m3",
];

/// Describes the roads of `config`: JSON (an object, or a list where roads are swept), or a table.
pub fn road(config: &Path, json: bool) -> Result<u8, CommandError> {
    let study = halfcar_design::checked(Study::from_file(config)?)?;
    let described = roads_json(&study);
    if json {
        println!("{}", serde_json::to_string_pretty(&described)?);
        return Ok(exit::OK);
    }
    let objects = match described {
        serde_json::Value::Array(objects) => objects,
        object => vec![object],
    };
    // The swept road keys (and the kind) first, then the description.
    let mut columns: Vec<String> = objects
        .first()
        .and_then(|o| o.as_object())
        .map(|o| {
            o.keys()
                .filter(|k| !FIELDS.contains(&k.as_str()))
                .cloned()
                .collect()
        })
        .unwrap_or_default();
    columns.extend(FIELDS.iter().map(|f| f.to_string()));
    let rows: Vec<Vec<String>> = objects
        .iter()
        .map(|o| columns.iter().map(|c| cell(c, &o[c.as_str()])).collect())
        .collect();
    let widths: Vec<usize> = columns
        .iter()
        .enumerate()
        .map(|(i, c)| {
            rows.iter()
                .map(|r| r[i].len())
                .chain([c.len()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let line = |cells: &[String]| {
        cells
            .iter()
            .zip(&widths)
            .map(|(c, &w)| format!("{c:>w$}"))
            .collect::<Vec<_>>()
            .join("  ")
    };
    println!("{}", line(&columns));
    for row in &rows {
        println!("{}", line(row));
    }
    Ok(exit::OK)
}

/// A table cell: the description's numbers to the digits that matter, labels as they are.
fn cell(column: &str, value: &serde_json::Value) -> String {
    match (column, value.as_f64()) {
        ("length_m", Some(x)) => format!("{x:.2}"),
        ("rms_height_m", Some(x)) => format!("{x:.5}"),
        ("iri_m_km", Some(x)) => format!("{x:.3}"),
        ("psd_gd0_m3", Some(x)) => format!("{x:.3e}"),
        _ => match value {
            serde_json::Value::String(s) => s.clone(),
            serde_json::Value::Null => String::new(),
            other => other.to_string(),
        },
    }
}
