//! `design.csv` (and a sensitivity study's `samples.csv`) and what vouches for it:
//! `design.memo.json` (`samples.memo.json`) holds the fingerprint of the configuration the designs
//! were evaluated for and a hash of the file as halfcar wrote it, so that `--resume` refuses
//! designs of another configuration and a hand-edited file rather than believe their numbers.
//!
//! Each checkpoint writes the memo first, naming the file's hash before and after, then the file:
//! a search killed between the two leaves a file whose hash the memo still accepts.

use std::io;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use halfcar_study::fingerprint::Fnv1a;
use halfcar_study::table::Table;
use serde_json::json;

use crate::output::write;

/// The hash of a file's bytes, as the memo records it.
fn hash_of(bytes: &[u8]) -> String {
    let mut hash = Fnv1a::default();
    hash.bytes(bytes);
    format!("{:016x}", hash.finish())
}

/// Writes the designs as `path` (`design.csv`) and the memo beside it, for a search of the
/// configuration whose fingerprint is `fingerprint`.
#[derive(Debug)]
pub struct Checkpoint {
    fingerprint: String,
    /// The hash of the file as last written, which the next memo still accepts.
    last: Option<String>,
}

impl Checkpoint {
    /// Checkpoints of a search of the configuration with `fingerprint`, continuing from a file
    /// whose bytes hash to `resumed` (a resume), if any.
    pub fn new(fingerprint: String, resumed: Option<String>) -> Self {
        Self {
            fingerprint,
            last: resumed,
        }
    }

    /// Writes `table` to `path`, the memo first.
    pub fn write(&mut self, path: &Path, table: &Table) -> io::Result<()> {
        let bytes = write::csv_bytes(table)?;
        let now = hash_of(&bytes);
        let accepted: Vec<&str> = self
            .last
            .iter()
            .map(String::as_str)
            .chain([now.as_str()])
            .collect();
        let mut memo = serde_json::Map::new();
        memo.insert("fingerprint".into(), json!(self.fingerprint));
        memo.insert(hashes_key(path), json!(accepted));
        let memo = serde_json::Value::Object(memo);
        write::json(&memo_path(path), &memo)?;
        write::atomically(path, |out| out.write_all(&bytes))?;
        self.last = Some(now);
        Ok(())
    }
}

/// The file's stem: `design` for `design.csv`, `samples` for `samples.csv`.
fn stem(file: &Path) -> String {
    file.file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned())
}

/// The memo vouching for `file`: `design.memo.json`
/// ([`DESIGN_MEMO`](crate::output::directory::DESIGN_MEMO)) for `design.csv`,
/// `samples.memo.json` for `samples.csv`.
pub fn memo_path(file: &Path) -> PathBuf {
    file.with_file_name(format!("{}.memo.json", stem(file)))
}

/// The memo's key holding the hashes it accepts for `file` (`design_csv`).
fn hashes_key(file: &Path) -> String {
    format!("{}_csv", stem(file))
}

#[test]
fn the_design_memo_keeps_its_name() {
    assert_eq!(
        memo_path(Path::new("out/design.csv")),
        Path::new("out").join(crate::output::directory::DESIGN_MEMO)
    );
}

/// Checks that `designs` (`design.csv`) was written by halfcar for the configuration with
/// `fingerprint`; returns the hash of its bytes, or why it cannot be resumed, in words.
pub fn vouch(designs: &Path, fingerprint: &str) -> Result<String, String> {
    let memo_path = memo_path(designs);
    let memo = std::fs::read_to_string(&memo_path).map_err(|e| {
        format!(
            "{} cannot be read ({e}): the designs are not vouched for by this version of halfcar",
            memo_path.display()
        )
    })?;
    let memo: serde_json::Value = serde_json::from_str(&memo)
        .map_err(|e| format!("{} is not halfcar's ({e})", memo_path.display()))?;
    if memo["fingerprint"] != json!(fingerprint) {
        return Err(
            "the configuration changed since the interrupted study (a road, a speed, the vehicle, a weight, or a setting of `design` or `sensitivity` such as a bound, a limit, a factor, the seed or the population); its numbers would not be this configuration's"
                .into(),
        );
    }
    let bytes = std::fs::read(designs).map_err(|e| e.to_string())?;
    let hash = hash_of(&bytes);
    let accepted = memo[hashes_key(designs).as_str()]
        .as_array()
        .into_iter()
        .flatten();
    if !accepted.into_iter().any(|h| h == &json!(hash)) {
        return Err(format!(
            "{} was changed since halfcar wrote it; an edited design's numbers are not believed",
            designs.display()
        ));
    }
    Ok(hash)
}

/// A checkpoint read back: its header and rows as text, and the hash of its bytes.
pub type Vouched = (Vec<String>, Vec<Vec<String>>, String);

/// The header and rows of `path` (`design.csv`, `samples.csv`) as text, once its memo vouches for
/// it for `fingerprint`, with the hash of its bytes; or why it cannot be resumed, in words.
pub fn read_vouched(path: &Path, fingerprint: &str) -> Result<Vouched, String> {
    let hash = vouch(path, fingerprint)?;
    let mut reader = csv::Reader::from_path(path).map_err(|e| e.to_string())?;
    let columns: Vec<String> = reader
        .headers()
        .map_err(|e| e.to_string())?
        .iter()
        .map(str::to_owned)
        .collect();
    let mut rows = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| e.to_string())?;
        rows.push(record.iter().map(str::to_owned).collect());
    }
    Ok((columns, rows, hash))
}

/// A [`Checkpoint`] written from a search's or a study's callbacks: the first write that fails
/// is kept, and raised when the work returns, so that a full disk stops the command with its
/// reason rather than a search losing its progress silently.
#[derive(Debug)]
pub struct Checkpointing {
    checkpoint: Mutex<Checkpoint>,
    path: PathBuf,
    failed: Mutex<Option<io::Error>>,
}

impl Checkpointing {
    /// Checkpoints to `path` (`design.csv`, `samples.csv`).
    pub fn new(checkpoint: Checkpoint, path: PathBuf) -> Self {
        Self {
            checkpoint: Mutex::new(checkpoint),
            path,
            failed: Mutex::new(None),
        }
    }

    /// Writes `table` now; a failure is kept for [`Checkpointing::finish`].
    pub fn keep(&self, table: &Table) {
        let written = self
            .checkpoint
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .write(&self.path, table);
        if let Err(e) = written {
            self.failed
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .get_or_insert(e);
        }
    }

    /// Raises the first failed write, if any, else writes the final `table`.
    pub fn finish(self, table: &Table) -> anyhow::Result<()> {
        let cannot = || format!("cannot write {}", self.path.display());
        if let Some(e) = self.failed.into_inner().unwrap_or_else(|p| p.into_inner()) {
            return Err(anyhow::Error::new(e).context(cannot()));
        }
        self.checkpoint
            .into_inner()
            .unwrap_or_else(|p| p.into_inner())
            .write(&self.path, table)
            .map_err(|e| anyhow::Error::new(e).context(cannot()))
    }

    /// The file it writes.
    pub fn path(&self) -> &Path {
        &self.path
    }
}
