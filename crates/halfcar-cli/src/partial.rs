//! Work kept across an interruption: `results.partial.csv` (the rows computed so far, each with its
//! case index) and `run.partial.json` (which configuration they belong to, and the failures'
//! reasons). `halfcar run --resume` continues from them.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde_json::json;

use crate::config::Study;
use crate::runner::Failure;
use crate::table::{self, Cell, Table};
use crate::write;

/// The partial-results file.
pub const RESULTS: &str = "results.partial.csv";
/// Its companion.
pub const META: &str = "run.partial.json";

/// Rows already computed, by case index.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Partial {
    /// `results.csv` rows of finished cases, by case index.
    pub rows: BTreeMap<usize, Vec<Cell>>,
    /// Failed cases among them.
    pub failures: Vec<Failure>,
}

/// A fingerprint of the resolved configuration, stable across machines and versions of Rust
/// (FNV-1a over its JSON text), so that a resume never mixes two configurations.
pub fn fingerprint(study: &Study) -> String {
    let text = study.resolved().to_string();
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in text.bytes() {
        hash ^= u64::from(byte);
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{hash:016x}-{}", study.cases.len())
}

/// Writes the finished rows (atomically, both files).
pub fn save(
    dir: &Path,
    study: &Study,
    rows: &BTreeMap<usize, Vec<Cell>>,
    failures: &[Failure],
) -> std::io::Result<()> {
    let mut columns = vec!["case".to_string()];
    columns.extend(table::results_columns(study));
    let rows = rows
        .iter()
        .map(|(&case, row)| {
            let mut full = vec![Cell::Integer(case as i64)];
            full.extend(row.iter().cloned());
            full
        })
        .collect();
    write::csv(&dir.join(RESULTS), &Table { columns, rows })?;
    let failures: Vec<serde_json::Value> = failures
        .iter()
        .map(|f| json!({ "case": f.case, "status": f.status, "reason": f.reason }))
        .collect();
    write::json(
        &dir.join(META),
        &json!({ "fingerprint": fingerprint(study), "case_count": study.cases.len(), "failures": failures }),
    )
}

/// Removes the partial files once the run is complete.
pub fn discard(dir: &Path) {
    for name in [RESULTS, META] {
        let _ = std::fs::remove_file(dir.join(name));
    }
}

/// Why a partial run cannot be resumed.
#[derive(Debug, thiserror::Error)]
pub enum ResumeError {
    /// No partial files in the directory.
    #[error("there is nothing to resume in {0}: no {RESULTS} (run without --resume)")]
    Nothing(PathBuf),
    /// They belong to another configuration.
    #[error("the partial results in {0} belong to another configuration; run without --resume to start afresh")]
    OtherConfig(PathBuf),
    /// They cannot be read.
    #[error("cannot read the partial results in {dir}: {reason}")]
    Unreadable {
        /// The directory.
        dir: PathBuf,
        /// What went wrong.
        reason: String,
    },
}

/// Reads the partial results of `study` from `dir`.
pub fn load(dir: &Path, study: &Study) -> Result<Partial, ResumeError> {
    let unreadable = |reason: String| ResumeError::Unreadable {
        dir: dir.to_path_buf(),
        reason,
    };
    let results = dir.join(RESULTS);
    if !results.exists() {
        return Err(ResumeError::Nothing(dir.to_path_buf()));
    }
    let meta: serde_json::Value = std::fs::read_to_string(dir.join(META))
        .map_err(|e| unreadable(format!("{META}: {e}")))
        .and_then(|t| serde_json::from_str(&t).map_err(|e| unreadable(format!("{META}: {e}"))))?;
    if meta["fingerprint"] != json!(fingerprint(study)) {
        return Err(ResumeError::OtherConfig(dir.to_path_buf()));
    }
    let mut reader = csv::Reader::from_path(&results).map_err(|e| unreadable(e.to_string()))?;
    let width = table::results_columns(study).len() + 1;
    let mut rows = BTreeMap::new();
    for record in reader.records() {
        let record = record.map_err(|e| unreadable(e.to_string()))?;
        if record.len() != width {
            return Err(unreadable(format!(
                "a row has {} columns, not {width}",
                record.len()
            )));
        }
        let case: usize = record[0]
            .parse()
            .ok()
            .filter(|&c| c < study.cases.len())
            .ok_or_else(|| unreadable(format!("`{}` is not a case index", &record[0])))?;
        // Kept as the text that was written: written again, it is byte for byte the same.
        rows.insert(
            case,
            record
                .iter()
                .skip(1)
                .map(|v| Cell::Text(v.to_owned()))
                .collect(),
        );
    }
    let failures = meta["failures"]
        .as_array()
        .map(|list| {
            list.iter()
                .filter_map(|f| {
                    Some(Failure {
                        case: f["case"].as_u64()? as usize,
                        status: f["status"].as_str()?.to_owned(),
                        reason: f["reason"].as_str()?.to_owned(),
                    })
                })
                .collect()
        })
        .unwrap_or_default();
    Ok(Partial { rows, failures })
}
