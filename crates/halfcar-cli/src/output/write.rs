//! Writing output files atomically: a temporary file in the same directory, then a rename, so a
//! reader (or a crash) never sees half a file.

use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use halfcar_study::table::Table;

/// Writes `path` by calling `fill` on a buffered temporary file next to it, then renaming it over
/// `path`. On any error the temporary file is removed and `path` is untouched.
pub fn atomically(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let temporary: PathBuf = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let result = (|| {
        let mut writer = BufWriter::new(File::create(&temporary)?);
        fill(&mut writer)?;
        let file = writer.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        fs::rename(&temporary, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&temporary);
    }
    result
}

/// Writes `table` as CSV to `path`, atomically.
pub fn csv(path: &Path, table: &Table) -> io::Result<()> {
    atomically(path, |out| {
        let mut writer = ::csv::Writer::from_writer(out);
        writer.write_record(&table.columns)?;
        for row in &table.rows {
            writer.write_record(row.iter().map(|c| c.to_text()))?;
        }
        writer.flush()
    })
}

/// Writes a single case's time history as `history.csv` to `path`, atomically, row by row (no row
/// is held as text).
pub fn history_csv(path: &Path, history: &halfcar_core::History) -> io::Result<()> {
    atomically(path, |out| {
        let mut writer = ::csv::Writer::from_writer(out);
        writer.write_record(halfcar_study::table::history_columns())?;
        // Each number in its shortest exact form, as every other table writes it.
        let mut text = String::new();
        for k in 0..history.t.len() {
            for x in halfcar_study::table::history_row(history, k) {
                text.clear();
                let _ = std::fmt::Write::write_fmt(&mut text, format_args!("{x}"));
                writer.write_field(&text)?;
            }
            writer.write_record(None::<&[u8]>)?;
        }
        writer.flush()
    })
}

/// Writes `value` as pretty JSON to `path`, atomically.
pub fn json(path: &Path, value: &serde_json::Value) -> io::Result<()> {
    atomically(path, |out| {
        serde_json::to_writer_pretty(&mut *out, value)?;
        out.write_all(b"\n")
    })
}

/// Creates `dir` if needed and proves it writable, before any case runs.
pub fn prepare_dir(dir: &Path) -> io::Result<()> {
    fs::create_dir_all(dir)?;
    let probe = dir.join(format!(".halfcar-probe.{}", std::process::id()));
    File::create(&probe)?;
    fs::remove_file(&probe)
}
