//! Reading ASAM OpenCRG road surfaces (`road.kind: crg`): all four data formats — LRFI and
//! LDFI (text), KRBI and KDBI (big-endian binary) — with their `$CT`, `$ROAD_CRG`,
//! `$ROAD_CRG_OPTS`, `$ROAD_CRG_MODS`, `$ROAD_CRG_MPRO` and `$KD_DEFINITION` blocks.
//!
//! What is honoured: the stations (a u channel, or the start and increment), the long sections
//! (by position or by number), missing values (`GRID_NAN_MODE`, `GRID_NAN_OFFSET`, OpenCRG's
//! defaults when the file has no modifiers), the reference line's slope and banking (constant
//! or by channel) and the modifiers that scale the grid, slope, banking, length or width.
//! Keywords that only place the road in the world (plan position, heading, curvature, absolute
//! level, reference points, map projection) and the evaluation options leave the cut's heights
//! relative to its first station unchanged. Anything else — an unknown block, keyword, modifier,
//! channel or format, or a `$ROAD_CRG_FILE` reference — is refused, with its line.

pub mod header;
pub mod records;
pub mod surface;

use std::io::Read;
use std::path::Path;

use halfcar_core::road::profile::Stations;

use crate::regular_file;

pub use surface::Surface;

/// The largest OpenCRG file read, bytes: 100 km of road every centimetre, 25 long sections wide,
/// in single precision, with room to spare. Reading one holds the file, its numbers at 8 bytes
/// each (twice the file for single-precision binary) and the grid of heights.
pub const MAX_FILE_BYTES: u64 = 512 << 20;

/// The surface in the OpenCRG file at `path` (named `shown` in messages).
pub fn read(path: &Path, shown: &str) -> Result<Surface, String> {
    let cannot = |e: std::io::Error| format!("cannot read the OpenCRG file {shown}: {e}");
    let mut bytes = Vec::new();
    // Read through a limit, so that a device or a pipe named as the file cannot exhaust memory.
    regular_file::open(path, &format!("the OpenCRG file {shown}"))?
        .take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(format!(
            "{shown} is larger than {} MiB, the most an OpenCRG road is read from; cut the road \
             into shorter files",
            MAX_FILE_BYTES >> 20
        ));
    }
    // The bytes go before the grid is built: at the limit they are half a gigabyte.
    let (header, records) = Surface::decode(&bytes, shown)?;
    drop(bytes);
    Surface::build(header, records, shown)
}

/// The stations of the cut of `surface` at lateral offset `v_m`, relative to the first.
pub fn cut_stations(surface: &Surface, v_m: f64, shown: &str) -> Result<Stations, String> {
    let rows = surface.cut(v_m, shown)?;
    Stations::new(shown, &rows).map_err(|e| e.to_string())
}
