//! Writing output files atomically: a temporary file in the same directory, then a rename, so a
//! reader (or a crash) never sees half a file.

use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use halfcar_study::table::Table;

/// A file being written beside its final path: [`Staged::commit`] renames it into place; dropped
/// uncommitted (an error, a stop), it is removed and the final path is untouched.
pub struct Staged {
    temporary: PathBuf,
    path: PathBuf,
    writer: Option<BufWriter<File>>,
    committed: bool,
}

impl Staged {
    /// Starts writing what will become `path`.
    pub fn new(path: &Path) -> io::Result<Self> {
        let dir = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let temporary = dir.join(format!(".{name}.{}.tmp", std::process::id()));
        let writer = BufWriter::new(File::create(&temporary)?);
        Ok(Self {
            temporary,
            path: path.to_path_buf(),
            writer: Some(writer),
            committed: false,
        })
    }

    /// Where the contents go.
    pub fn writer(&mut self) -> &mut dyn Write {
        self.writer
            .as_mut()
            .expect("a staged file is written until committed")
    }

    /// Flushes the contents to disk and renames them over the final path.
    pub fn commit(mut self) -> io::Result<()> {
        let writer = self.writer.take().expect("committed once");
        let file = writer.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        fs::rename(&self.temporary, &self.path)?;
        self.committed = true;
        Ok(())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.committed {
            drop(self.writer.take());
            let _ = fs::remove_file(&self.temporary);
        }
    }
}

/// Writes `path` by calling `fill` on a buffered temporary file next to it, then renaming it over
/// `path`. On any error the temporary file is removed and `path` is untouched.
pub fn atomically(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    let mut staged = Staged::new(path)?;
    fill(staged.writer())?;
    staged.commit()
}

/// Writes `table` as CSV to `out`.
fn csv_to(out: &mut dyn Write, table: &Table) -> io::Result<()> {
    let mut writer = ::csv::Writer::from_writer(out);
    writer.write_record(&table.columns)?;
    for row in &table.rows {
        writer.write_record(row.iter().map(|c| c.to_text()))?;
    }
    writer.flush()
}

/// Writes `table` as CSV to `path`, atomically.
pub fn csv(path: &Path, table: &Table) -> io::Result<()> {
    atomically(path, |out| csv_to(out, table))
}

/// `table` as the bytes of its CSV file.
pub fn csv_bytes(table: &Table) -> io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    csv_to(&mut bytes, table)?;
    Ok(bytes)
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
