//! The rows of a run as it goes, kept on disk rather than in memory: `results.partial.csv` (each
//! finished case's `results.csv` row with its case index, in case order) and `run.partial.json`
//! (which configuration they belong to, how many rows and bytes of the CSV a checkpoint vouches
//! for, and the failures' reasons). A finished run turns the first into `results.csv`; an
//! interrupted one keeps both, and `halfcar run --resume` continues from them.
//!
//! The CSV is appended to, so a crash may leave a torn row at its end; the checkpoint, written
//! atomically, names the prefix that is whole, and nothing beyond it is ever read.

use std::fs::{File, OpenOptions};
use std::io::{self, BufWriter, Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};

use serde_json::json;

use halfcar_study::table::{self, Cell};
use halfcar_study::{CaseFailure, Study};

use crate::output::write;

/// The partial-results file.
pub const RESULTS: &str = "results.partial.csv";
/// Its companion.
pub const META: &str = "run.partial.json";

/// What a checkpoint vouches for: the first `done` cases, in the first `bytes` bytes of
/// [`RESULTS`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Partial {
    /// Cases `0..done` have rows.
    pub done: usize,
    /// The length of [`RESULTS`] that holds them, header included (0: no file yet).
    pub bytes: u64,
    /// Failed cases among them, by case index.
    pub failures: Vec<CaseFailure>,
}

fn partial_columns(study: &Study) -> Vec<String> {
    let mut columns = vec!["case".to_string()];
    columns.extend(table::results_columns(study));
    columns
}

/// Rows streaming to [`RESULTS`] in case order, checkpointed on request.
pub struct Stream {
    dir: PathBuf,
    fingerprint: String,
    case_count: usize,
    writer: csv::Writer<BufWriter<File>>,
    done: usize,
}

impl Stream {
    /// Continues `previous` in `dir` (a fresh run passes the default: a new file with its header).
    pub fn open(dir: &Path, study: &Study, previous: &Partial) -> io::Result<Stream> {
        let path = dir.join(RESULTS);
        let file = if previous.bytes == 0 {
            File::create(&path)?
        } else {
            let mut file = OpenOptions::new().write(true).open(&path)?;
            // Whatever lies beyond the checkpoint is a torn or unvouched row: it is written again.
            file.set_len(previous.bytes)?;
            file.seek(SeekFrom::End(0))?;
            file
        };
        let mut writer = csv::Writer::from_writer(BufWriter::new(file));
        if previous.bytes == 0 {
            writer.write_record(partial_columns(study))?;
        }
        Ok(Stream {
            dir: dir.to_path_buf(),
            fingerprint: study.fingerprint(),
            case_count: study.case_count(),
            writer,
            done: previous.done,
        })
    }

    /// Appends the row of the next case in order.
    pub fn push(&mut self, case: usize, row: &[Cell]) -> io::Result<()> {
        debug_assert_eq!(case, self.done, "rows are written in case order");
        let index = case.to_string();
        self.writer.write_field(&index)?;
        for cell in row {
            self.writer.write_field(cell.to_text())?;
        }
        self.writer.write_record(None::<&[u8]>)?;
        self.done += 1;
        Ok(())
    }

    /// Flushes the rows to disk and records (atomically) that they, and `failures`, are whole;
    /// returns the checkpoint.
    pub fn checkpoint(&mut self, failures: &[CaseFailure]) -> io::Result<Partial> {
        self.writer.flush()?;
        let file = self.writer.get_ref().get_ref();
        file.sync_data()?;
        let bytes = file.metadata()?.len();
        let listed: Vec<serde_json::Value> = failures
            .iter()
            .map(|f| json!({ "case": f.case, "status": f.status.as_str(), "reason": f.reason }))
            .collect();
        write::json(
            &self.dir.join(META),
            &json!({
                "fingerprint": self.fingerprint,
                "case_count": self.case_count,
                "done": self.done,
                "bytes": bytes,
                "failures": listed,
            }),
        )?;
        Ok(Partial {
            done: self.done,
            bytes,
            failures: failures.to_vec(),
        })
    }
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
    /// The run stopped before it could vouch for any row.
    #[error("the run in {0} stopped before its first checkpoint ({META} is missing), so no row of it can be trusted; run without --resume to start afresh")]
    NoCheckpoint(PathBuf),
    /// They belong to another configuration, or to other contents of its road profiles.
    #[error("the partial results in {0} belong to another configuration (or other contents of its road profiles); run without --resume to start afresh")]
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

/// Reads the checkpoint of `study` in `dir` and checks, row by row without keeping them, that the
/// CSV holds what it vouches for.
pub fn load(dir: &Path, study: &Study) -> Result<Partial, ResumeError> {
    let unreadable = |reason: String| ResumeError::Unreadable {
        dir: dir.to_path_buf(),
        reason,
    };
    let results = dir.join(RESULTS);
    if !results.exists() {
        return Err(ResumeError::Nothing(dir.to_path_buf()));
    }
    if !dir.join(META).exists() {
        return Err(ResumeError::NoCheckpoint(dir.to_path_buf()));
    }
    let meta: serde_json::Value = std::fs::read_to_string(dir.join(META))
        .map_err(|e| unreadable(format!("{META}: {e}")))
        .and_then(|t| serde_json::from_str(&t).map_err(|e| unreadable(format!("{META}: {e}"))))?;
    if meta["fingerprint"] != json!(study.fingerprint()) {
        return Err(ResumeError::OtherConfig(dir.to_path_buf()));
    }
    let (Some(done), Some(bytes)) = (meta["done"].as_u64(), meta["bytes"].as_u64()) else {
        return Err(unreadable(format!(
            "{META} names no checkpoint (`done`, `bytes`)"
        )));
    };
    let done = done as usize;
    let file = File::open(&results).map_err(|e| unreadable(e.to_string()))?;
    let length = file
        .metadata()
        .map_err(|e| unreadable(e.to_string()))?
        .len();
    if length < bytes {
        return Err(unreadable(format!(
            "{RESULTS} has {length} bytes, fewer than the {bytes} its checkpoint vouches for"
        )));
    }
    let mut reader = csv::Reader::from_reader(file.take(bytes));
    let columns = partial_columns(study);
    let header = reader.headers().map_err(|e| unreadable(e.to_string()))?;
    if header.iter().ne(columns.iter().map(String::as_str)) {
        return Err(unreadable(format!(
            "{RESULTS} has other columns than this configuration's"
        )));
    }
    let mut rows = 0;
    for record in reader.records() {
        let record = record.map_err(|e| unreadable(e.to_string()))?;
        if record.len() != columns.len() || record[0] != *rows.to_string() {
            return Err(unreadable(format!(
                "row {} is not the row of case {rows}",
                rows + 1
            )));
        }
        rows += 1;
    }
    if rows != done || done > study.case_count() {
        return Err(unreadable(format!(
            "{RESULTS} holds {rows} rows where its checkpoint counts {done}"
        )));
    }
    let failures = meta["failures"]
        .as_array()
        .map(|list| {
            list.iter()
                .filter_map(|f| {
                    Some(CaseFailure {
                        case: f["case"].as_u64()? as usize,
                        status: f["status"].as_str()?.parse().ok()?,
                        reason: f["reason"].as_str()?.to_owned(),
                    })
                })
                .collect()
        })
        .unwrap_or_default();
    Ok(Partial {
        done,
        bytes,
        failures,
    })
}

/// Each case's objective (`output.objective`; the seat-acceleration RMS by default) from the
/// complete `checkpoint` in `dir` (`None` for a failed case): the one number per case the
/// summaries need.
pub fn rms_values(dir: &Path, study: &Study, checkpoint: &Partial) -> io::Result<Vec<Option<f64>>> {
    let columns = table::results_columns(study);
    let at = |name: &str| columns.iter().position(|c| c == name).map(|k| k + 1);
    let (rms_at, status_at) = (at(&study.output.objective), at("status"));
    let file = File::open(dir.join(RESULTS))?;
    let mut reader = csv::Reader::from_reader(file.take(checkpoint.bytes));
    let mut rms = Vec::with_capacity(checkpoint.done);
    for record in reader.records() {
        let record = record?;
        let ok = status_at.and_then(|k| record.get(k)) == Some("ok");
        rms.push(
            rms_at
                .and_then(|k| record.get(k))
                .filter(|_| ok)
                .and_then(|text| text.parse().ok()),
        );
    }
    if rms.len() != study.case_count() {
        return Err(io::Error::other(format!(
            "{RESULTS} holds {} rows, not the {} of the study",
            rms.len(),
            study.case_count()
        )));
    }
    Ok(rms)
}

/// Writes `results.csv` into `dir` (atomically) from the complete `checkpoint`, row by row, the
/// text of every cell as it was streamed.
pub fn write_results(dir: &Path, study: &Study, checkpoint: &Partial) -> io::Result<()> {
    let columns = table::results_columns(study);
    let file = File::open(dir.join(RESULTS))?;
    let mut reader = csv::Reader::from_reader(file.take(checkpoint.bytes));
    write::atomically(&dir.join("results.csv"), |out| {
        let mut writer = csv::Writer::from_writer(out);
        writer.write_record(&columns)?;
        for record in reader.records() {
            writer.write_record(record?.iter().skip(1))?;
        }
        writer.flush()
    })
}
