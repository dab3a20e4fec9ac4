//! `halfcar keys`: every configuration key with its unit, default, allowed values and meaning —
//! the guide's table (docs/configuration.md), printed from the definitions the loader uses.

use halfcar_study::key_reference::{key_reference, markdown};

use crate::commands::{exit, CommandError};

/// Prints the key reference: a Markdown table, or JSON (a list of objects with `key`,
/// `road_kind`, `unit`, `default`, `allowed`, `description`).
pub fn keys(json: bool) -> Result<u8, CommandError> {
    let keys = key_reference();
    if json {
        println!("{}", serde_json::to_string_pretty(&keys)?);
    } else {
        print!("{}", markdown(&keys));
    }
    Ok(exit::OK)
}
