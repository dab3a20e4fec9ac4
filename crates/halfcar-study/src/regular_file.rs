//! Opening the files a configuration names: only regular files, so that a pipe, a device or a
//! folder named as a road or a configuration is refused at once instead of blocking the run
//! forever (opening a pipe waits for a writer) or reading without end.

use std::fs::File;
use std::path::Path;

/// Opens `path` for reading if it is a regular file; `what` names it in messages ("the road
/// profile configs/a.csv").
pub fn open(path: &Path, what: &str) -> Result<File, String> {
    let metadata = std::fs::metadata(path).map_err(|e| format!("cannot read {what}: {e}"))?;
    if !metadata.is_file() {
        let kind = if metadata.is_dir() {
            "a folder"
        } else {
            "not a regular file (a pipe, a socket or a device)"
        };
        return Err(format!("cannot read {what}: it is {kind}; name a file"));
    }
    File::open(path).map_err(|e| format!("cannot read {what}: {e}"))
}
